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
#include "math/rotation.hpp"
#include "solve/generalized_alpha.hpp"

namespace colibri {

bool GeneralizedAlpha::last_step_transition(const State& end, Eigen::MatrixXd& Phi) {
  const Eigen::Index m = 4 * model_.dof_count();
  return apply_last_step_transition(end, Eigen::MatrixXd::Identity(m, m), Phi);
}

bool GeneralizedAlpha::apply_last_step_transition(const State& end, const Eigen::MatrixXd& Y,
                                                  Eigen::MatrixXd& PhiY) {
  const Eigen::Index n = model_.dof_count(), k = Y.cols();
  if (last_substeps_ != 1 || Y.rows() != 4 * n || &Y == &PhiY) return false;
  const double h = last_h_;
  const double s = (1.0 - alpha_f_) / (1.0 - alpha_m_);
  const double a_vd = alpha_f_ / (1.0 - alpha_m_), a_a = -alpha_m_ / (1.0 - alpha_m_);
  // Newmark coefficients of q1 and v1 on (v_n, vdot_n, a_n, u) (rotations: times T).
  const double q_v = h, q_d = h * h * beta_ * a_vd, q_a = h * h * (0.5 - beta_) + h * h * beta_ * a_a,
               q_u = h * h * beta_ * s;
  const double v_d = h * gamma_ * a_vd, v_a = h * (1.0 - gamma_) + h * gamma_ * a_a,
               v_u = h * gamma_ * s;
  const auto YQ = Y.topRows(n), YV = Y.middleRows(n, n), YD = Y.middleRows(2 * n, n),
             YA = Y.bottomRows(n);

  // Zq = dq1/dy_n Y, Zv = dv1/dy_n Y (the parts through y_n at fixed u).
  Zq_.resize(n, k);
  Zv_.resize(n, k);
  Zq_.noalias() = q_v * YV + q_d * YD + q_a * YA;  // the rate terms, before T
  Zv_.noalias() = YV + v_d * YD + v_a * YA;
  // Node rotations: exp(psi) on Q, T(psi) on the rate terms; psi = h dq_phi of the step.
  std::vector<Mat3>& T = tangent_;
  for (size_t i = 0; i < model_.nodes().size(); ++i) {
    const int d = model_.first_dof(static_cast<int>(i));
    if (d < 0) continue;
    const Vec3 psi = h * (v_base_.segment<3>(d + 3) + h * (0.5 - beta_) * a_start_.segment<3>(d + 3) +
                          h * beta_ * a_.segment<3>(d + 3));
    T[i] = tangent_so3(psi);
    Zq_.middleRows<3>(d) += YQ.middleRows<3>(d);
    Zq_.middleRows<3>(d + 3) = exp_so3(psi) * YQ.middleRows<3>(d + 3) + T[i] * Zq_.middleRows<3>(d + 3);
  }
  const DofMap& dofs = model_.dof_map();
  for (size_t i = 0; i < model_.scalars().size(); ++i) {
    const int d = model_.scalar_dof(static_cast<int>(i));
    if (dofs.second_order(d)) {
      Zq_.row(d) += YQ.row(d);
    } else {  // q1 = u; v1 = 2 (u - q_n)/h - v_n
      Zq_.row(d).setZero();
      Zv_.row(d) = -2.0 / h * YQ.row(d) - YV.row(d);
    }
  }

  // K, C, M at the end of the step. The constraint rows (they enter K only) are scaled as
  // in the step, by 1 / (h^2 beta'), so that dF/du stays well conditioned as h shrinks; a
  // row scaling cancels in du/dy.
  if (K_.nonZeros() == 0) K_ = C_ = M_ = Fu_ = assembler_.pattern();
  assembler_.assemble(end, JacobianCoefficients{1.0, 0.0, 0.0}, r_, &K_, 1.0 / q_u);
  assembler_.assemble(end, JacobianCoefficients{0.0, 1.0, 0.0}, r_, &C_);
  assembler_.assemble(end, JacobianCoefficients{0.0, 0.0, 1.0}, r_, &M_);

  // dF/du = K dq1/du + C dv1/du + M, in the same pattern: column j takes K's columns of its
  // own 3 x 3 block (node rotations: q_u T(:, b)) or its own (q_u; first-order: 1).
  const int* outer = Fu_.outerIndexPtr();
  const double *Kv = K_.valuePtr(), *Cv = C_.valuePtr(), *Mv = M_.valuePtr();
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
  if (!transition_lu_.factorize(Fu_) || !(transition_lu_.rcond() > 1e-14)) return false;

  // du = -(dF/du)^-1 (K Zq + C Zv); then the end state's rows.
  rhs_.resize(n, k);
  rhs_.noalias() = K_ * Zq_;
  rhs_.noalias() += C_ * Zv_;
  rhs_ = -rhs_;
  transition_lu_.solve(rhs_);  // now du
  const Eigen::MatrixXd& du = rhs_;
  PhiY.resize(4 * n, k);
  PhiY.topRows(n) = Zq_;
  PhiY.middleRows(n, n) = Zv_;
  PhiY.middleRows(2 * n, n) = du;
  PhiY.bottomRows(n) = a_vd * YD + a_a * YA + s * du;
  for (Eigen::Index d = 0; d < n; ++d) {  // the u terms of q1 and v1
    const bool first_order = !dofs.second_order(static_cast<int>(d));
    PhiY.row(d) += (first_order ? 1.0 : q_u) * du.row(d);
    PhiY.row(n + d) += (first_order ? 2.0 / h : v_u) * du.row(d);
  }
  for (size_t i = 0; i < model_.nodes().size(); ++i) {  // rotations: q_u T du, not q_u du
    const int d = model_.first_dof(static_cast<int>(i));
    if (d < 0) continue;
    PhiY.middleRows<3>(d + 3).noalias() += q_u * (T[i] - Mat3::Identity()) * du.middleRows<3>(d + 3);
  }
  return PhiY.allFinite();
}

}  // namespace colibri
