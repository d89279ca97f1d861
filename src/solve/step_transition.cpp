// The step transition of the generalized-alpha scheme (solve/generalized_alpha.hpp): the
// derivative of y_{n+1} = (q, v, vdot, a)_{n+1} with respect to y_n, for Floquet analysis.
//
// The step solves F(u; y_n) = r(q_{n+1}, v_{n+1}, vdot_{n+1}) = 0 for its Newton unknown u
// (vdot_{n+1} for node and second-order dofs, the value for first-order and algebraic
// scalars), with every end quantity an explicit function of u and y_n (the update of
// update_kinematics). So
//   du/dy_n = -(dF/du)^-1 dF/dy_n,   dF/d. = K dq_{n+1}/d. + C dv_{n+1}/d. + M dvdot_{n+1}/d.,
// K, C, M the element Jacobian blocks at the end of the step. The kinematic maps, per node
// dof (a1 = a_{n+1}, s = (1 - alpha_f)/(1 - alpha_m)):
//   a1 = (alpha_f vdot_n + (1 - alpha_f) u - alpha_m a_n)/(1 - alpha_m),
//   dq = v_n + h (1/2 - beta) a_n + h beta a1,   v1 = v_n + h (1 - gamma) a_n + h gamma a1,
//   x1 = x_n + h dq_x,   dphi1 = exp(h dq_phi) dphi_n + T(h dq_phi) h d(dq_phi)
// (R_{n+1} = exp(h dq_phi) R_n perturbed on the left on both sides; T the left Jacobian of
// exp, which the Newton matrix approximates by the identity but the transition must not).
// Second-order scalars as the node translations; first-order and algebraic scalars:
// q1 = u, v1 = 2 (u - q_n)/h - v_n. These maps are diagonal per dof except the 3 x 3 blocks
// exp(psi) and T(psi) of each node's rotation, so dF/du keeps the model's sparsity pattern
// (the columns of a node share their rows) and is factored sparse; dF/dy_n Y is K and C
// times a few scaled copies of the rows of Y.
#include "solve/step_transition.hpp"

#include "math/rotation.hpp"
#include "model/model.hpp"
#include "solve/generalized_alpha.hpp"

