#include "structure/finite_volume_beam.hpp"

#include <cmath>

#include "math/rotation.hpp"
#include "structure/beam_interpolation.hpp"

namespace colibri {

namespace {

using Mat18 = Eigen::Matrix<double, 18, 18>;

}  // namespace

std::array<double, 3> FiniteVolumeBeam::shape(double xi) {
  return {0.5 * xi * (xi - 1.0), 1.0 - xi * xi, 0.5 * xi * (xi + 1.0)};
}

std::array<double, 3> FiniteVolumeBeam::shape_derivative(double xi) {
  return {xi - 0.5, -2.0 * xi, xi + 0.5};
}

FiniteVolumeBeam::FiniteVolumeBeam(std::string label, const std::array<int, 3>& nodes,
                                   const std::array<Vec3, 3>& x0, const std::array<Mat3, 3>& R0,
                                   const std::array<Mat6, 2>& stiffness,
                                   const std::array<RigidInertia, 3>& inertia,
                                   const std::array<Mat6, 2>& damping)
    : label_(std::move(label)),
      nodes_(nodes),
      stiffness_(stiffness),
      damping_(damping),
      damped_(!damping[0].isZero(0.0) || !damping[1].isZero(0.0)),
      inertia_(inertia) {
  std::array<NodeState, 3> ref;
  for (size_t i = 0; i < 3; ++i) {
    ref[i].x = x0[i];
    ref[i].R = R0[i];
  }
  const std::array<const NodeState*, 3> n = {&ref[0], &ref[1], &ref[2]};
  for (int g = 0; g < 2; ++g) {
    const double xi = g == 0 ? -xi_eval : xi_eval;
    const std::array<double, 3> dN = shape_derivative(xi);
    jacobian_[static_cast<size_t>(g)] = (dN[0] * x0[0] + dN[1] * x0[1] + dN[2] * x0[2]).norm();
    BeamPointKinematics k;
    interpolate_beam(n, xi, jacobian_[static_cast<size_t>(g)], false, k);
    strain0_[static_cast<size_t>(g)].head<3>() = k.R.transpose() * k.dp_ds;
    strain0_[static_cast<size_t>(g)].tail<3>() = k.R.transpose() * k.k;
  }
}

FiniteVolumeBeam::PointLoads FiniteVolumeBeam::evaluate(const State& state, int g) const {
  const std::array<const NodeState*, 3> n = {&state.nodes[static_cast<size_t>(nodes_[0])],
                                             &state.nodes[static_cast<size_t>(nodes_[1])],
                                             &state.nodes[static_cast<size_t>(nodes_[2])]};
  const size_t gi = static_cast<size_t>(g);
  BeamPointKinematics k;
  BeamPointRates rates;
  interpolate_beam(n, g == 0 ? -xi_eval : xi_eval, jacobian_[gi], false, k, true, &rates);
  PointLoads out;
  out.strain.head<3>() = k.R.transpose() * k.dp_ds;
  out.strain.tail<3>() = k.R.transpose() * k.k;
  out.strain -= strain0_[gi];
  out.strain_rate << rates.nu_dot, rates.kappa_dot;
  Vec6 loads = stiffness_[gi] * out.strain;
  if (damped_) loads.noalias() += damping_[gi] * out.strain_rate;
  out.force = k.R * loads.head<3>();
  out.moment = k.R * loads.tail<3>();
  out.position = k.p;
  return out;
}

void FiniteVolumeBeam::add_energy(const State& state, EnergyBalance& balance) const {
  // In stretch and twist a straight linear element's finite-volume equations are exactly
  // the gradient of
  //   U = J/2 [alpha (e_a D e_a + e_b D e_b) + 2 beta e_a D e_b],
  //   alpha = (2 + sqrt 3)/4, beta = (2 - sqrt 3)/4
  // (solve dU/dq = r with the shape-function derivatives at xi = -+1/sqrt(3)). In bending
  // they are the gradient of no potential (the stiffness is not symmetric, even straight
  // and linear: tests/verification_energy.cpp): U is a consistent measure, not an invariant.
  constexpr double alpha = 0.93301270189221932338, beta = 0.06698729810778067662;
  const PointLoads a = evaluate(state, 0), b = evaluate(state, 1);
  const Mat6 D_mean = 0.5 * (stiffness_[0] + stiffness_[1]);
  balance.strain +=
      0.5 * (alpha * (jacobian_[0] * a.strain.dot(stiffness_[0] * a.strain) +
                      jacobian_[1] * b.strain.dot(stiffness_[1] * b.strain)) +
             2.0 * beta * std::sqrt(jacobian_[0] * jacobian_[1]) * a.strain.dot(D_mean * b.strain));
  for (int i = 0; i < 3; ++i)
    add_rigid_energy(inertia_[static_cast<size_t>(i)],
                     state.nodes[static_cast<size_t>(nodes_[static_cast<size_t>(i)])], state.frame,
                     balance);
}

bool FiniteVolumeBeam::stiffness_factor(const State& state, Eigen::Ref<Eigen::MatrixXd> P,
                                        Eigen::Ref<Eigen::MatrixXd> Q) const {
  // At rest in a frame at rest the inertia adds no stiffness; unstressed, the internal
  // loads add no geometric stiffness (the terms of add() proportional to F and M vanish).
  const HubFrameMotion& f = state.frame;
  if (!f.omega.isZero(0.0) || !f.omega_dot.isZero(0.0) || !f.acceleration.isZero(0.0))
    return false;
  std::array<const NodeState*, 3> n;
  for (size_t i = 0; i < 3; ++i) {
    n[i] = &state.nodes[static_cast<size_t>(nodes_[i])];
    if (!n[i]->v.isZero(0.0) || !n[i]->w.isZero(0.0) || !n[i]->a.isZero(0.0) ||
        !n[i]->wd.isZero(0.0))
      return false;
  }
  constexpr double kUnstressed = 1e-12;  // strain (curvature times ds/dxi) at rounding level
  P.setZero();
  for (int g = 0; g < 2; ++g) {
    const size_t gi = static_cast<size_t>(g);
    BeamPointKinematics k;
    interpolate_beam(n, g == 0 ? -xi_eval : xi_eval, jacobian_[gi], true, k);
    const Vec3 nu = k.R.transpose() * k.dp_ds - strain0_[gi].head<3>();
    const Vec3 kappa = k.R.transpose() * k.k - strain0_[gi].tail<3>();
    if (nu.norm() + jacobian_[gi] * kappa.norm() > kUnstressed) return false;
    Eigen::Matrix<double, 6, 18> B;
    B.topRows<3>() = k.d_nu;
    B.bottomRows<3>() = k.d_kappa;
    Q.middleRows<6>(6 * g) = stiffness_[gi] * B;
    // Nodal residual of section loads (F_S, M_S) at the cut (as in add()): the left node
    // gets -(F, M + arm_l x F), the right one +(F, M + arm_r x F), F = R F_S, M = R M_S.
    const int left = g, right = g + 1;
    const Vec3 arm_left = k.p - n[static_cast<size_t>(left)]->x;
    const Vec3 arm_right = k.p - n[static_cast<size_t>(right)]->x;
    Eigen::Matrix<double, 18, 6> A = Eigen::Matrix<double, 18, 6>::Zero();
    A.block<3, 3>(6 * left, 0) = -k.R;
    A.block<3, 3>(6 * left + 3, 0) = -skew(arm_left) * k.R;
    A.block<3, 3>(6 * left + 3, 3) = -k.R;
    A.block<3, 3>(6 * right, 0) = k.R;
    A.block<3, 3>(6 * right + 3, 0) = skew(arm_right) * k.R;
    A.block<3, 3>(6 * right + 3, 3) = k.R;
    P.middleRows<6>(6 * g) = A.transpose();
  }
  // Checked against the element's own stiffness, not assumed.
  Eigen::VectorXd r = Eigen::VectorXd::Zero(18);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(18, 18);
  Eigen::Ref<Eigen::MatrixXd> Kref(K);
  add(state, r, &Kref, JacobianCoefficients{1.0, 0.0, 0.0});
  return (P.transpose() * Q - K).norm() <= 1e-12 * K.norm();
}

void FiniteVolumeBeam::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                           Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const std::array<const NodeState*, 3> n = {&state.nodes[static_cast<size_t>(nodes_[0])],
                                             &state.nodes[static_cast<size_t>(nodes_[1])],
                                             &state.nodes[static_cast<size_t>(nodes_[2])]};
  const bool stiffness_wanted = J != nullptr && c.stiffness != 0.0;
  const bool damping_wanted = damped_ && J != nullptr && c.damping != 0.0;
  Mat18 K, C;
  if (stiffness_wanted) K.setZero();
  if (damping_wanted) C.setZero();

