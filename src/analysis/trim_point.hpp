// Analysis "trim" (DESIGN.md: periodic trim): the controls (and in free flight the shaft's
// attitude) that put a periodic orbit in balance. Nested: each iterate is a converged
// periodic orbit (analysis/periodic_orbit.hpp, to periodic.tolerance), the unknowns u by
// Newton on the target errors e(u) with the Jacobian de/du of the orbit's sensitivity at
// every iterate (analysis/trim_sensitivity.hpp; records differenced at +- trim.perturbation),
// and each new orbit shot from the last one moved by dy_0/du du. If the sensitivity fails,
// forward differences of whole orbits (a step of trim.perturbation per unknown, each column
// an orbit continued from the current one) stand in. A cold start whose first orbit does not
// converge is continued in forward speed from a trim at half the speed (docs/formulation.md).
// Converged when every |e_i| <=
// trim.tolerance. A trim the rotor cannot reach (a singular Jacobian, no progress) stops with
// the best iterate and names the target. The targets (spec/case_spec.hpp TrimTargets):
//   wind tunnel, flapping: u = (theta0, theta1c, theta1s), e = ((T - T*)/T*, beta1c, beta1s)
//     (blade 1's first harmonics: the tip-path plane normal to the shaft);
//   wind tunnel, hub moments: the same u, e = ((T - T*)/T*, M_x / (T* R), M_y / (T* R)), the
//     mean hub roll and pitch moments in the non-rotating shaft frame F (hingeless rotors);
//   free flight: u = (theta0, theta1c, theta1s, alpha_s, phi_s), the shaft's forward tilt and
//     roll (model/state.hpp FlightCondition), and e the airframe's balance: with the rotor's
//     mean load on the hub (F_r, M_r in F, OrbitRecord::air_force/air_moment), the weight W and
//     the drag D = 1/2 rho V^2 f along the flight path acting at the centre of mass a height h
//     below the hub, and the fuselage's own pitching moment M_f,
//       (F_r + W g_F + D d_F) / W = 0,  g_F = (-sin a, sin p cos a, -cos p cos a),
//                                       d_F = (cos a, sin p sin a, -cos p sin a),
//       (M_rx - h F_ry) / (W R) = 0,  (M_ry + h F_rx + M_f) / (W R) = 0
//     (a = alpha_s, p = phi_s; moments about the centre of mass; the torque about the shaft is
//     left to a tail rotor, which is not modelled).
#pragma once

#include "analysis/point_analysis.hpp"

namespace colibri {

PointOutcome trim_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                        const WarmStart& warm, PointWorkspace& workspace);

}  // namespace colibri
