#include "structure/beam_interpolation.hpp"

#include "math/rotation.hpp"
#include "structure/finite_volume_beam.hpp"

namespace colibri {

void interpolate_beam(const std::array<const NodeState*, 3>& n, double xi, double jac,
                      bool linearize, BeamPointKinematics& out, bool strains,
                      BeamPointRates* rates) {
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
  if (!linearize && !rates) return;
  const Mat3 A1 = tangent_inverse_so3(psi1);
  const Mat3 A3 = tangent_inverse_so3(psi3);

  // Rates: psi_i_dot = T(psi_i)^-1 (w_i - Q_i w_2) (as d psi_i below, with dphi = w),
  // w_R = T(psi) psi_dot + exp(psi) w_2, k_dot = D_psi[T(psi) psi'] psi_dot + T(psi) psi'_dot.
  const Vec3& w2 = n[1]->w;
  Vec3 b1, b3, psi1_dot, psi3_dot, psi_dot, dpsi_dot, Ew2, w_R, k_dot, a_nu, a_kappa;
  if (rates) {
    b1.noalias() = n[0]->w - Q1 * w2;
    b3.noalias() = n[2]->w - Q3 * w2;
    psi1_dot.noalias() = A1 * b1;
    psi3_dot.noalias() = A3 * b3;
    psi_dot = N[0] * psi1_dot + N[2] * psi3_dot;
    dpsi_dot = (dN[0] * psi1_dot + dN[2] * psi3_dot) / jac;
    Ew2.noalias() = E * w2;
    w_R.noalias() = T * psi_dot;
    w_R += Ew2;
    k_dot.noalias() = tangent_derivative_so3(psi, dpsi) * psi_dot;
    k_dot.noalias() += T * dpsi_dot;
    const Vec3 dv_ds = (dN[0] * n[0]->v + dN[1] * n[1]->v + dN[2] * n[2]->v) / jac;
    a_nu = dv_ds - w_R.cross(out.dp_ds);
    a_kappa = k_dot - w_R.cross(out.k);
    rates->nu_dot.noalias() = out.R.transpose() * a_nu;
    rates->kappa_dot.noalias() = out.R.transpose() * a_kappa;
  }
  if (!linearize) return;

  // d psi_i = T(psi_i)^-1 (dphi_i - Q_i dphi_2), i = 1, 3.
  Mat3x18 d_psi1 = Mat3x18::Zero(), d_psi3 = Mat3x18::Zero();
  d_psi1.block<3, 3>(0, 3) = A1;
  d_psi1.block<3, 3>(0, 9).noalias() = -A1 * Q1;
  d_psi3.block<3, 3>(0, 15) = A3;
  d_psi3.block<3, 3>(0, 9).noalias() = -A3 * Q3;
  const Mat3x18 d_psi = N[0] * d_psi1 + N[2] * d_psi3;

  // d theta = T(psi) d psi + exp(psi) dphi_2 (left perturbation of the interpolated R).
  out.d_theta.noalias() = T * d_psi;
  out.d_theta.block<3, 3>(0, 9) += E;
  out.d_p.setZero();
  for (int i = 0; i < 3; ++i)
    out.d_p.block<3, 3>(0, 6 * i).diagonal().setConstant(N[static_cast<size_t>(i)]);
  if (!strains) return;

  // d k = D_psi[T(psi) psi'] d psi + T(psi) d psi'.
  Mat3x18 d_k;
  d_k.noalias() = tangent_derivative_so3(psi, dpsi) * d_psi;
  const Mat3x18 d_dpsi = (dN[0] * d_psi1 + dN[2] * d_psi3) / jac;
  d_k.noalias() += T * d_dpsi;
  Mat3x18 d_dp = Mat3x18::Zero();
  for (int i = 0; i < 3; ++i)
    d_dp.block<3, 3>(0, 6 * i).diagonal().setConstant(dN[static_cast<size_t>(i)] / jac);
  // d nu = R^T ([p' x] d theta + d p'),  d kappa = R^T ([k x] d theta + d k).
  const Mat3 Rt = out.R.transpose();
  Mat3x18 tmp;
  tmp.noalias() = skew(out.dp_ds) * out.d_theta;
  tmp += d_dp;
  out.d_nu.noalias() = Rt * tmp;
  tmp.noalias() = skew(out.k) * out.d_theta;
  tmp += d_k;
  out.d_kappa.noalias() = Rt * tmp;
  if (!rates) return;

  // d psi_i_dot = T(psi_i)^-1 (-D_psi[T(psi_i) psi_i_dot] d psi_i + d b_i),
  // d b_i = -d(Q_i) w_2 = [Q_i w_2 x] dphi_i - Q_i [w_2 x] dphi_2.
  const Mat3 W2 = skew(w2);
  Mat3x18 d_b1 = Mat3x18::Zero(), d_b3 = Mat3x18::Zero();
  d_b1.block<3, 3>(0, 3) = skew(n[0]->w - b1);  // [Q_1 w_2 x]
  d_b1.block<3, 3>(0, 9).noalias() = -Q1 * W2;
  d_b3.block<3, 3>(0, 15) = skew(n[2]->w - b3);
  d_b3.block<3, 3>(0, 9).noalias() = -Q3 * W2;
  d_b1.noalias() -= tangent_derivative_so3(psi1, psi1_dot) * d_psi1;
  d_b3.noalias() -= tangent_derivative_so3(psi3, psi3_dot) * d_psi3;
  Mat3x18 d_psi1_dot, d_psi3_dot;
  d_psi1_dot.noalias() = A1 * d_b1;
  d_psi3_dot.noalias() = A3 * d_b3;
  const Mat3x18 d_psi_dot = N[0] * d_psi1_dot + N[2] * d_psi3_dot;
  const Mat3x18 d_dpsi_dot = (dN[0] * d_psi1_dot + dN[2] * d_psi3_dot) / jac;

  // d w_R = D_psi[T psi_dot] d psi + T d psi_dot - [exp(psi) w_2 x] T d psi.
  Mat3 G = tangent_derivative_so3(psi, psi_dot);
  G.noalias() -= skew(Ew2) * T;
  Mat3x18 d_w;
  d_w.noalias() = G * d_psi;
  d_w.noalias() += T * d_psi_dot;
  // d k_dot = D_psi[D_psi[T psi'] psi_dot] d psi + D_psi[T psi'] d psi_dot
  //         + D_psi[T .] psi_dot d psi' + D_psi[T psi'_dot] d psi + T d psi'_dot.
  Mat3x18 d_k_dot;
  Mat3 H = tangent_second_derivative_so3(psi, dpsi, psi_dot);
  H += tangent_derivative_so3(psi, dpsi_dot);
  d_k_dot.noalias() = H * d_psi;
  d_k_dot.noalias() += tangent_derivative_so3(psi, dpsi) * d_psi_dot;
  d_k_dot.noalias() += tangent_directional_so3(psi, psi_dot) * d_dpsi;
  d_k_dot.noalias() += T * d_dpsi_dot;
  // d(R^T a) = R^T [a x] d theta, so
  // d nu_dot = R^T ([a_nu x] d theta - [w_R x] d p' + [p' x] d w_R),
  // d kappa_dot = R^T ([a_kappa x] d theta + d k_dot - [w_R x] d k + [k x] d w_R).
  const Mat3 WR = skew(w_R);
  tmp.noalias() = skew(a_nu) * out.d_theta;
  tmp.noalias() -= WR * d_dp;
  tmp.noalias() += skew(out.dp_ds) * d_w;
  rates->d_nu_dot.noalias() = Rt * tmp;
  tmp.noalias() = skew(a_kappa) * out.d_theta;
  tmp += d_k_dot;
  tmp.noalias() -= WR * d_k;
  tmp.noalias() += skew(out.k) * d_w;
  rates->d_kappa_dot.noalias() = Rt * tmp;
}

}  // namespace colibri
