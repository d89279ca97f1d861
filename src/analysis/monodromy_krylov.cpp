#include "analysis/monodromy_krylov.hpp"

#include <petscksp.h>
#include <slepceps.h>

#include <algorithm>
#include <sstream>

#include "analysis/solver_runtime.hpp"

namespace colibri {

namespace {

// The scaled monodromy on the kept entries, y = S^-1 Phi S x (minus x for Phi - I).
struct ShellContext {
  const LinearizedRevolution* revolution = nullptr;
  const std::vector<int>* kept = nullptr;
  const Eigen::VectorXd* scale = nullptr;
  bool minus_identity = false;
  Eigen::MatrixXd Y, PY;  // 4 dof_count() x 1
  long applications = 0;
  bool failed = false;
};

PetscErrorCode shell_mult(Mat A, Vec x, Vec y) {
  void* raw = nullptr;
  PetscCall(MatShellGetContext(A, &raw));
  ShellContext& c = *static_cast<ShellContext*>(raw);
  const PetscScalar* xa;
  PetscScalar* ya;
  PetscCall(VecGetArrayRead(x, &xa));
  PetscCall(VecGetArray(y, &ya));
  const std::vector<int>& kept = *c.kept;
  const Eigen::VectorXd& s = *c.scale;
  c.Y.setZero();
  for (size_t j = 0; j < kept.size(); ++j) c.Y(kept[j], 0) = s[static_cast<Eigen::Index>(j)] * xa[j];
  if (!c.revolution->apply(c.Y, c.PY)) {
    c.failed = true;
    c.PY.setZero();
  }
  ++c.applications;
  for (size_t j = 0; j < kept.size(); ++j) {
    ya[j] = c.PY(kept[j], 0) / s[static_cast<Eigen::Index>(j)];
    if (c.minus_identity) ya[j] -= xa[j];
  }
  PetscCall(VecRestoreArrayRead(x, &xa));
  PetscCall(VecRestoreArray(y, &ya));
  return 0;
}

// A shell matrix on `c` (m x m, sequential).
bool make_shell(ShellContext& c, PetscInt m, Mat& A) {
  if (MatCreateShell(PETSC_COMM_SELF, m, m, m, m, &c, &A)) return false;
  return MatShellSetOperation(A, MATOP_MULT, reinterpret_cast<void (*)(void)>(shell_mult)) == 0;
}

ShellContext context(const LinearizedRevolution& revolution, const std::vector<int>& kept,
                     const Eigen::VectorXd& scale, bool minus_identity, Eigen::Index rows) {
  ShellContext c;
  c.revolution = &revolution;
  c.kept = &kept;
  c.scale = &scale;
  c.minus_identity = minus_identity;
  c.Y = Eigen::MatrixXd::Zero(rows, 1);
  c.PY = Eigen::MatrixXd::Zero(rows, 1);
  return c;
}

}  // namespace

KrylovReport solve_monodromy_system(const LinearizedRevolution& revolution,
                                    const std::vector<int>& kept, const Eigen::VectorXd& scale,
                                    const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    double tolerance) {
  KrylovReport report;
  start_solver_runtime();
  const auto m = static_cast<PetscInt>(kept.size());
  const Eigen::Index rows = revolution.rows();
  ShellContext c = context(revolution, kept, scale, true, rows);
  Mat A = nullptr;
  KSP ksp = nullptr;
  Vec vb = nullptr, vx = nullptr;
  bool ok = make_shell(c, m, A);
  ok = ok && KSPCreate(PETSC_COMM_SELF, &ksp) == 0 && KSPSetOperators(ksp, A, A) == 0 &&
       KSPSetType(ksp, KSPGMRES) == 0 && KSPGMRESSetRestart(ksp, 200) == 0;
  PC pc = nullptr;
  ok = ok && KSPGetPC(ksp, &pc) == 0 && PCSetType(pc, PCNONE) == 0 &&
       KSPSetTolerances(ksp, tolerance, 0.0, PETSC_DEFAULT, 1000) == 0;
  ok = ok && VecCreateSeqWithArray(PETSC_COMM_SELF, 1, m, const_cast<double*>(b.data()), &vb) == 0;
  x.setZero(m);
  ok = ok && VecCreateSeqWithArray(PETSC_COMM_SELF, 1, m, x.data(), &vx) == 0;
  if (!ok) {
    report.message = "GMRES on Phi - I could not be set up (PETSc)";
  } else {
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    const PetscErrorCode solved = KSPSolve(ksp, vb, vx);
    PetscPopErrorHandler();
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    PetscInt its = 0;
    KSPGetConvergedReason(ksp, &reason);
    KSPGetIterationNumber(ksp, &its);
    report.iterations = static_cast<int>(its);
    report.converged = solved == 0 && reason > 0 && !c.failed;
    if (!report.converged) {
      std::ostringstream os;
      os << "GMRES on Phi - I stopped after " << its << " iterations (PETSc reason " << reason
         << (c.failed ? ", a linearized revolution that is not finite" : "")
         << "): a multiplier at or near 1, a neutral motion the orbit does not fix (a free "
            "hinge without stiffness or aerodynamic damping, an unconstrained hub)";
      report.message = os.str();
    }
  }
  report.applications = c.applications;
  if (vb) VecDestroy(&vb);
  if (vx) VecDestroy(&vx);
  if (ksp) KSPDestroy(&ksp);
  if (A) MatDestroy(&A);
  return report;
}

KrylovReport dominant_multipliers(const LinearizedRevolution& revolution,
                                  const std::vector<int>& kept, const Eigen::VectorXd& scale,
                                  int wanted, double tolerance,
                                  std::vector<std::complex<double>>& multipliers,
                                  Eigen::MatrixXcd& vectors) {
  KrylovReport report;
  multipliers.clear();
  start_solver_runtime();
  const auto m = static_cast<PetscInt>(kept.size());
  const Eigen::Index rows = revolution.rows();
  ShellContext c = context(revolution, kept, scale, false, rows);
  Mat A = nullptr;
  EPS eps = nullptr;
  const PetscInt nev = std::min<PetscInt>(wanted, m);
  const PetscInt ncv = std::min<PetscInt>(m, std::max<PetscInt>(2 * nev + 10, nev + 20));
  bool ok = make_shell(c, m, A);
  ok = ok && EPSCreate(PETSC_COMM_SELF, &eps) == 0 && EPSSetOperators(eps, A, nullptr) == 0 &&
       EPSSetProblemType(eps, EPS_NHEP) == 0 && EPSSetType(eps, EPSKRYLOVSCHUR) == 0 &&
       EPSSetWhichEigenpairs(eps, EPS_LARGEST_MAGNITUDE) == 0 &&
       EPSSetDimensions(eps, nev, ncv, PETSC_DEFAULT) == 0 &&
       EPSSetTolerances(eps, tolerance, 1000) == 0;
  if (!ok) {
    report.message = "Krylov-Schur on the monodromy could not be set up (SLEPc)";
  } else {
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    const PetscErrorCode solved = EPSSolve(eps);
    PetscPopErrorHandler();
    PetscInt nconv = 0, its = 0;
    EPSGetConverged(eps, &nconv);
    EPSGetIterationNumber(eps, &its);
    report.iterations = static_cast<int>(its);
    if (solved == 0 && !c.failed) {
      Vec xr = nullptr, xi = nullptr;
      MatCreateVecs(A, &xr, nullptr);
      VecDuplicate(xr, &xi);
      vectors.resize(m, nconv);
      for (PetscInt j = 0; j < nconv; ++j) {
        PetscScalar kr = 0.0, ki = 0.0;
        EPSGetEigenpair(eps, j, &kr, &ki, xr, xi);
        multipliers.emplace_back(kr, ki);
        const PetscScalar *ar, *ai;
        VecGetArrayRead(xr, &ar);
        VecGetArrayRead(xi, &ai);
        for (PetscInt i = 0; i < m; ++i)
          vectors(i, j) = scale[i] * std::complex<double>(ar[i], ai[i]);
        VecRestoreArrayRead(xr, &ar);
        VecRestoreArrayRead(xi, &ai);
        vectors.col(j).normalize();
      }
      VecDestroy(&xr);
      VecDestroy(&xi);
    }
    report.converged = solved == 0 && !c.failed && nconv >= nev;
    if (!report.converged) {
      std::ostringstream os;
      os << "Krylov-Schur on the monodromy found " << nconv << " of the " << nev
         << " multipliers wanted in " << its << " restarts"
         << (c.failed ? " (a linearized revolution that is not finite)" : "")
         << "; ask for fewer (floquet.modes) or use floquet.method: dense";
      report.message = os.str();
    }
  }
  report.applications = c.applications;
  if (eps) EPSDestroy(&eps);
  if (A) MatDestroy(&A);
  return report;
}

}  // namespace colibri
