// The reference line of an elastic blade in its root frame B (rotor/rotor_model.hpp): a
// circular arc of constant curvature, turned once at a kink (sweep and droop), and the
// section frames turned by the pretwist. Shared by the blade's structure and its aerodynamic
// stations.
#pragma once

#include "math/rotation.hpp"
#include "math/types.hpp"

namespace colibri {

// Reference geometry of a blade at arc length s, in the root frame B.
// Outboard of a kink (sweep and droop) the line continues turned by K about the kink point.
struct Reference {
  Vec3 curvature;      // (0, k_flap, k_lag) [1/m]
  double kink = -1.0;  // arc length of the kink, < 0: none
  Mat3 K = Mat3::Identity();
  Vec3 position(double s) const {
    if (kink < 0.0 || s <= kink) return unkinked(s);
    return unkinked(kink) + K * (unkinked(s) - unkinked(kink));
  }
  // At the kink itself the inboard frame unless `outboard`.
  Mat3 line_frame(double s, bool outboard = false) const {
    const Mat3 F = exp_so3(s * curvature);
    return kink >= 0.0 && (s > kink || (outboard && s == kink)) ? Mat3(K * F) : F;
  }
  Vec3 unkinked(double s) const { return s * tangent_so3(s * curvature) * Vec3::UnitX(); }
};

inline Mat3 twist_frame(double twist) { return exp_so3(twist * Vec3::UnitX()); }

}  // namespace colibri
