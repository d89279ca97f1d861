// A lag damper's moment against its rate (rigid-blade hinges, structure/hinged_rigid_blade;
// revolute joints of elastic blades, structure/joint): linear, M = C v, or piecewise linear
// in the rate, C v up to the knee rate |v| = v_k, then slope C_2 beyond:
//   M = sign(v) (C v_k + C_2 (|v| - v_k))
// (a hydraulic damper's relief valve: C_2 << C; a saturating damper: C_2 = 0).
#pragma once

#include <cmath>

namespace colibri {

struct DamperLaw {
  double damper = 0.0;     // C [N m s/rad]
  bool piecewise = false;  // piecewise linear (else linear)
  double knee_rate = 0.0;  // v_k [rad/s]
  double post_knee = 0.0;  // C_2 [N m s/rad]

  // The moment at rate v [rad/s] and its slope dM/dv (the side the rate is on).
  double moment(double v, double& slope) const {
    if (!piecewise || std::abs(v) <= knee_rate) {
      slope = damper;
      return damper * v;
    }
    slope = post_knee;
    const double s = v > 0.0 ? 1.0 : -1.0;
    return s * (damper * knee_rate + post_knee * (std::abs(v) - knee_rate));
  }
};

}  // namespace colibri
