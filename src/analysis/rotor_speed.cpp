#include "analysis/rotor_speed.hpp"

#include <cmath>

namespace colibri {

double RotorSpeed::omega(double t) const {
  const double W = spec_.omega, T = spec_.time;
  if (spec_.profile == "constant" || t >= T) return W;
  if (spec_.profile == "ramp") return W * t / T;
  return W / T * (t - T / (2.0 * M_PI) * std::sin(2.0 * M_PI * t / T));
}

double RotorSpeed::omega_dot(double t) const {
  const double W = spec_.omega, T = spec_.time;
  if (spec_.profile == "constant" || t >= T) return 0.0;
  if (spec_.profile == "ramp") return W / T;
  return W / T * (1.0 - std::cos(2.0 * M_PI * t / T));
}

double RotorSpeed::azimuth(double t) const {
  const double W = spec_.omega, T = spec_.time;
  if (spec_.profile == "constant") return W * t;
  const double tc = std::min(t, T);
  double psi;
  if (spec_.profile == "ramp") {
    psi = 0.5 * W * tc * tc / T;
  } else {
    const double a = T / (2.0 * M_PI);
    psi = W / T * (0.5 * tc * tc + a * a * (std::cos(tc / a) - 1.0));
  }
  return psi + (t > T ? W * (t - T) : 0.0);
}

}  // namespace colibri
