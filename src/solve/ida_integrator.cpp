#include "solve/ida_integrator.hpp"

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <string>

#include "math/rotation.hpp"
#include "model/assembly.hpp"
#include "solve/sparse_lu.hpp"

namespace colibri {

// y per active node k (12 entries from 12 k): x (3), psi (3), v (3), w (3).
struct IdaIntegrator::Impl {
  const Model& model;
  const InputSchedule& inputs;  // the caller keeps it alive
  double rtol, atol;
  Assembler assembler;
  State reference;  // orientations R_0 at the start
  State work;       // the state rebuilt from y, y'
  Eigen::VectorXd r;
  SUNContext ctx = nullptr;
  N_Vector yy = nullptr, yp = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  std::string message;

  Impl(const Model& m, const InputSchedule& d, double rt, double at)
      : model(m), inputs(d), rtol(rt), atol(at), assembler(m), r(m.dof_count()) {}

  std::vector<int> active() const {
    std::vector<int> nodes;
    for (size_t i = 0; i < model.nodes().size(); ++i)
      if (model.first_dof(static_cast<int>(i)) >= 0) nodes.push_back(static_cast<int>(i));
    return nodes;
  }

  // Rebuilds work (positions, orientations, velocities, accelerations) from y and y'.
  void unpack(double t, const double* y, const double* ydot) {
    work.time = t;
    inputs.set(t, work);
    for (size_t i = 0; i < model.nodes().size(); ++i) {
      const int k = model.first_dof(static_cast<int>(i));
      if (k < 0) continue;
      const int j = 2 * k;  // 12 per node
      NodeState& n = work.nodes[i];
      n.x = Eigen::Map<const Vec3>(y + j);
      n.R = exp_so3(Eigen::Map<const Vec3>(y + j + 3)) * reference.nodes[i].R;
      n.v = Eigen::Map<const Vec3>(y + j + 6);
      n.w = Eigen::Map<const Vec3>(y + j + 9);
      if (ydot) {
        n.a = Eigen::Map<const Vec3>(ydot + j + 6);
        n.wd = Eigen::Map<const Vec3>(ydot + j + 9);
      }
    }
  }

  static int residual(sunrealtype t, N_Vector y, N_Vector yd, N_Vector res, void* user) {
    Impl& self = *static_cast<Impl*>(user);
    const double* Y = N_VGetArrayPointer(y);
    const double* YD = N_VGetArrayPointer(yd);
    double* F = N_VGetArrayPointer(res);
    self.unpack(t, Y, YD);
    self.assembler.assemble(self.work, JacobianCoefficients{0.0, 0.0, 0.0}, self.r, nullptr);
    for (size_t i = 0; i < self.model.nodes().size(); ++i) {
      const int k = self.model.first_dof(static_cast<int>(i));
      if (k < 0) continue;
      const int j = 2 * k;
      const Vec3 psi = Eigen::Map<const Vec3>(Y + j + 3);
      Eigen::Map<Vec3>(F + j) = Eigen::Map<const Vec3>(YD + j) - Eigen::Map<const Vec3>(Y + j + 6);
      Eigen::Map<Vec3>(F + j + 3) = Eigen::Map<const Vec3>(YD + j + 3) -
                                    tangent_inverse_so3(psi) * Eigen::Map<const Vec3>(Y + j + 9);
      Eigen::Map<Vec3>(F + j + 6) = self.r.segment<3>(k);
      Eigen::Map<Vec3>(F + j + 9) = self.r.segment<3>(k + 3);
    }
    return std::isfinite(self.r.norm()) ? 0 : 1;  // 1: recoverable, IDA cuts the step
  }

