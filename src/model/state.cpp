#include "model/state.hpp"

#include <cmath>

namespace colibri {

double Controls::pitch(double psi) const {
  return theta0 + theta1c * std::cos(psi) + theta1s * std::sin(psi);
}

Vec3 FlightCondition::air_velocity_F() const {
  const double tilted = forward_velocity * std::sin(shaft_tilt);
  return Vec3(forward_velocity * std::cos(shaft_tilt), tilted * std::sin(shaft_roll),
              -tilted * std::cos(shaft_roll) - climb_velocity);
}

}  // namespace colibri
