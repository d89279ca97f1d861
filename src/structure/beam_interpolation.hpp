// Interpolation along a three-node beam element (nodes at xi = -1, 0, 1): positions with
// quadratic shape functions, orientations through the end-node rotation vectors relative
// to the middle node (Crisfield and Jelenic 1999; see finite_volume_beam.hpp), with the
// linearization with respect to the 18 local unknowns (dx_1, dphi_1, dx_2, dphi_2, dx_3,
// dphi_3). Shared by the beam (strains at its evaluation points) and by the strip
// aerodynamics (section frames at its stations).
#pragma once

#include <array>

#include "model/state.hpp"

namespace colibri {

using Mat3x18 = Eigen::Matrix<double, 3, 18>;

struct BeamPointKinematics {
  Vec3 p, dp_ds, k;  // position, its arc-length derivative, curvature vector (H)
  Mat3 R;            // interpolated orientation
  // d_p, d_theta: position and (left) orientation perturbation; d_nu, d_kappa: strains in
  // the section frame. Filled only when linearize is true.
  Mat3x18 d_p, d_theta, d_nu, d_kappa;
};

// The material strain rates at the point, the exact time derivatives of the discrete
// strains nu = R^T p' - nu0, kappa = R^T k - kappa0 along the node velocities (v_i, w_i),
// R_i' = [w_i x] R_i (docs/formulation.md, "Structural damping"):
//   nu_dot = R^T (v' - w_R x p'),   kappa_dot = R^T (k_dot - w_R x k),
// w_R the angular velocity of the interpolated R. They equal [d_nu; d_kappa] (v, w), and
// vanish for any rigid velocity field. d_nu_dot, d_kappa_dot: their derivatives with respect
// to the 18 unknowns (left perturbation) at fixed node velocities.
struct BeamPointRates {
  Vec3 nu_dot, kappa_dot;
  Mat3x18 d_nu_dot, d_kappa_dot;  // filled only when linearize is true
};

// n: the three node states; jac: ds/dxi of the reference configuration at xi. With
// linearize, d_p and d_theta are filled, and d_nu, d_kappa too unless strains is false.
// With rates (which needs strains), the strain rates too, linearized with linearize.
void interpolate_beam(const std::array<const NodeState*, 3>& n, double xi, double jac,
                      bool linearize, BeamPointKinematics& out, bool strains = true,
                      BeamPointRates* rates = nullptr);

}  // namespace colibri
