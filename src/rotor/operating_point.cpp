#include "rotor/operating_point.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "math/rotation.hpp"
#include "rotor/aero_sections.hpp"

namespace colibri {

OperatingPoint case_operating_point(const CaseSpec& spec) {
  OperatingPoint op;
  op.omega = spec.omega;
  op.controls.theta0 = spec.rotor.collective;
  op.controls.theta1c = spec.rotor.cyclic_cos;
  op.controls.theta1s = spec.rotor.cyclic_sin;
  if (spec.aero.enabled) {
    op.flight.forward_velocity = spec.aero.forward_velocity;
    op.flight.shaft_tilt = spec.aero.shaft_tilt;
    op.flight.climb_velocity = spec.aero.climb_velocity;
  }
  return op;
}

void set_controls(const RotorModel& rotor, const Controls& controls, State& state) {
  const Controls& built = rotor.case_point.controls;
  if (rotor.fixed_pitch && (controls.theta0 != built.theta0 || controls.theta1c != 0.0 ||
                            controls.theta1s != 0.0))
    throw std::invalid_argument(
        "the controls of a rotor whose hinged blades have no pitch bearing are built into "
        "the blades (collective " +
        std::to_string(built.theta0 * 180.0 / M_PI) +
        " deg); add a blade hinge of type pitch to vary them");
  state.controls = controls;
  for (const BladeNodes& b : rotor.blades) {
    if (b.driven_root < 0) continue;
    const size_t n = static_cast<size_t>(b.driven_root);
    const double theta = controls.pitch(state.frame.azimuth + b.azimuth);
    const Mat3& R0 = rotor.model.nodes()[n].R0;
    state.nodes[n].R = theta == 0.0 ? R0 : Mat3(exp_so3(theta * b.pitch_axis) * R0);
  }
}

void turn_blades(const RotorModel& rotor, const Controls& from, const Controls& to, State& state) {
  for (const BladeNodes& b : rotor.blades) {
    const double psi = state.frame.azimuth + b.azimuth;
    const double theta = to.pitch(psi) - from.pitch(psi);
    if (b.pitched_from < 0 || theta == 0.0) continue;  // (untouched: not even rounded)
    const Mat3 P = exp_so3(theta * b.pitch_axis);
    for (int i = b.pitched_from; i <= b.pitched_to; ++i) {
      NodeState& node = state.nodes[static_cast<size_t>(i)];
      node.x = b.pitch_point + P * (node.x - b.pitch_point);
      node.R = P * node.R;
    }
  }
}

State operating_state(const RotorModel& rotor, const OperatingPoint& op) {
  State s = rotor.model.reference_state();
  s.flight = op.flight;
  s.frame = hub_motion(op.flight, op.omega);
  s.controls = op.controls;
  // Each blade turned rigidly by its pitch at azimuth 0 about its pitch axis.
  turn_blades(rotor, Controls{}, op.controls, s);
  set_controls(rotor, op.controls, s);
  // The momentum inflow's starting guess for this collective (the one place it is made:
  // the builder records only what it needs, RotorModel::inflow_guess).
  const InflowGuess& g = rotor.inflow_guess;
  if (rotor.inflow_state >= 0 && g.solidity_slope > 0.0) {
    const double theta = std::max(0.0, op.controls.theta0 + g.twist_75), sa = g.solidity_slope;
    const double lambda = hover_inflow_ratio(sa, theta);
    s.scalars[static_cast<size_t>(rotor.inflow_state)].q = lambda * g.omega * g.tip_radius;
  }
  return s;
}

Mat3 pitched_root_frame(const BladeNodes& blade, double theta0) {
  const double turn = theta0 - blade.built_in_pitch;
  if (turn == 0.0) return blade.root_frame;
  return exp_so3(turn * blade.root_frame.col(0)) * blade.root_frame;
}

Vec3 pitched_reference(const RotorModel& rotor, const BladeNodes& blade, double theta0,
                       int node) {
  const Vec3& root = rotor.model.nodes()[static_cast<size_t>(blade.root_node)].x0;
  const Vec3& x0 = rotor.model.nodes()[static_cast<size_t>(node)].x0;
  const double turn = theta0 - blade.built_in_pitch;
  if (turn == 0.0) return x0;
  return root + exp_so3(turn * blade.root_frame.col(0)) * (x0 - root);
}

}  // namespace colibri