  ~Impl() {
    if (mem) IDAFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (yy) N_VDestroy(yy);
    if (yp) N_VDestroy(yp);
    if (ctx) SUNContext_Free(&ctx);
  }
};

IdaIntegrator::IdaIntegrator(const Model& model, const InputSchedule& inputs, double rtol,
                             double atol)
    : impl_(std::make_unique<Impl>(model, inputs, rtol, atol)) {}

IdaIntegrator::~IdaIntegrator() = default;

bool IdaIntegrator::initialize(const State& state) {
  Impl& s = *impl_;
  if (!s.model.scalars().empty()) {
    s.message = "the IDA reference integrator handles structural models only (this model has " +
                std::to_string(s.model.scalars().size()) +
                " inflow states); use the generalized-alpha march";
    return false;
  }
  s.reference = state;
  s.work = state;
  const sunindextype n = 2 * s.model.dof_count();
  if (SUNContext_Create(nullptr, &s.ctx) != 0) {
    s.message = "SUNContext_Create failed";
    return false;
  }
  s.yy = N_VNew_Serial(n, s.ctx);
  s.yp = N_VNew_Serial(n, s.ctx);
  double* y = N_VGetArrayPointer(s.yy);
  double* yd = N_VGetArrayPointer(s.yp);
  // Consistent accelerations: M vdot = -r(q, v, 0, t).
  s.inputs.set(state.time, s.work);
  for (auto& nd : s.work.nodes) nd.a = nd.wd = Vec3::Zero();
  SparseMatrix M = s.assembler.pattern();
  s.assembler.assemble(s.work, JacobianCoefficients{0.0, 0.0, 1.0}, s.r, &M);
  SparseLU lu;
  if (!lu.factorize(M)) {
    s.message = "singular mass matrix: " + lu.message();
    return false;
  }
  Eigen::VectorXd vdot = -s.r;
  lu.solve(vdot);
  for (size_t i = 0; i < s.model.nodes().size(); ++i) {
    const int k = s.model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    const int j = 2 * k;
    const NodeState& nd = state.nodes[i];
    Eigen::Map<Vec3>(y + j) = nd.x;
    Eigen::Map<Vec3>(y + j + 3) = Vec3::Zero();
    Eigen::Map<Vec3>(y + j + 6) = nd.v;
    Eigen::Map<Vec3>(y + j + 9) = nd.w;
    Eigen::Map<Vec3>(yd + j) = nd.v;
    Eigen::Map<Vec3>(yd + j + 3) = nd.w;  // T(0)^-1 = I
    Eigen::Map<Vec3>(yd + j + 6) = vdot.segment<3>(k);
    Eigen::Map<Vec3>(yd + j + 9) = vdot.segment<3>(k + 3);
  }
  s.mem = IDACreate(s.ctx);
  if (!s.mem || IDAInit(s.mem, Impl::residual, state.time, s.yy, s.yp) != IDA_SUCCESS ||
      IDASStolerances(s.mem, s.rtol, s.atol) != IDA_SUCCESS ||
      IDASetUserData(s.mem, &s) != IDA_SUCCESS) {
    s.message = "IDA set-up failed";
    return false;
  }
  s.A = SUNDenseMatrix(n, n, s.ctx);
  s.LS = SUNLinSol_Dense(s.yy, s.A, s.ctx);
  if (IDASetLinearSolver(s.mem, s.LS, s.A) != IDA_SUCCESS) {
    s.message = "IDA linear solver set-up failed";
    return false;
  }
  IDASetMaxNumSteps(s.mem, 1000000);
  return true;
}

bool IdaIntegrator::advance(double t_out, State& state) {
  Impl& s = *impl_;
  sunrealtype t_reached = 0.0;
  const int flag = IDASolve(s.mem, t_out, &t_reached, s.yy, s.yp, IDA_NORMAL);
  if (flag < 0) {
    s.message =
        "IDA failed at t = " + std::to_string(t_reached) + " s (flag " + std::to_string(flag) + ")";
    return false;
  }
  s.unpack(t_reached, N_VGetArrayPointer(s.yy), N_VGetArrayPointer(s.yp));
  state = s.work;
  return true;
}

IdaStatistics IdaIntegrator::statistics() const {
  IdaStatistics st;
  long v = 0;
  int order = 0;
  IDAGetNumSteps(impl_->mem, &v);
  st.steps = v;
  IDAGetNumResEvals(impl_->mem, &v);
  st.residual_evaluations = v;
  IDAGetNumJacEvals(impl_->mem, &v);
  st.jacobian_evaluations = v;
  IDAGetNumNonlinSolvIters(impl_->mem, &v);
  st.nonlinear_iterations = v;
  IDAGetLastOrder(impl_->mem, &order);
  st.last_order = order;
  return st;
}

const std::string& IdaIntegrator::message() const { return impl_->message; }

}  // namespace colibri