namespace colibri {

bool GeneralizedAlpha::last_step_transition(const State& end, Eigen::MatrixXd& Phi) {
  const Eigen::Index m = 4 * model_.dof_count();
  return apply_last_step_transition(end, Eigen::MatrixXd::Identity(m, m), Phi);
}

bool GeneralizedAlpha::apply_last_step_transition(const State& end, const Eigen::MatrixXd& Y,
                                                  Eigen::MatrixXd& PhiY) {
  return capture_last_step_transition(end, transition_) && transition_.apply(Y, PhiY, transition_scratch_);
}

bool GeneralizedAlpha::capture_last_step_transition(const State& end, StepTransition& out) {
  if (last_substeps_ != 1) return false;
  return capture_transition(end, last_h_, a_start_, out);
}

bool GeneralizedAlpha::capture_transition(const State& end, double h, const Eigen::VectorXd& a_n,
                                          StepTransition& out) {
  const Eigen::Index n = model_.dof_count();
  StepTransition& t = out;
  t.model_ = nullptr;  // until captured whole
  t.h_ = h;
  t.s_ = (1.0 - alpha_f_) / (1.0 - alpha_m_);
  t.a_vd_ = alpha_f_ / (1.0 - alpha_m_);
  t.a_a_ = -alpha_m_ / (1.0 - alpha_m_);
  t.q_v_ = h;
  t.q_d_ = h * h * beta_ * t.a_vd_;
  t.q_a_ = h * h * (0.5 - beta_) + h * h * beta_ * t.a_a_;
  t.q_u_ = h * h * beta_ * t.s_;
  t.v_d_ = h * gamma_ * t.a_vd_;
  t.v_a_ = h * (1.0 - gamma_) + h * gamma_ * t.a_a_;
  t.v_u_ = h * gamma_ * t.s_;
  const double q_u = t.q_u_, v_u = t.v_u_;

  // Node rotations: psi = h dq_phi of the step.
  const size_t nodes = model_.nodes().size();
  t.exp_.assign(nodes, Mat3::Identity());
  t.tangent_.assign(nodes, Mat3::Identity());
  for (size_t i = 0; i < nodes; ++i) {
    const int d = model_.first_dof(static_cast<int>(i));
    if (d < 0) continue;
    const Vec3 psi = h * (v_base_.segment<3>(d + 3) + h * (0.5 - beta_) * a_n.segment<3>(d + 3) +
                          h * beta_ * a_.segment<3>(d + 3));
    t.tangent_[i] = tangent_so3(psi);
    t.exp_[i] = exp_so3(psi);
  }
  const std::vector<Mat3>& T = t.tangent_;

  // K, C, M at the end of the step. The constraint rows (they enter K only) are scaled as
  // in the step, by 1 / (h^2 beta'), so that dF/du stays well conditioned as h shrinks; a
  // row scaling cancels in du/dy.
  if (M_.nonZeros() == 0) M_ = Fu_ = assembler_.pattern();
  if (t.K_.nonZeros() == 0) t.K_ = t.C_ = assembler_.pattern();
  assembler_.assemble(end, JacobianCoefficients{1.0, 0.0, 0.0}, r_, &t.K_, 1.0 / q_u);
  assembler_.assemble(end, JacobianCoefficients{0.0, 1.0, 0.0}, r_, &t.C_);
  assembler_.assemble(end, JacobianCoefficients{0.0, 0.0, 1.0}, r_, &M_);

  // dF/du = K dq1/du + C dv1/du + M, in the same pattern: column j takes K's columns of its
  // own 3 x 3 block (node rotations: q_u T(:, b)) or its own (q_u; first-order: 1).
  const DofMap& dofs = model_.dof_map();
  const int* outer = Fu_.outerIndexPtr();
  const double *Kv = t.K_.valuePtr(), *Cv = t.C_.valuePtr(), *Mv = M_.valuePtr();
  double* Fv = Fu_.valuePtr();
  for (Eigen::Index j = 0; j < n; ++j) {
    const int begin = outer[j], rows = outer[j + 1] - outer[j];
    double cv = v_u, cq = q_u;
    if (!dofs.second_order(static_cast<int>(j))) {
      cq = 1.0;
      cv = 2.0 / h;
    }
    for (int e = 0; e < rows; ++e) Fv[begin + e] = cv * Cv[begin + e] + Mv[begin + e];
    const int node = j < model_.node_dof_count() ? dof_node_[static_cast<size_t>(j)] : -1;
    const int local = node >= 0 ? static_cast<int>(j) - model_.first_dof(node) : 0;
    if (node < 0 || local < 3) {
      for (int e = 0; e < rows; ++e) Fv[begin + e] += cq * Kv[begin + e];
      continue;
    }
    const int first = model_.first_dof(node) + 3;  // the rotation columns share rows
    for (int a = 0; a < 3; ++a) {
      const double c = q_u * T[static_cast<size_t>(node)](a, local - 3);
      const int source = outer[first + a];
      for (int e = 0; e < rows; ++e) Fv[begin + e] += c * Kv[source + e];
    }
  }
  if (!t.Fu_lu_.factorize(Fu_) || !(t.Fu_lu_.rcond() > 1e-14)) return false;
  t.u_in_q_.resize(n);
  t.u_in_v_.resize(n);
  for (Eigen::Index d = 0; d < n; ++d) {
    const bool first_order = !dofs.second_order(static_cast<int>(d));
    t.u_in_q_[d] = first_order ? 1.0 : q_u;
    t.u_in_v_[d] = first_order ? 2.0 / h : v_u;
  }
  // The parameters' columns: du = -(dF/du)^-1 dr/dp_j, with r_ (of the M assembly,
  // constraint rows unscaled) the residual at the end with the step's own inputs; the
  // constraint rows of dr/dp scaled by 1 / q_u as dF/du's are (from K's).
  const int m = input_schedules_ ? static_cast<int>(input_schedules_->size()) : 0;
  t.inputs_.resize(4 * n, m);
  if (m > 0) input_residual_.resize(n);
  for (int j = 0; j < m; ++j) {
    input_state_ = end;  // into the storage of the last copy: no allocation after the first
    (*input_schedules_)[static_cast<size_t>(j)]->set(end.time, input_state_);
    assembler_.assemble(input_state_, JacobianCoefficients{0.0, 0.0, 1.0}, input_residual_, nullptr);
    Eigen::VectorXd& du = input_residual_;
    du = (r_ - du) / input_step_;
    for (Eigen::Index d = model_.node_dof_count(); d < n; ++d)
      if (dofs.kind(static_cast<int>(d)) == DofKind::multiplier) du[d] /= q_u;
    t.Fu_lu_.solve(du);
    auto col = t.inputs_.col(j);
    col.segment(0, n) = t.u_in_q_.cwiseProduct(du);
    col.segment(n, n) = t.u_in_v_.cwiseProduct(du);
    col.segment(2 * n, n) = du;
    col.segment(3 * n, n) = t.s_ * du;
    for (size_t i = 0; i < nodes; ++i) {  // rotations: q_u T du
      const int d = model_.first_dof(static_cast<int>(i));
      if (d >= 0) col.segment<3>(d + 3) = q_u * (T[i] * du.segment<3>(d + 3));
    }
  }
  t.model_ = &model_;
  return true;
}

Eigen::Index StepTransition::rows() const { return model_ ? 4 * model_->dof_count() : 0; }

bool StepTransition::apply(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
                           TransitionScratch& w) const {
  if (!model_) return false;
  const Model& model = *model_;
  const Eigen::Index n = model.dof_count(), k = Y.cols();
  if (Y.rows() != 4 * n || &Y == &PhiY) return false;
  const double h = h_;
  const auto YQ = Y.topRows(n), YV = Y.middleRows(n, n), YD = Y.middleRows(2 * n, n),
             YA = Y.bottomRows(n);

  // Zq = dq1/dy_n Y, Zv = dv1/dy_n Y (the parts through y_n at fixed u).
  Eigen::MatrixXd& Zq = w.Zq;
  Eigen::MatrixXd& Zv = w.Zv;
  Zq.resize(n, k);
  Zv.resize(n, k);
  Zq.noalias() = q_v_ * YV + q_d_ * YD + q_a_ * YA;  // the rate terms, before T
  Zv.noalias() = YV + v_d_ * YD + v_a_ * YA;
  // Node rotations: exp(psi) on Q, T(psi) on the rate terms.
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int d = model.first_dof(static_cast<int>(i));
    if (d < 0) continue;
    Zq.middleRows<3>(d) += YQ.middleRows<3>(d);
    Zq.middleRows<3>(d + 3) = exp_[i] * YQ.middleRows<3>(d + 3) + tangent_[i] * Zq.middleRows<3>(d + 3);
  }
  const DofMap& dofs = model.dof_map();
  for (size_t i = 0; i < model.scalars().size(); ++i) {
    const int d = model.scalar_dof(static_cast<int>(i));
    if (dofs.second_order(d)) {
      Zq.row(d) += YQ.row(d);
    } else {  // q1 = u; v1 = 2 (u - q_n)/h - v_n
      Zq.row(d).setZero();
      Zv.row(d) = -2.0 / h * YQ.row(d) - YV.row(d);
    }
  }

  // du = -(dF/du)^-1 (K Zq + C Zv); then the end state's rows.
  Eigen::MatrixXd& du = w.rhs;
  du.resize(n, k);
  du.noalias() = K_ * Zq;
  du.noalias() += C_ * Zv;
  du = -du;
  Fu_lu_.solve(du);
  PhiY.resize(4 * n, k);
  PhiY.topRows(n) = Zq;
  PhiY.middleRows(n, n) = Zv;
  PhiY.middleRows(2 * n, n) = du;
  PhiY.bottomRows(n) = a_vd_ * YD + a_a_ * YA + s_ * du;
  PhiY.topRows(n).noalias() += u_in_q_.asDiagonal() * du;  // the u terms of q1 and v1
  PhiY.middleRows(n, n).noalias() += u_in_v_.asDiagonal() * du;
  for (size_t i = 0; i < model.nodes().size(); ++i) {  // rotations: q_u T du, not q_u du
    const int d = model.first_dof(static_cast<int>(i));
    if (d < 0) continue;
    PhiY.middleRows<3>(d + 3).noalias() += q_u_ * (tangent_[i] - Mat3::Identity()) * du.middleRows<3>(d + 3);
  }
  return PhiY.allFinite();
}

}  // namespace colibri
