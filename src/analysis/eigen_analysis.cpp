#include "analysis/eigen_analysis.hpp"

#include "analysis/constraint_reduction.hpp"
#include "analysis/solver_runtime.hpp"
#include "analysis/spurious_damping.hpp"
#include "analysis/zero_roots.hpp"

#include <slepceps.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>

namespace colibri {

namespace {

constexpr Eigen::Index kDenseEigenLimit = 200;  // first-order pencil size solved densely
constexpr Eigen::Index kDenseFallbackLimit = 4000;  // dense when Krylov-Schur fails
constexpr double kInfiniteRoot = 1e6;  // |s| beyond this times w_ref: infinite
constexpr double kZeroPair = 1e-7;     // of w_ref: a real root below it is a rounding zero

using RowSparse = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

void check(PetscErrorCode ierr, const char* what) {
  if (ierr) throw std::runtime_error(std::string("eigen analysis: PETSc/SLEPc error in ") + what);
}

// A PETSc matrix that owns a copy of a row-major Eigen matrix.
Mat to_petsc(const RowSparse& A) {
  Mat m;
  const PetscInt n = static_cast<PetscInt>(A.rows());
  std::vector<PetscInt> nnz(static_cast<size_t>(n));
  for (PetscInt i = 0; i < n; ++i)
    nnz[static_cast<size_t>(i)] = A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i];
  check(MatCreateSeqAIJ(PETSC_COMM_SELF, n, n, 0, nnz.data(), &m), "MatCreateSeqAIJ");
  for (PetscInt i = 0; i < n; ++i) {
    const int b = A.outerIndexPtr()[i], e = A.outerIndexPtr()[i + 1];
    check(MatSetValues(m, 1, &i, e - b, A.innerIndexPtr() + b, A.valuePtr() + b, INSERT_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(m, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(m, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  return m;
}

// Repeated roots (identical blades: N equal blade modes in the rotating frame; collective
// and differential in multiblade coordinates) have no unique eigenvectors: the solver
// returns any basis of their eigenspace, a different mix at each sweep point, which
// scrambles labels and mode tracking. Each cluster of equal roots gets the basis that is
// purest in the coordinates: with the k coordinates S picked by a column-pivoted QR of
// V^T (V the cluster's vectors), W = V V_S^-1 has W_S = I (for identical blades in the
// rotating frame: one blade each).
void purify_degenerate(std::vector<EigenPair>& pairs) {
  size_t a = 0;
  while (a < pairs.size()) {
    size_t b = a + 1;
    const double tol = 1e-8 * std::max(1.0, std::abs(pairs[a].s));
    while (b < pairs.size() && std::abs(pairs[b].s - pairs[a].s) <= tol) ++b;
    const Eigen::Index k = static_cast<Eigen::Index>(b - a);
    if (k > 1) {
      const Eigen::Index n = pairs[a].q.size();
      Eigen::MatrixXcd V(n, k);
      for (Eigen::Index j = 0; j < k; ++j) V.col(j) = pairs[a + static_cast<size_t>(j)].q;
      const Eigen::ColPivHouseholderQR<Eigen::MatrixXcd> qr(V.transpose());
      Eigen::MatrixXcd VS(k, k);
      for (Eigen::Index i = 0; i < k; ++i) VS.row(i) = V.row(qr.colsPermutation().indices()[i]);
      const Eigen::FullPivLU<Eigen::MatrixXcd> lu(VS);
      if (lu.isInvertible()) {
        const Eigen::MatrixXcd W = V * lu.inverse();
        for (Eigen::Index j = 0; j < k; ++j)
          pairs[a + static_cast<size_t>(j)].q = W.col(j).normalized();
      }
    }
    a = b;
  }
}

// Displacement/energy share of a mode shape: flap, lag, torsion, axial, with the nodes'
// lumped mass and rotary inertia (diagonal blocks of M) in each node's own frame.
void classify(const RotorModel& rotor, const State& state, const SparseMatrix& M,
              const Eigen::VectorXcd& q, Mode& mode) {
  const Model& model = rotor.model;
  double e[4] = {0, 0, 0, 0};
  const Eigen::Index nn = static_cast<Eigen::Index>(model.nodes().size());
  mode.shape_real = Eigen::MatrixXd::Zero(nn, 6);
  mode.shape_imag = Eigen::MatrixXd::Zero(nn, 6);
  double max_disp = 0.0, max_rot = 0.0, e_hub = 0.0;
  for (Eigen::Index i = 0; i < nn; ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    for (int j = 0; j < 6; ++j) {
      mode.shape_real(i, j) = q[k + j].real();
      mode.shape_imag(i, j) = q[k + j].imag();
    }
    max_disp = std::max(max_disp, q.segment<3>(k).norm());
    max_rot = std::max(max_rot, q.segment<3>(k + 3).norm());
    const Mat3 Rt = state.nodes[static_cast<size_t>(i)].R.transpose();
    const Eigen::Vector3cd dx = Rt * q.segment<3>(k);
    const Eigen::Vector3cd dphi = Rt * q.segment<3>(k + 3);
    Mat3 Jr;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) Jr(a, b) = M.coeff(k + 3 + a, k + 3 + b);
    const Mat3 Jn = Rt * Jr * Rt.transpose();
    const double m = M.coeff(k, k);
    if (static_cast<int>(i) == rotor.hub_node) {  // elastic blades on a hub: its own share
      // Translation and (airframe roll and pitch) tilt.
      e_hub += m * q.segment<3>(k).squaredNorm() +
               (q.segment<3>(k + 3).adjoint() * Jr.cast<std::complex<double>>() *
                q.segment<3>(k + 3))(0, 0)
                   .real();
      continue;
    }
    e[0] += m * std::norm(dx[2]) + Jn(1, 1) * std::norm(dphi[1]);  // flap: w and its slope
    e[1] += m * std::norm(dx[1]) + Jn(2, 2) * std::norm(dphi[2]);  // lag: v and its slope
    e[2] += Jn(0, 0) * std::norm(dphi[0]);                         // torsion
    e[3] += m * std::norm(dx[0]);                                  // axial
  }
  const double total = e[0] + e[1] + e[2] + e[3];
  static const char* names[4] = {"flap", "lag", "torsion", "axial"};
  int best = 0;
  for (int j = 0; j < 4; ++j) {
    mode.share[j] = total > 0.0 ? e[j] / total : 0.0;
    if (mode.share[j] > mode.share[best]) best = j;
  }
  mode.label = names[best];
  // A hub node (elastic blades on a hub) that moves more than the blades' largest kind.
  if (e_hub > e[best]) mode.label = "hub";
  // Dynamic inflow states (first-order scalars with their own rates; the quasi-steady
  // momentum inflow is algebraic and follows the blades): a mode whose inflow part,
  // relative to the states' scales, outweighs the node displacements relative to the model
  // size is an inflow mode.
  double scalar_part = 0.0;
  for (size_t i = 0; i < model.scalars().size(); ++i) {
    const Scalar& sc = model.scalars()[i];
    if (model.dof_map().kind(model.scalar_dof(static_cast<int>(i))) != DofKind::first_order)
      continue;
    scalar_part =
        std::max(scalar_part, std::abs(q[model.scalar_dof(static_cast<int>(i))]) / sc.scale);
  }
  if (scalar_part > 0.0 && scalar_part > max_disp / model.length_scale()) mode.label = "inflow";
  // A model of generalized coordinates only (rigid blades on hinges, a hub): the kind of
  // the coordinate with the largest share, relative to its scale ("hub", "lag", "flap").
  if (model.nodes().empty() && !model.scalars().empty()) {
    double best_part = -1.0;
    for (size_t i = 0; i < model.scalars().size(); ++i) {
      const Scalar& sc = model.scalars()[i];
      if (!sc.second_order) continue;
      const double part = std::abs(q[model.scalar_dof(static_cast<int>(i))]) / sc.scale;
      if (part > best_part) {
        best_part = part;
        const size_t dot = sc.label.rfind('.');
        mode.label = sc.label.rfind("hub", 0) == 0 ? "hub"
                     : dot == std::string::npos    ? sc.label
                                                   : sc.label.substr(dot + 1);
      }
    }
  }
  // Unit largest displacement; a mode of rotations only (torsion, a free body's roll about
  // its axis) has unit largest rotation instead.
  const double scale = max_disp > 1e-9 * max_rot * model.length_scale() ? max_disp : max_rot;
  if (scale > 0.0) {
    mode.shape_real /= scale;
    mode.shape_imag /= scale;
  }
}

}  // namespace

LinearizedSystem linearize(Assembler& assembler, const State& state) {
  LinearizedSystem sys;
  sys.K = assembler.pattern();
  sys.G = assembler.pattern();
  sys.M = assembler.pattern();
  Eigen::VectorXd r(assembler.pattern().rows());
  assembler.assemble(state, JacobianCoefficients{1.0, 0.0, 0.0}, r, &sys.K);
  assembler.assemble(state, JacobianCoefficients{0.0, 1.0, 0.0}, r, &sys.G);
  assembler.assemble(state, JacobianCoefficients{0.0, 0.0, 1.0}, r, &sys.M);
  sys.K_spurious = spurious_stiffness(assembler.model(), state);
  return sys;
}

namespace {

// From the raw roots of the first-order pencil (with the displacement parts of their
// vectors): one of each conjugate pair, no infinite roots (dense solves), real pairs and
// rounding-level zeros as below.
std::vector<EigenPair> filter_roots(const std::vector<EigenPair>& raw, bool dense, double w_ref) {
  std::vector<EigenPair> pairs;
  auto infinite = [&](const std::complex<double>& s) {
    return !std::isfinite(std::abs(s)) || (dense && std::abs(s) > kInfiniteRoot * w_ref);
  };
  double spectrum = 0.0;
  for (const EigenPair& r : raw)
    if (!infinite(r.s)) spectrum = std::max(spectrum, std::abs(r.s));
  for (size_t j = 0; j < raw.size(); ++j) {
    const std::complex<double> s = raw[j].s;
    if (s.imag() < 0.0) continue;  // one of each conjugate pair
    if (infinite(s)) continue;
    // A real pair +-sigma (a rigid-body mode's defective zero pair split by rounding, or a
    // divergence of a conservative system) is one mode: keep its non-negative member.
    // A real root below kZeroPair w_ref (a few sqrt(eps) w_ref) is a member of a defective
    // zero pair split by rounding (free hinges or a free body at Omega = 0; its two members
    // need not come out symmetric, nor of opposite signs): zero.
    const bool rounding_zero = s.imag() == 0.0 && std::abs(s.real()) < kZeroPair * w_ref;
    bool paired = false;
    if (s.imag() == 0.0 && s.real() != 0.0 && !rounding_zero) {
      for (size_t k = 0; k < raw.size() && !paired; ++k) {
        const std::complex<double> o = raw[k].s;
        paired = k != j && o.imag() == 0.0 && !infinite(o) &&
                 std::abs(o.real() + s.real()) <= 1e-3 * std::abs(s.real());
      }
      if (paired && s.real() < 0.0) continue;
    }
    EigenPair pair;
    pair.s = s;
    if (rounding_zero || (paired && std::abs(s.real()) < 1e-6 * spectrum)) pair.s = 0.0;
    pair.q = raw[j].q;
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

// The last resort when SLEPc fails (its Schur reordering, LAPACK trexc, refuses nearly equal
// blocks: the repeated roots of identical blades on one hub): every root of the
// shift-inverted pencil (A - sigma B)^-1 B from Eigen's dense solver, which reorders nothing.
std::vector<EigenPair> solve_pencil_dense_eigen(const RowSparse& A, const RowSparse& B,
                                                Eigen::Index n, double shift, double w_ref) {
  const Eigen::MatrixXd Ad = Eigen::MatrixXd(A), Bd = Eigen::MatrixXd(B);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Ad - shift * Bd);
  const Eigen::MatrixXd C = lu.solve(Bd);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(C);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("eigen analysis: the dense eigen solver did not converge either");
  std::vector<EigenPair> raw;
  for (Eigen::Index j = 0; j < C.rows(); ++j) {
    const std::complex<double> mu = es.eigenvalues()[j];
    EigenPair r;
    r.s = std::abs(mu) > 0.0 ? shift + 1.0 / mu
                             : std::complex<double>(std::numeric_limits<double>::infinity(), 0.0);
    r.q = es.eigenvectors().col(j).head(n);
    raw.push_back(std::move(r));
  }
  return filter_roots(raw, true, w_ref);
}

// Solves A z = s B z (the first-order pencil of size 2n) into `pairs`: densely (every root)
// or by Krylov-Schur about the target. False when the solve itself fails.
bool solve_pencil(Mat pa, Mat pb, Eigen::Index n, bool dense, const EigenSpec& options,
                  double w_ref, std::vector<EigenPair>& pairs) {
  pairs.clear();
  EPS eps;
  ST st;
  KSP ksp;
  PC pc;
  check(EPSCreate(PETSC_COMM_SELF, &eps), "EPSCreate");
  check(EPSSetOperators(eps, pa, pb), "EPSSetOperators");
  check(EPSSetProblemType(eps, EPS_GNHEP), "EPSSetProblemType");
  // Small pencils (rigid-blade rotors, multiblade systems): every root, densely (LAPACK on
  // the shift-inverted operator); a Krylov method there cannot hold nev + extra vectors and
  // drops roots. Large ones: Krylov-Schur for the roots nearest the target.
  if (dense) check(EPSSetType(eps, EPSLAPACK), "EPSSetType");
  const int nev = dense ? static_cast<int>(2 * n)
                        : std::min<int>(2 * options.modes + 2, static_cast<int>(2 * n));
  check(EPSSetDimensions(eps, nev, PETSC_DEFAULT, PETSC_DEFAULT), "EPSSetDimensions");
  const double shift = -(options.target > 0.0 ? options.target : 1e-3);
  check(EPSSetTarget(eps, shift), "EPSSetTarget");
  check(EPSSetWhichEigenpairs(eps, EPS_TARGET_MAGNITUDE), "EPSSetWhichEigenpairs");
  check(EPSSetTolerances(eps, 1e-12, 500), "EPSSetTolerances");
  check(EPSGetST(eps, &st), "EPSGetST");
  check(STSetType(st, STSINVERT), "STSetType");
  check(STGetKSP(st, &ksp), "STGetKSP");
  check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCLU), "PCSetType");
  check(PCFactorSetMatSolverType(pc, MATSOLVERUMFPACK), "PCFactorSetMatSolverType");
  check(EPSSetFromOptions(eps), "EPSSetFromOptions");
  // The solve's own failures (LAPACK refusing to reorder nearly equal blocks of repeated
  // real roots in Krylov-Schur) are the caller's to handle, silently.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  const PetscErrorCode solved = EPSSolve(eps);
  PetscPopErrorHandler();
  if (solved) {
    EPSDestroy(&eps);
    return false;
  }
  PetscInt nconv = 0;
  check(EPSGetConverged(eps, &nconv), "EPSGetConverged");

  Vec xr, xi;
  check(MatCreateVecs(pa, &xr, nullptr), "MatCreateVecs");
  check(VecDuplicate(xr, &xi), "VecDuplicate");
  // The size of the spectrum found: a real pair +-sigma far below it is a zero pair split
  // by rounding (sigma ~ sqrt(machine epsilon) times the size), not a divergence.
  // An algebraic state (quasi-steady inflow: no mass, no damping) gives the pencil an
  // infinite root; the dense solver returns it as inf or a huge finite one. Not a mode, and
  // not part of the spectrum's size.
  std::vector<EigenPair> raw(static_cast<size_t>(nconv));
  for (PetscInt j = 0; j < nconv; ++j) {
    PetscScalar kr, ki;
    check(EPSGetEigenpair(eps, j, &kr, &ki, xr, xi), "EPSGetEigenpair");
    EigenPair& r = raw[static_cast<size_t>(j)];
    r.s = std::complex<double>(kr, ki);
    const PetscScalar *ar, *ai;
    check(VecGetArrayRead(xr, &ar), "VecGetArrayRead");
    check(VecGetArrayRead(xi, &ai), "VecGetArrayRead");
    r.q.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) r.q[i] = std::complex<double>(ar[i], ai[i]);
    check(VecRestoreArrayRead(xr, &ar), "VecRestoreArrayRead");
    check(VecRestoreArrayRead(xi, &ai), "VecRestoreArrayRead");
  }
  pairs = filter_roots(raw, dense, w_ref);
  VecDestroy(&xr);
  VecDestroy(&xi);
  EPSDestroy(&eps);
  return true;
}

std::vector<EigenPair> eigen_pairs_connected(const LinearizedSystem& sys, const EigenSpec& options) {
  const Eigen::Index n = sys.K.rows();
  // Block balance: w_ref^2 ~ |K| / |M| on the diagonals.
  double kmax = 0.0, mmax = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    kmax = std::max(kmax, std::abs(sys.K.coeff(i, i)));
    mmax = std::max(mmax, std::abs(sys.M.coeff(i, i)));
  }
  const double w_ref = (kmax > 0.0 && mmax > 0.0) ? std::sqrt(kmax / mmax) : 1.0;

  std::vector<Eigen::Triplet<double, int>> ta, tb;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    ta.emplace_back(ii, static_cast<int>(n) + ii, w_ref);
    tb.emplace_back(ii, ii, 1.0);
    ta.emplace_back(static_cast<int>(n) + ii, ii, 0.0);  // keep the diagonal structure full
  }
  for (int c = 0; c < sys.K.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(sys.K, c); it; ++it)
      ta.emplace_back(static_cast<int>(n) + it.row(), c, -it.value() / w_ref);
    for (SparseMatrix::InnerIterator it(sys.G, c); it; ++it)
      ta.emplace_back(static_cast<int>(n + it.row()), static_cast<int>(n) + c, -it.value());
    for (SparseMatrix::InnerIterator it(sys.M, c); it; ++it)
      tb.emplace_back(static_cast<int>(n + it.row()), static_cast<int>(n) + c, it.value());
  }
  RowSparse A(2 * n, 2 * n), B(2 * n, 2 * n);
  A.setFromTriplets(ta.begin(), ta.end());
  B.setFromTriplets(tb.begin(), tb.end());
  start_solver_runtime();  // SLEPc when first needed (analysis/solver_runtime.hpp)
  Mat pa = to_petsc(A), pb = to_petsc(B);

