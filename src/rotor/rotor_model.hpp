// Builds the model a case names: N blades of three-node finite-volume beams in the hub
// frame H (z along the shaft, rotor turning counter-clockwise seen from above), with root
// offset (hub radius) and precone, plus the dead loads. Only what the case names is built.
//
// Blade root frame B of blade k: R_B = Rz(2 pi k / N) Ry(-precone): x along span, y towards
// the leading edge (in-plane, lag), z up (flap). Blades are built at zero pitch: the
// collective and cyclic are inputs of the state (State::controls), acting through the
// blade's pitch bearing, or at its root when it has none (rotor/operating_point.hpp). The reference line is a circular arc of
// constant curvature (curvature_flap, curvature_lag) in B; the section frames carry the
// pretwist about the span axis.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "aero/rigid_blade_aerodynamics.hpp"
#include "aero/strip_aerodynamics.hpp"
#include "model/model.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

class Joint;

struct BladeNodes {
  Mat3 root_frame = Mat3::Identity();  // R_B
  std::vector<int> nodes;              // root to tip (at a hinge: its outboard node)
  int root_node = -1;                  // the node clamped to the hub (elastic blades)
  std::vector<double> span;            // reference arc length of each node [m]
  int coordinate = -1;                 // rigid blade: model scalar of its hinge angle
  // Rigid blade geometry (H): hinge at hinge_offset r_hat, axis hinge_axis; the blade drawn
  // as a stick of `length` from the hinge (the uniform rod's, or 3 I / (2 S)).
  Vec3 r_hat = Vec3::UnitX(), hinge_axis = Vec3::UnitZ();
  double hinge_offset = 0.0, length = 0.0;
  // Elastic blade hinges (rotor.blade.hinges), root to tip, and their types.
  std::vector<const Joint*> hinges;
  std::vector<std::string> hinge_types;
  // The pitch (elastic blades): the controls turn the model nodes pitched_from..pitched_to
  // (the blade outboard of its pitch bearing, or all of it) about pitch_axis through
  // pitch_point (H, zero pitch). driven_root: the clamped root node the controls turn (a
  // blade with no pitch bearing on no hub), or -1; else pitch_joint follows the controls.
  double azimuth = 0.0;  // psi_k [rad]
  int pitched_from = -1, pitched_to = -1;
  Vec3 pitch_point = Vec3::Zero(), pitch_axis = Vec3::UnitX();
  int driven_root = -1;
  const Joint* pitch_joint = nullptr;
  // A blade on hinges with no pitch bearing: the case's collective built into its geometry
  // (root_frame includes it) [rad]; the controls cannot change it.
  double built_in_pitch = 0.0;
};

// The operating point of an analysis: what it may vary on one built model.
struct OperatingPoint {
  double omega = 0.0;  // rotor speed [rad/s]
  Controls controls;
  FlightCondition flight;
};

// The inflow's starting guess (hover momentum and blade-element theory, Leishman 3.3) at the
// speed the case names, for a given collective.
struct InflowGuess {
  double omega = 0.0;         // [rad/s]
  double solidity_slope = 0;  // sigma a, a = 2 pi
  double tip_radius = 0.0;    // [m]
  double twist_75 = 0.0;      // pretwist at 0.75 of the span [rad] (0 for rigid blades)
};

struct RotorModel {
  Model model;
  std::vector<BladeNodes> blades;
  Vec3 shaft_axis = Vec3::UnitZ();
  // Aerodynamics (empty without an `aerodynamics` section).
  std::shared_ptr<RotorAeroEnvironment> aero;
  std::vector<std::shared_ptr<const AirfoilTable>> airfoils;
  std::vector<const StripAerodynamics*> strips;
  std::vector<const RigidBladeAerodynamics*> rigid_strips;  // rigid blades: one per blade
  int inflow_state = -1;           // scalar index of v_0 (uniform, linear, Pitt-Peters)
  std::vector<int> inflow_states;  // all inflow states (Pitt-Peters: v_0, v_s, v_c)
  // Hub degrees of freedom (model scalars x, y; empty without a hub), written in the fixed
  // frame F (multiblade route) or in the rotating frame H.
  std::vector<int> hub_coordinates;
  // Elastic blades on a hub: the hub's node (moving in H's plane), or -1.
  int hub_node = -1;
  bool hub_frame_fixed = false;
  // The case file's operating point: the inputs an analysis starts from unless it varies
  // them (no element reads it).
  OperatingPoint case_point;
  InflowGuess inflow_guess;
  // Some blade's pitch is built in (BladeNodes::built_in_pitch): the controls are the case's.
  bool fixed_pitch = false;
};

// Throws InputError for geometry problems found while building (e.g. coincident nodes).
std::unique_ptr<RotorModel> build_rotor_model(const CaseSpec& spec);
// How many rotor models have been built in this process (tests: a sweep over the operating
// point builds one).
int rotor_model_builds();

// Hub-frame motion for a rotor speed Omega [rad/s] at rotor azimuth psi [rad] (H turned by
// psi from F about the shaft) in a flight condition: the freestream turns backwards in H.
inline HubFrameMotion hub_motion(const FlightCondition& flight, double omega,
                                 double azimuth = 0.0) {
  HubFrameMotion m;
  m.omega = omega * Vec3::UnitZ();
  const double c = std::cos(azimuth), s = std::sin(azimuth);
  const Vec3 A = flight.air_velocity_F();
  m.air_velocity = Vec3(c * A.x() + s * A.y(), -s * A.x() + c * A.y(), A.z());
  m.azimuth = azimuth;
  return m;
}
// The same in the case's flight condition (tests and tools that vary only the speed).
inline HubFrameMotion hub_motion(const RotorModel& rotor, double omega, double azimuth = 0.0) {
  return hub_motion(rotor.case_point.flight, omega, azimuth);
}

}  // namespace colibri
