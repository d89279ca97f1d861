// Prescribed rotor speed histories Omega(t) for time marches, with Omega_dot and the hub
// azimuth psi(t) = integral of Omega:
//   constant: Omega = W;
//   ramp:     Omega = W t / T for t < T, then W;
//   spin_up:  Omega = (W/T) (t - (T / 2 pi) sin(2 pi t / T)) for t < T, then W
//             (Kane, Ryan and Banerjee, J. Guid. Control Dyn. 10(2), 1987).
#pragma once

#include "spec/case_spec.hpp"

namespace colibri {

class RotorSpeed {
 public:
  explicit RotorSpeed(const SpeedSpec& spec) : spec_(spec) {}
  double omega(double t) const;
  double omega_dot(double t) const;
  double azimuth(double t) const;

 private:
  SpeedSpec spec_;
};

}  // namespace colibri