  // Small pencils (rigid-blade rotors, multiblade systems): every root, densely (LAPACK on
  // the shift-inverted operator); a Krylov method there cannot hold nev + extra vectors and
  // drops roots. Large ones: Krylov-Schur for the roots nearest the target, and densely
  // when Krylov-Schur fails (repeated real roots of identical blades with lag dampers).
  const bool dense = 2 * n <= kDenseEigenLimit;
  std::vector<EigenPair> pairs;
  bool solved = solve_pencil(pa, pb, n, dense, options, w_ref, pairs);
  if (!solved && !dense && 2 * n <= kDenseFallbackLimit)
    solved = solve_pencil(pa, pb, n, true, options, w_ref, pairs);
  MatDestroy(&pa);
  MatDestroy(&pb);
  if (!solved && 2 * n <= kDenseFallbackLimit) {
    pairs = solve_pencil_dense_eigen(A, B, n, -(options.target > 0.0 ? options.target : 1e-3),
                                     w_ref);
    solved = true;
  }
  if (!solved)
    throw std::runtime_error(
        "eigen analysis: the eigen solver (SLEPc Krylov-Schur) failed on a pencil of size " +
        std::to_string(2 * n) + ", too large for the dense fallbacks (" +
        std::to_string(kDenseFallbackLimit) + "); change eigen.modes or eigen.target");
  std::sort(pairs.begin(), pairs.end(),
            [](const EigenPair& a, const EigenPair& b) { return std::abs(a.s) < std::abs(b.s); });
  purify_degenerate(pairs);
  if (static_cast<int>(pairs.size()) > options.modes)
    pairs.resize(static_cast<size_t>(options.modes));
  return pairs;
}

