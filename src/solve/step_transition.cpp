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
// First-order and algebraic scalars: q1 = u, v1 = 2 (u - q_n)/h - v_n.
#include <Eigen/LU>

#include "math/rotation.hpp"
#include "solve/generalized_alpha.hpp"

namespace colibri {

bool GeneralizedAlpha::last_step_transition(const State& end, Eigen::MatrixXd& Phi) {
  if (last_substeps_ != 1) return false;
  const Eigen::Index n = model_.dof_count();
  const double h = last_h_;
  const double am = alpha_m_, af = alpha_f_;
  const double s = (1.0 - af) / (1.0 - am);
  const double a_vd = af / (1.0 - am), a_a = -am / (1.0 - am);  // da1/dvdot_n, da1/da_n

  // Kinematic maps: X_q = dq_{n+1}/d(y_n, u), X_v = dv_{n+1}/d(y_n, u), X_a = da_{n+1}/d(.);
  // columns [Q | V | D | A | u], each block n wide.
  const Eigen::Index Q = 0, V = n, D = 2 * n, A = 3 * n, U = 4 * n;
  Xq_.setZero(n, 5 * n);  // allocates on the first call only
  Xv_.setZero(n, 5 * n);
  Xa_.setZero(n, 5 * n);
  Eigen::MatrixXd &Xq = Xq_, &Xv = Xv_, &Xa = Xa_;
  for (Eigen::Index d = 0; d < n; ++d) {  // a1 alike for every dof (update_kinematics)
    Xa(d, D + d) = a_vd;
    Xa(d, A + d) = a_a;
    Xa(d, U + d) = s;
  }
  // Newmark (node translations and second-order scalars: `block` the identity; node
  // rotations: E on q_n and h T on the rate terms).
  auto newmark = [&](Eigen::Index d, int size, const Mat3& E, const Mat3& T) {
    for (int i = 0; i < size; ++i)
      for (int j = 0; j < size; ++j) {
        const double e = size == 3 ? E(i, j) : 1.0, t = size == 3 ? T(i, j) : 1.0;
        const Eigen::Index r = d + i, c = d + j;
        Xq(r, Q + c) = e;
        Xq(r, V + c) = h * t;
        Xq(r, D + c) = h * h * beta_ * a_vd * t;
        Xq(r, A + c) = (h * h * (0.5 - beta_) + h * h * beta_ * a_a) * t;
        Xq(r, U + c) = h * h * beta_ * s * t;
      }
    for (int i = 0; i < size; ++i) {
      const Eigen::Index r = d + i;
      Xv(r, V + r) = 1.0;
      Xv(r, D + r) = h * gamma_ * a_vd;
      Xv(r, A + r) = h * (1.0 - gamma_) + h * gamma_ * a_a;
      Xv(r, U + r) = h * gamma_ * s;
    }
  };
  const Mat3 I = Mat3::Identity();
  for (size_t i = 0; i < model_.nodes().size(); ++i) {
    const int k = model_.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    // h dq_phi, the rotation of the step, from the start and end algorithmic states.
    const Vec3 psi = h * (v_base_.segment<3>(k + 3) + h * (0.5 - beta_) * a_start_.segment<3>(k + 3) +
                          h * beta_ * a_.segment<3>(k + 3));
    newmark(k, 3, I, I);
    newmark(k + 3, 3, exp_so3(psi), tangent_so3(psi));
  }
  for (size_t i = 0; i < model_.scalars().size(); ++i) {
    const Eigen::Index d = model_.scalar_dof(static_cast<int>(i));
    if (model_.scalars()[i].second_order) {
      newmark(d, 1, I, I);
      continue;
    }
    Xq(d, U + d) = 1.0;
    Xv(d, Q + d) = -2.0 / h;
    Xv(d, V + d) = -1.0;
    Xv(d, U + d) = 2.0 / h;
  }

  // K, C, M at the end of the step. The constraint rows (they enter K only) are scaled as
  // in the step, by 1 / (h^2 beta'), so that dF/du stays well conditioned as h shrinks; a
  // row scaling cancels in du/dy.
  if (K_.nonZeros() == 0) K_ = C_ = M_ = assembler_.pattern();
  JacobianCoefficients k_only{1.0, 0.0, 0.0};
  k_only.constraint_scale = 1.0 / (h * h * beta_ * s);
  assembler_.assemble(end, k_only, r_, &K_);
  assembler_.assemble(end, JacobianCoefficients{0.0, 1.0, 0.0}, r_, &C_);
  assembler_.assemble(end, JacobianCoefficients{0.0, 0.0, 1.0}, r_, &M_);
  // dvdot_{n+1}/du: the identity on node and second-order columns; M has no other columns.
  F_.resize(n, 5 * n);  // [dF/dy_n | dF/du - M]
  F_.noalias() = K_ * Xq;
  F_.noalias() += C_ * Xv;
  for (int k = 0; k < M_.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(M_, k); it; ++it) F_(it.row(), U + it.col()) += it.value();
  transition_lu_.compute(F_.rightCols(n));
  if (!(transition_lu_.rcond() > 1e-14)) return false;
  du_.resize(n, 4 * n);
  du_.noalias() = transition_lu_.solve(F_.leftCols(4 * n));
  du_ = -du_;  // du/dy_n, n x 4n

  Phi.resize(4 * n, 4 * n);
  Phi.topRows(n) = Xq.leftCols(4 * n);
  Phi.topRows(n).noalias() += Xq.rightCols(n) * du_;
  Phi.middleRows(n, n) = Xv.leftCols(4 * n);
  Phi.middleRows(n, n).noalias() += Xv.rightCols(n) * du_;
  Phi.middleRows(2 * n, n) = du_;
  Phi.bottomRows(n) = Xa.leftCols(4 * n);
  Phi.bottomRows(n).noalias() += Xa.rightCols(n) * du_;
  return Phi.allFinite();
}

}  // namespace colibri
