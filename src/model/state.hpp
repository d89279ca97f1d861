// The state of a model: plain data (STYLE.md: Model, State, Workspace).
//
// Node kinematics are relative to the hub frame H, in H components: position x, orientation
// R (maps node-frame components to H), velocity v = dx/dt, angular velocity w with
// dR/dt R^T = [w x], and their time derivatives. The hub frame itself moves with `frame`.
#pragma once

#include <vector>

#include "math/types.hpp"

namespace colibri {

struct NodeState {
  Vec3 x = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 v = Vec3::Zero();
  Vec3 w = Vec3::Zero();
  Vec3 a = Vec3::Zero();   // d v / dt
  Vec3 wd = Vec3::Zero();  // d w / dt
};

// Motion of the hub frame H relative to the inertial frame I, in H components.
struct HubFrameMotion {
  Vec3 omega = Vec3::Zero();         // angular velocity of H [rad/s]
  Vec3 omega_dot = Vec3::Zero();     // its derivative [rad/s^2]
  Vec3 acceleration = Vec3::Zero();  // acceleration of H's origin [m/s^2]
  // Velocity of the undisturbed air relative to H's origin, in H components [m/s] (minus
  // the flight velocity; in forward flight it turns with the rotor in H).
  Vec3 air_velocity = Vec3::Zero();
  // Rotor azimuth: the angle H has turned about the shaft from the non-rotating frame [rad].
  double azimuth = 0.0;
};

// A state that belongs to no node: a first-order state (an inflow state of the
// aerodynamics), whose equations are written in its value q and rate v = dq/dt only, or a
// second-order generalized coordinate (a hinge angle), with acceleration a = dv/dt too.
struct ScalarState {
  double q = 0.0;
  double v = 0.0;
  double a = 0.0;  // second-order coordinates only
};

// The swashplate controls [rad]: blade k at azimuth psi_k (frame azimuth plus its place in
// H) is pitched to theta_0 + theta_1c cos(psi_k) + theta_1s sin(psi_k) about its pitch
// bearing (or its root, for a blade with none). Inputs of the state, never constants of the
// model: a trim iterates on them, a collective sweep changes them on one model.
struct Controls {
  double theta0 = 0.0;   // collective
  double theta1c = 0.0;  // lateral cyclic (cosine)
  double theta1s = 0.0;  // longitudinal cyclic (sine)
  double pitch(double psi) const;  // model/state.cpp
};

// The flight condition, in the non-rotating shaft frame F (x downstream, y to the advancing
// side, z up the shaft): the shaft is turned from the wind axes (x along the flight path's
// downstream, z up) by the tilt alpha_s forward (about y), then by the roll phi_s (about F's
// x, the shaft's top towards the advancing side), so that the air moves past the hub at
// (V cos(alpha_s), V sin(alpha_s) sin(phi_s), -V sin(alpha_s) cos(phi_s) - V_climb) [m/s]
// (phi_s is zero except where a free-flight trim sets it).
// The hub frame's air velocity (HubFrameMotion::air_velocity) follows from it at an azimuth.
struct FlightCondition {
  double forward_velocity = 0.0;  // V [m/s]
  double shaft_tilt = 0.0;        // alpha_s [rad], positive forward (disc tilted into the flow)
  double climb_velocity = 0.0;    // [m/s], along the shaft
  double shaft_roll = 0.0;        // phi_s [rad], positive towards the advancing side
  Vec3 air_velocity_F() const;    // model/state.cpp
};

struct State {
  double time = 0.0;
  double load_factor = 1.0;  // scales applied loads (load continuation)
  HubFrameMotion frame;
  // Inputs an analysis sets (with the frame and the load factor): elements read the controls;
  // the frame's air velocity is made from the flight condition.
  Controls controls;
  FlightCondition flight;
  std::vector<NodeState> nodes;
  std::vector<ScalarState> scalars;
};

}  // namespace colibri
