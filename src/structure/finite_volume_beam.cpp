#include "structure/finite_volume_beam.hpp"

#include <cmath>

#include "math/rotation.hpp"

namespace colibri {

namespace {

using Mat3x18 = Eigen::Matrix<double, 3, 18>;
using Mat18 = Eigen::Matrix<double, 18, 18>;
using Vec18 = Eigen::Matrix<double, 18, 1>;

// Kinematics at one evaluation point, with its linearization with respect to the 18 local
// tangent-space unknowns (dx_1, dphi_1, dx_2, dphi_2, dx_3, dphi_3).
struct PointKinematics {
  Vec3 p, dp_ds, k;
  Mat3 R;
  Mat3x18 d_p, d_theta, d_nu, d_kappa;  // d_nu, d_kappa in the section frame
};

void kinematics(const std::array<const NodeState*, 3>& n, double xi, double jac, bool linearize,
                PointKinematics& out) {
  const std::array<double, 3> N = FiniteVolumeBeam::shape(xi);
  const std::array<double, 3> dN = FiniteVolumeBeam::shape_derivative(xi);
  const Mat3& R2 = n[1]->R;
  const Mat3 Q1 = n[0]->R * R2.transpose();
  const Mat3 Q3 = n[2]->R * R2.transpose();
  const Vec3 psi1 = log_so3(Q1);
  const Vec3 psi3 = log_so3(Q3);
  const Vec3 psi = N[0] * psi1 + N[2] * psi3;
  const Vec3 dpsi = (dN[0] * psi1 + dN[2] * psi3) / jac;
  const Mat3 E = exp_so3(psi);
  const Mat3 T = tangent_so3(psi);
  out.R = E * R2;
  out.k = T * dpsi;
  out.p = N[0] * n[0]->x + N[1] * n[1]->x + N[2] * n[2]->x;
  out.dp_ds = (dN[0] * n[0]->x + dN[1] * n[1]->x + dN[2] * n[2]->x) / jac;
  if (!linearize) return;

  // d psi_i = T(psi_i)^-1 (dphi_i - Q_i dphi_2), i = 1, 3.
  const Mat3 A1 = tangent_inverse_so3(psi1);
  const Mat3 A3 = tangent_inverse_so3(psi3);
  Mat3x18 d_psi1 = Mat3x18::Zero(), d_psi3 = Mat3x18::Zero();
  d_psi1.block<3, 3>(0, 3) = A1;
  d_psi1.block<3, 3>(0, 9).noalias() = -A1 * Q1;
  d_psi3.block<3, 3>(0, 15) = A3;
  d_psi3.block<3, 3>(0, 9).noalias() = -A3 * Q3;
  const Mat3x18 d_psi = N[0] * d_psi1 + N[2] * d_psi3;
  const Mat3x18 d_dpsi = (dN[0] * d_psi1 + dN[2] * d_psi3) / jac;

  // d theta = T(psi) d psi + exp(psi) dphi_2 (left perturbation of the interpolated R).
  out.d_theta.noalias() = T * d_psi;
  out.d_theta.block<3, 3>(0, 9) += E;
  // d k = D_psi[T(psi) psi'] d psi + T(psi) d psi'.
  Mat3x18 d_k;
  d_k.noalias() = tangent_derivative_so3(psi, dpsi) * d_psi;
  d_k.noalias() += T * d_dpsi;

  out.d_p.setZero();
  Mat3x18 d_dp = Mat3x18::Zero();
  for (int i = 0; i < 3; ++i) {
    out.d_p.block<3, 3>(0, 6 * i).diagonal().setConstant(N[static_cast<size_t>(i)]);
    d_dp.block<3, 3>(0, 6 * i).diagonal().setConstant(dN[static_cast<size_t>(i)] / jac);
  }
  // d nu = R^T ([p' x] d theta + d p'),  d kappa = R^T ([k x] d theta + d k).
  const Mat3 Rt = out.R.transpose();
  Mat3x18 tmp;
  tmp.noalias() = skew(out.dp_ds) * out.d_theta;
  tmp += d_dp;
  out.d_nu.noalias() = Rt * tmp;
  tmp.noalias() = skew(out.k) * out.d_theta;
  tmp += d_k;
  out.d_kappa.noalias() = Rt * tmp;
}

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
                                   const std::array<RigidInertia, 3>& inertia)
    : label_(std::move(label)), nodes_(nodes), stiffness_(stiffness), inertia_(inertia) {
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
    PointKinematics k;
    kinematics(n, xi, jacobian_[static_cast<size_t>(g)], false, k);
    strain0_[static_cast<size_t>(g)].head<3>() = k.R.transpose() * k.dp_ds;
    strain0_[static_cast<size_t>(g)].tail<3>() = k.R.transpose() * k.k;
  }
}

FiniteVolumeBeam::PointLoads FiniteVolumeBeam::evaluate(const State& state, int g) const {
  const std::array<const NodeState*, 3> n = {&state.nodes[static_cast<size_t>(nodes_[0])],
                                             &state.nodes[static_cast<size_t>(nodes_[1])],
                                             &state.nodes[static_cast<size_t>(nodes_[2])]};
  const size_t gi = static_cast<size_t>(g);
  PointKinematics k;
  kinematics(n, g == 0 ? -xi_eval : xi_eval, jacobian_[gi], false, k);
  PointLoads out;
  out.strain.head<3>() = k.R.transpose() * k.dp_ds;
  out.strain.tail<3>() = k.R.transpose() * k.k;
  out.strain -= strain0_[gi];
  const Vec6 loads = stiffness_[gi] * out.strain;
  out.force = k.R * loads.head<3>();
  out.moment = k.R * loads.tail<3>();
  out.position = k.p;
  return out;
}

void FiniteVolumeBeam::add_energy(const State& state, EnergyBalance& balance) const {
  // For a straight linear element the finite-volume equations are exactly the gradient of
  //   U = J/2 [alpha (e_a D e_a + e_b D e_b) + 2 beta e_a D e_b],
  //   alpha = (2 + sqrt 3)/4, beta = (2 - sqrt 3)/4
  // (solve dU/dq = r with the shape-function derivatives at xi = -+1/sqrt(3)); with large
  // rotations it is the consistent energy measure, not an exact invariant.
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

void FiniteVolumeBeam::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                           Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const std::array<const NodeState*, 3> n = {&state.nodes[static_cast<size_t>(nodes_[0])],
                                             &state.nodes[static_cast<size_t>(nodes_[1])],
                                             &state.nodes[static_cast<size_t>(nodes_[2])]};
  const bool stiffness_wanted = J != nullptr && c.stiffness != 0.0;
  Mat18 K;
  if (stiffness_wanted) K.setZero();

  // Internal loads at the two cuts, with their derivatives.
  for (int g = 0; g < 2; ++g) {
    const size_t gi = static_cast<size_t>(g);
    PointKinematics k;
    kinematics(n, g == 0 ? -xi_eval : xi_eval, jacobian_[gi], stiffness_wanted, k);
    Vec6 strain;
    strain.head<3>().noalias() = k.R.transpose() * k.dp_ds;
    strain.tail<3>().noalias() = k.R.transpose() * k.k;
    strain -= strain0_[gi];
    const Vec6 loads = stiffness_[gi] * strain;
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
    if (!stiffness_wanted) continue;

    Eigen::Matrix<double, 6, 18> d_strain;
    d_strain.topRows<3>() = k.d_nu;
    d_strain.bottomRows<3>() = k.d_kappa;
    Eigen::Matrix<double, 6, 18> d_loads_S;
    d_loads_S.noalias() = stiffness_[gi] * d_strain;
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
