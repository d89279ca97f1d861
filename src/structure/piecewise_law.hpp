// A hinge's moment against its rate (a lag damper) or its angle (a hinge spring): linear,
// M = C x, or piecewise linear in x, C x up to the knee |x| = x_k, then slope C_2 beyond:
//   M = sign(x) (C x_k + C_2 (|x| - x_k))
// (a hydraulic damper's relief valve: C_2 << C; a saturating damper: C_2 = 0; a spring
// that stiffens, C_2 > C, or softens, C_2 < C, past the knee angle). Rigid-blade hinges
// (structure/hinged_rigid_blade) and revolute joints of elastic blades (structure/joint).
#pragma once

#include <cmath>

namespace colibri {

struct PiecewiseLinearLaw {
  double slope = 0.0;      // C [N m s/rad or N m/rad]
  bool piecewise = false;  // piecewise linear (else linear)
  double knee = 0.0;       // x_k [rad/s or rad]
  double post_knee = 0.0;  // C_2

  // The moment at x and its slope dM/dx (the side x is on; at the knee, C).
  double value(double x, double& d) const {
    if (!piecewise || std::abs(x) <= knee) {
      d = slope;
      return slope * x;
    }
    d = post_knee;
    const double s = x > 0.0 ? 1.0 : -1.0;
    return s * (slope * knee + post_knee * (std::abs(x) - knee));
  }
  // The integral of the moment from 0 to x (a spring's energy).
  double integral(double x) const {
    if (!piecewise || std::abs(x) <= knee) return 0.5 * slope * x * x;
    const double beyond = std::abs(x) - knee;
    return 0.5 * slope * knee * knee + slope * knee * beyond + 0.5 * post_knee * beyond * beyond;
  }
};

}  // namespace colibri