// Connected components of the coupling graph of K, G and M (dofs that share an entry).
std::vector<std::vector<int>> components(const LinearizedSystem& sys) {
  const int n = static_cast<int>(sys.K.rows());
  std::vector<int> parent(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) parent[static_cast<size_t>(i)] = i;
  auto find = [&parent](int i) {
    while (parent[static_cast<size_t>(i)] != i)
      i = parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    return i;
  };
  for (const SparseMatrix* A : {&sys.K, &sys.G, &sys.M})
    for (int c = 0; c < A->outerSize(); ++c)
      for (SparseMatrix::InnerIterator it(*A, c); it; ++it)
        if (it.value() != 0.0) parent[static_cast<size_t>(find(static_cast<int>(it.row())))] = find(c);
  std::vector<int> index(static_cast<size_t>(n), -1);
  std::vector<std::vector<int>> out;
  for (int i = 0; i < n; ++i) {
    const int r = find(i);
    if (index[static_cast<size_t>(r)] < 0) {
      index[static_cast<size_t>(r)] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[static_cast<size_t>(index[static_cast<size_t>(r)])].push_back(i);
  }
  return out;
}

SparseMatrix restrict_to(const SparseMatrix& A, const std::vector<int>& dofs,
                         const std::vector<int>& local) {
  std::vector<Eigen::Triplet<double, int>> t;
  for (const int c : dofs)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it)
      if (local[static_cast<size_t>(it.row())] >= 0)
        t.emplace_back(local[static_cast<size_t>(it.row())], local[static_cast<size_t>(c)],
                       it.value());
  const int m = static_cast<int>(dofs.size());
  SparseMatrix B(m, m);
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

}  // namespace

