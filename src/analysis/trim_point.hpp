// Analysis "trim": wind-tunnel trim (DESIGN.md: periodic trim). The controls theta0,
// theta1c, theta1s are found so that the periodic orbit's mean thrust is trim.thrust and
// blade 1's flapping has no first harmonics (beta1c = beta1s = 0: the tip-path plane normal
// to the shaft). Nested: each iterate of the controls is a converged periodic orbit
// (analysis/periodic_orbit.hpp, to periodic.tolerance), the controls by Newton on the three
// target errors e = ((T - T*)/T*, beta1c, beta1s) with a finite-difference Jacobian (a
// step of trim.perturbation per control, each column an orbit continued from the current
// one with the shooting factorization reused), updated by Broyden's rank-one rule between
// rebuilds. Converged when every |e_i| <= trim.tolerance. A trim the rotor cannot reach
// (a singular Jacobian, no progress) stops with the best iterate and names the target.
#pragma once

#include "analysis/point_analysis.hpp"

namespace colibri {

PointOutcome trim_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                        const WarmStart& warm, PointWorkspace& workspace);

}  // namespace colibri
