#include "model/state.hpp"

#include <cmath>

namespace colibri {

double Controls::pitch(double psi) const {
  return theta0 + theta1c * std::cos(psi) + theta1s * std::sin(psi);
}

Vec3 FlightCondition::air_velocity_F() const {
  return Vec3(forward_velocity * std::cos(shaft_tilt), 0.0,
              -forward_velocity * std::sin(shaft_tilt) - climb_velocity);
}

}  // namespace colibri