std::vector<EigenPair> eigen_pairs(const LinearizedSystem& sys, const EigenSpec& options) {
  // Uncoupled parts (the blades of a rotor in vacuum) are solved apart: smaller pencils,
  // and no exactly repeated roots across identical parts, on which Krylov-Schur's Schur
  // reordering fails (LAPACK trexc).
  const std::vector<std::vector<int>> parts = components(sys);
  if (parts.size() <= 1) return eigen_pairs_connected(sys, options);
  std::vector<EigenPair> all;
  std::vector<int> local(static_cast<size_t>(sys.K.rows()), -1);
  for (const std::vector<int>& dofs : parts) {
    for (size_t i = 0; i < dofs.size(); ++i) local[static_cast<size_t>(dofs[i])] = static_cast<int>(i);
    LinearizedSystem sub{restrict_to(sys.M, dofs, local), restrict_to(sys.G, dofs, local),
                         restrict_to(sys.K, dofs, local), SparseMatrix()};
    bool empty = true;  // a part with no stiffness, damping or mass (an unused dof): no roots
    for (const SparseMatrix* A : {&sub.K, &sub.G, &sub.M}) empty = empty && A->norm() == 0.0;
    if (!empty)
      for (EigenPair& p : eigen_pairs_connected(sub, options)) {
        EigenPair q;
        q.s = p.s;
        q.q = Eigen::VectorXcd::Zero(sys.K.rows());
        for (size_t i = 0; i < dofs.size(); ++i) q.q[dofs[i]] = p.q[static_cast<Eigen::Index>(i)];
        all.push_back(std::move(q));
      }
    for (const int d : dofs) local[static_cast<size_t>(d)] = -1;
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const EigenPair& a, const EigenPair& b) { return std::abs(a.s) < std::abs(b.s); });
  purify_degenerate(all);
  if (static_cast<int>(all.size()) > options.modes) all.resize(static_cast<size_t>(options.modes));
  return all;
}

