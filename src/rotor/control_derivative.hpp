// The residual's derivative with respect to the swashplate controls, B = d r / d u for
// u = (theta_0, theta_1c, theta_1s) at a state (its frame azimuth): what a trim Newton needs
// beside the model's Jacobian. Analytic: each control enters through the blade pitch
// theta_k = theta_0 + theta_1c cos(psi_k) + theta_1s sin(psi_k), so column j is
// (d r / d theta_k) (1, cos psi_k, sin psi_k)_j, with d r / d theta_k from
//   - a pitch bearing (or a hub weld) that follows the controls: Joint::add_command_derivative;
//   - a clamped root the controls turn: the elements on it, through their Jacobian columns of
//     that node's rotation along the pitch axis (its left perturbation e dtheta);
//   - rigid blades: RigidBladeAerodynamics::add_pitch_derivative.
// tests/verification_controls.cpp checks it against central differences of the residual.
#pragma once

#include <Eigen/Core>

#include "rotor/rotor_model.hpp"

namespace colibri {

// B (dof_count x 3) at `state`; load factor and frame as on the state.
void control_derivative(const RotorModel& rotor, const State& state, Eigen::MatrixXd& B);

}  // namespace colibri
