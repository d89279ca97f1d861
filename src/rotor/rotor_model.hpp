// Builds the model a case names: N blades of three-node finite-volume beams in the hub
// frame H (z along the shaft, rotor turning counter-clockwise seen from above), with root
// offset (hub radius) and precone, plus the dead loads. Only what the case names is built.
//
// Blade root frame B of blade k: R_B = Rz(2 pi k / N) Ry(-precone): x along span, y towards
// the leading edge (in-plane, lag), z up (flap). The reference line is a circular arc of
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
  // Air velocity relative to the hub in the non-rotating shaft frame F (x downstream) [m/s].
  Vec3 air_velocity_F = Vec3::Zero();
};

// Throws InputError for geometry problems found while building (e.g. coincident nodes).
std::unique_ptr<RotorModel> build_rotor_model(const CaseSpec& spec);

// Hub-frame motion for a rotor speed Omega [rad/s].
// Hub-frame motion for a rotor speed Omega [rad/s] at rotor azimuth psi [rad] (H turned by
// psi from F about the shaft): the freestream turns backwards in H.
inline HubFrameMotion hub_motion(const RotorModel& rotor, double omega, double azimuth = 0.0) {
  HubFrameMotion m;
  m.omega = omega * rotor.shaft_axis;
  const double c = std::cos(azimuth), s = std::sin(azimuth);
  const Vec3& A = rotor.air_velocity_F;
  m.air_velocity = Vec3(c * A.x() + s * A.y(), -s * A.x() + c * A.y(), A.z());
  m.azimuth = azimuth;
  return m;
}

}  // namespace colibri