Mode mode_of(const EigenPair& pair) {
  Mode mode;
  mode.real = pair.s.real();
  mode.imag = pair.s.imag();
  mode.frequency = std::abs(pair.s);
  mode.damping_ratio = mode.frequency > 0.0 ? -pair.s.real() / mode.frequency : 0.0;
  mode.vector = pair.q.normalized();
  mode.spurious_real = pair.spurious_real;
  return mode;
}

std::vector<Mode> eigen_modes(const RotorModel& rotor, const State& state,
                              const LinearizedSystem& sys, const EigenSpec& options) {
  std::vector<EigenPair> pairs;
  if (has_constraints(rotor.model)) {
    // Joints: the roots of the constrained system, without the multipliers' infinite ones.
    const SparseMatrix N = constraint_null_space(rotor.model, sys);
    const LinearizedSystem reduced = reduce(sys, N);
    pairs = eigen_pairs(reduced, options);
    spurious_real_parts(reduced, pairs);
    const Eigen::SparseMatrix<std::complex<double>> Nc = N.cast<std::complex<double>>();
    for (EigenPair& p : pairs) p.q = Nc * p.q;
  } else {
    pairs = eigen_pairs(sys, options);
    spurious_real_parts(sys, pairs);
  }
  // A free structure's rigid-body roots, from the strain energy instead of the rounding
  // of the assembled K; their repeated zeros get the purest basis again.
  if (refine_zero_roots(rotor.model, state, sys, pairs).applied) purify_degenerate(pairs);
  std::vector<Mode> modes;
  for (const EigenPair& pair : pairs) {
    Mode mode = mode_of(pair);
    classify(rotor, state, sys.M, pair.q, mode);
    modes.push_back(std::move(mode));
  }
  return modes;
}

}  // namespace colibri
