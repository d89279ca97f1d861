// The other route to a periodic orbit, for the tests that compare the two: a time march of
// the orbit's rotor from its equilibrium frozen at azimuth 0, with the orbit's step (T/N)
// and rho_inf, at a tight Newton tolerance.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "analysis/time_march.hpp"
#include "spec/case_spec.hpp"

namespace colibri::test {

// Blade 1's tip elevation atan(z / r) above the hub plane at every step of `revolutions`
// revolutions (revolutions N + 1 values); empty, with `message`, when the march fails.
inline std::vector<double> march_tip_elevation(const CaseSpec& periodic, int N, int revolutions,
                                               std::string& message) {
  CaseSpec march = periodic;
  march.analysis = "march";
  march.speed.profile = "constant";
  march.speed.omega = periodic.omega;
  march.march.dt = 2.0 * M_PI / periodic.omega / N;
  march.march.t_end = revolutions * N * march.march.dt;
  march.march.rho_inf = periodic.periodic.rho_inf;
  march.march.tolerance = 1e-11;
  march.march.start = "equilibrium";
  std::vector<double> elevation;
  int tip = -1;
  const MarchSummary m = run_march(
      march,
      [&](const std::vector<std::vector<int>>& blades, const std::vector<std::string>&) {
        tip = blades[0].back();
      },
      [&](const TimeRecord& rec, int, int) {
        const Eigen::Vector3d x = rec.positions.row(tip).transpose();
        elevation.push_back(std::atan2(x.z(), std::hypot(x.x(), x.y())));
      });
  if (!m.completed) {
    message = m.message;
    elevation.clear();
  }
  return elevation;
}

}  // namespace colibri::test