  // Internal loads at the two cuts, with their derivatives.
  for (int g = 0; g < 2; ++g) {
    const size_t gi = static_cast<size_t>(g);
    BeamPointKinematics k;
    BeamPointRates rates;
    interpolate_beam(n, g == 0 ? -xi_eval : xi_eval, jacobian_[gi],
                     stiffness_wanted || damping_wanted, k, true, damped_ ? &rates : nullptr);
    Vec6 strain;
    strain.head<3>().noalias() = k.R.transpose() * k.dp_ds;
    strain.tail<3>().noalias() = k.R.transpose() * k.k;
    strain -= strain0_[gi];
    Vec6 loads = stiffness_[gi] * strain;
    if (damped_) {
      Vec6 strain_rate;
      strain_rate << rates.nu_dot, rates.kappa_dot;
      loads.noalias() += damping_[gi] * strain_rate;
    }
    const Vec3 F = k.R * loads.head<3>();
    const Vec3 M = k.R * loads.tail<3>();
    // The cut at xi_a (g = 0) bounds node 1 on the right and node 2 on the left; the cut at
    // xi_b bounds node 2 on the right and node 3 on the left. A volume receives +(F, M) at
    // its right boundary and -(F, M) at its left one; the residual is minus that.
    const int left = g;       // node whose volume lies left of the cut
    const int right = g + 1;  // node whose volume lies right of the cut
    const Vec3 arm_left = k.p - n[static_cast<size_t>(left)]->x;
    const Vec3 arm_right = k.p - n[static_cast<size_t>(right)]->x;
    r.segment<3>(6 * left) -= F;
    r.segment<3>(6 * left + 3) -= M + arm_left.cross(F);
    r.segment<3>(6 * right) += F;
    r.segment<3>(6 * right + 3) += M + arm_right.cross(F);
    if (!stiffness_wanted && !damping_wanted) continue;

    Eigen::Matrix<double, 6, 18> d_strain;
    d_strain.topRows<3>() = k.d_nu;
    d_strain.bottomRows<3>() = k.d_kappa;
    Eigen::Matrix<double, 6, 18> d_loads_S;
    if (damping_wanted) {
      // Damping block: dr/d(v, w) through the section loads only (R and the arms do not
      // depend on the velocities): d(F, M) = R D_v B.
      d_loads_S.noalias() = damping_[gi] * d_strain;
      Mat3x18 dF, dM;
      dF.noalias() = k.R * d_loads_S.topRows<3>();
      dM.noalias() = k.R * d_loads_S.bottomRows<3>();
      C.middleRows<3>(6 * left) -= dF;
      C.middleRows<3>(6 * left + 3) -= dM;
      C.middleRows<3>(6 * left + 3).noalias() -= skew(arm_left) * dF;
      C.middleRows<3>(6 * right) += dF;
      C.middleRows<3>(6 * right + 3) += dM;
      C.middleRows<3>(6 * right + 3).noalias() += skew(arm_right) * dF;
    }
    if (!stiffness_wanted) continue;
    d_loads_S.noalias() = stiffness_[gi] * d_strain;
    if (damped_) {
      // The viscous loads' dependence on q at fixed velocities: d e_dot = d(B(q) u).
      Eigen::Matrix<double, 6, 18> d_strain_rate;
      d_strain_rate.topRows<3>() = rates.d_nu_dot;
      d_strain_rate.bottomRows<3>() = rates.d_kappa_dot;
      d_loads_S.noalias() += damping_[gi] * d_strain_rate;
    }
    Mat3x18 dF, dM;
    dF.noalias() = k.R * d_loads_S.topRows<3>();
    dF.noalias() -= skew(F) * k.d_theta;
    dM.noalias() = k.R * d_loads_S.bottomRows<3>();
    dM.noalias() -= skew(M) * k.d_theta;
    // d(arm x F) = [arm x] dF - [F x] (d p - d x_node)
    const Mat3 Fx = skew(F);
    Mat3x18 d_arm_left = k.d_p, d_arm_right = k.d_p;
    d_arm_left.block<3, 3>(0, 6 * left).diagonal().array() -= 1.0;
    d_arm_right.block<3, 3>(0, 6 * right).diagonal().array() -= 1.0;
    K.middleRows<3>(6 * left) -= dF;
    K.middleRows<3>(6 * left + 3) -= dM + skew(arm_left) * dF - Fx * d_arm_left;
    K.middleRows<3>(6 * right) += dF;
    K.middleRows<3>(6 * right + 3) += dM + skew(arm_right) * dF - Fx * d_arm_right;
  }
  if (stiffness_wanted) *J += c.stiffness * K;
  if (damping_wanted) *J += c.damping * C;

  // Inertia of the three node-centred volumes.
  for (int i = 0; i < 3; ++i) {
    const RigidInertia& body = inertia_[static_cast<size_t>(i)];
    if (body.mass == 0.0 && body.inertia.isZero(0.0)) continue;
    Mat6 Ji;
    if (J) Ji.setZero();
    add_rigid_inertia(inertia_[static_cast<size_t>(i)], *n[static_cast<size_t>(i)], state.frame,
                      r.segment<6>(6 * i), J ? &Ji : nullptr, c.stiffness, c.damping, c.mass);
    if (J) J->block<6, 6>(6 * i, 6 * i) += Ji;
  }
}

}  // namespace colibri
