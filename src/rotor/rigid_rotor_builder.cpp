#include "rotor/rigid_rotor_builder.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "aero/inflow.hpp"
#include "aero/rigid_blade_aerodynamics.hpp"
#include "math/rotation.hpp"
#include "rotor/aero_sections.hpp"
#include "structure/hinged_rigid_blade.hpp"

namespace colibri {

namespace {

// Strip aerodynamics on rigid blades (no hub; inflow none or uniform momentum): Gauss
// stations over the aerodynamic span from the hinge (aerodynamics.stations of them),
// chord linear between the sections, the airfoil of the section inboard of the station.
void add_rigid_blade_aerodynamics(const CaseSpec& spec, RotorModel& rotor) {
  const AeroSpec& a = spec.aero;
  const RigidBladeSpec& rb = spec.rotor.rigid_blade;
  auto env = std::make_shared<RotorAeroEnvironment>();
  env->density = a.density;
  env->speed_of_sound = a.speed_of_sound;
  env->blades = spec.rotor.blades;
  env->tip_radius = rb.hinge_offset + rb.length;
  env->inflow = a.inflow == "none" ? InflowModel::none : InflowModel::uniform;
  rotor.aero = env;
  const AeroSections sections(a, rotor.airfoils);
  // Stations over [s_cut, L] (s from the hinge).
  const double s_cut = std::clamp(a.root_cutout - rb.hinge_offset, 0.0, rb.length);
  std::vector<RigidBladeStation> stations;
  gsl_integration_glfixed_table* gauss =
      gsl_integration_glfixed_table_alloc(static_cast<size_t>(a.stations));
  for (size_t i = 0; i < gauss->n; ++i) {
    RigidBladeStation st;
    gsl_integration_glfixed_point(s_cut, rb.length, i, &st.s, &st.weight, gauss);
    const AeroSection sec = sections.at(st.s);
    st.chord = sec.chord;
    st.airfoil = sec.airfoil;
    st.airfoil_outboard = sec.airfoil_outboard;
    st.blend = sec.blend;
    stations.push_back(st);
  }
  gsl_integration_glfixed_table_free(gauss);
  if (env->inflow == InflowModel::uniform) {
    // What the starting guess needs (the guess itself: operating_state, at the analysis's
    // collective).
    const double R = env->tip_radius, omega = spec.omega;
    rotor.inflow_guess.omega = omega;
    rotor.inflow_guess.solidity_slope =
        spec.rotor.blades * sections.mean_chord() / (M_PI * R) * 2.0 * M_PI;
    rotor.inflow_guess.tip_radius = R;
    Scalar v0;
    v0.label = "rotor.inflow";
    v0.unit = "m/s";
    v0.scale = std::max(1.0, 0.05 * omega * R);
    v0.algebraic = true;
    rotor.inflow_state = rotor.model.add_scalar(v0);
    rotor.inflow_states.push_back(rotor.inflow_state);
    rotor.model.add_element(
        std::make_unique<MomentumInflow>("rotor.momentum_inflow", rotor.inflow_state, env));
  }
  const int nb = spec.rotor.blades;
  for (int k = 0; k < nb; ++k) {
    auto element = std::make_unique<RigidBladeAerodynamics>(
        "blade" + std::to_string(k + 1) + ".aero", rotor.blades[static_cast<size_t>(k)].coordinate,
        2.0 * M_PI * k / nb,
        rb.hinge == "flap" ? RigidBladeAerodynamics::Hinge::flap : RigidBladeAerodynamics::Hinge::lag,
        rb.hinge_offset, stations, env, rotor.inflow_state);
    rotor.rigid_strips.push_back(element.get());
    rotor.model.add_element(std::move(element));
  }
}

// N rigid blades on hinges, optionally on a hub with in-plane degrees of freedom.
}  // namespace

std::unique_ptr<RotorModel> build_rigid_rotor(const CaseSpec& spec) {
  auto rotor = std::make_unique<RotorModel>();
  const RigidBladeSpec& rb = spec.rotor.rigid_blade;
  int hx = -1, hy = -1;
  if (spec.rotor.hub.enabled) {
    Scalar hub;
    hub.second_order = true;
    hub.unit = "m";
    hub.scale = 0.1;
    hub.label = "hub.x";
    hx = rotor->model.add_scalar(hub);
    hub.label = "hub.y";
    hy = rotor->model.add_scalar(hub);
  }
  // The hub's coordinates in the fixed frame for the multiblade route and for anisotropic
  // hubs, in the rotating frame otherwise (isotropic hubs: time-invariant there).
  const HubFrame hub_frame = spec.eigen.frame == "multiblade" || !spec.rotor.hub.isotropic()
                                ? HubFrame::fixed
                                : HubFrame::rotating;
  RigidBladeProperties p;
  p.mass = rb.mass;
  p.first_moment = rb.first_moment;
  p.second_moment = rb.second_moment;
  p.hinge_offset = rb.hinge_offset;
  p.piecewise = rb.damper_law == "piecewise_linear";
  p.knee_rate = rb.damper_knee_rate;
  p.post_knee = rb.damper_post_knee;
  const int nb = spec.rotor.blades;
  for (int k = 0; k < nb; ++k) {
    p.spring = rb.spring;
    p.damper = rb.damper;
    p.piecewise = rb.damper_law == "piecewise_linear";
    for (const BladeChangeSpec& change : spec.rotor.blade_changes)
      if (change.blade == k + 1) {
        if (change.has_spring) p.spring = change.spring;
        if (change.has_damper) {  // a changed damper is linear: 0 is an inoperative one
          p.damper = change.damper;
          p.piecewise = false;
        }
      }
    Scalar angle;
    angle.second_order = true;
    angle.unit = "rad";
    angle.label = "blade" + std::to_string(k + 1) + "." + rb.hinge;
    const int q = rotor->model.add_scalar(angle);
    rotor->model.add_element(std::make_unique<HingedRigidBlade>(
        angle.label, q, 2.0 * M_PI * k / nb,
        rb.hinge == "flap" ? HingedRigidBlade::Hinge::flap : HingedRigidBlade::Hinge::lag, p, hx,
        hy, hub_frame));
    BladeNodes bn;
    bn.root_frame = exp_so3(2.0 * M_PI * k / nb * Vec3::UnitZ());
    bn.coordinate = q;
    bn.r_hat = bn.root_frame.col(0);
    bn.hinge_axis = rb.hinge == "flap" ? Vec3(bn.r_hat.cross(Vec3::UnitZ())) : Vec3::UnitZ();
    bn.hinge_offset = rb.hinge_offset;
    bn.length = rb.length > 0.0 ? rb.length : 1.5 * rb.second_moment / rb.first_moment;
    rotor->blades.push_back(std::move(bn));
  }
  if (spec.rotor.hub.enabled) {
    const HubSpec& h = spec.rotor.hub;
    HubSupportProperties hp;
    hp.mass_x = h.mass_x;
    hp.mass_y = h.mass_y;
    hp.stiffness_x = h.stiffness_x;
    hp.stiffness_y = h.stiffness_y;
    hp.damping_x = h.damping_x;
    hp.damping_y = h.damping_y;
    rotor->model.add_element(std::make_unique<HubSupport>("hub", hx, hy, hp, hub_frame));
    rotor->hub_coordinates = {hx, hy};
    rotor->hub_frame_fixed = hub_frame == HubFrame::fixed;
  }
  if (spec.aero.enabled) add_rigid_blade_aerodynamics(spec, *rotor);
  rotor->model.finalize();
  return rotor;
}

}  // namespace colibri
