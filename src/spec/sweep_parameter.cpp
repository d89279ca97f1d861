#include "spec/sweep_parameter.hpp"

#include <cmath>
#include <limits>

namespace colibri {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool rigid(const CaseSpec& c) { return c.rotor.rigid_blade.enabled; }
bool hub(const CaseSpec& c) { return c.rotor.hub.enabled; }
bool any(const CaseSpec&) { return true; }
bool aero(const CaseSpec& c) { return c.aero.enabled; }

}  // namespace

const std::vector<SweepParameter>& sweep_parameters() {
  static const std::vector<SweepParameter> list = {
      {"rotor.collective_deg", "deg", M_PI / 180.0, -90.0, 90.0, false,
       "collective pitch theta_0 (through the pitch bearing, or at the blade root)", "", any,
       [](CaseSpec& c, double v) { c.rotor.collective = v; }, true},
      {"aerodynamics.flight.climb_velocity", "m/s", 1.0, -kInf, kInf, false,
       "climb velocity along the shaft", "an aerodynamics section", aero,
       [](CaseSpec& c, double v) { c.aero.climb_velocity = v; }, true},
      {"aerodynamics.flight.forward_velocity", "m/s", 1.0, 0.0, kInf, false,
       "flight speed (in the shaft plane, less the shaft tilt; edgewise flight needs a march: "
       "its modes are periodic)", "an aerodynamics section", aero,
       [](CaseSpec& c, double v) { c.aero.forward_velocity = v; }, true},
      {"aerodynamics.flight.advance_ratio", "dimensionless", 1.0, 0.0, 5.0, false,
       "advance ratio mu = V cos(alpha_s) / (Omega R): sets the forward velocity at the case's "
       "omega and shaft tilt", "an aerodynamics section", aero,
       [](CaseSpec& c, double mu) {
         c.aero.forward_velocity = mu * c.omega * tip_radius(c.rotor) / std::cos(c.aero.shaft_tilt);
       },
       true},
      {"aerodynamics.flight.shaft_tilt_deg", "deg", M_PI / 180.0, -90.0, 90.0, false,
       "forward tilt of the shaft into the flight velocity", "an aerodynamics section", aero,
       [](CaseSpec& c, double v) { c.aero.shaft_tilt = v; }, true},
      {"rotor.rigid_blade.damper", "N m s/rad", 1.0, 0.0, kInf, false,
       "hinge (lag) damper of every blade", "a rigid_blade rotor", rigid,
       [](CaseSpec& c, double v) { c.rotor.rigid_blade.damper = v; }},
      {"rotor.rigid_blade.spring", "N m/rad", 1.0, 0.0, kInf, false,
       "hinge spring of every blade", "a rigid_blade rotor", rigid,
       [](CaseSpec& c, double v) { c.rotor.rigid_blade.spring = v; }},
      {"rotor.hub.damping", "N s/m", 1.0, 0.0, kInf, false,
       "hub damping, both in-plane directions", "rotor.hub", hub,
       [](CaseSpec& c, double v) { c.rotor.hub.damping_x = c.rotor.hub.damping_y = v; }},
      {"rotor.hub.stiffness", "N/m", 1.0, 0.0, kInf, true,
       "hub stiffness, both in-plane directions", "rotor.hub", hub,
       [](CaseSpec& c, double v) { c.rotor.hub.stiffness_x = c.rotor.hub.stiffness_y = v; }},
      {"rotor.hub.mass", "kg", 1.0, 0.0, kInf, true, "hub mass, both in-plane directions",
       "rotor.hub", hub, [](CaseSpec& c, double v) { c.rotor.hub.mass_x = c.rotor.hub.mass_y = v; }},
  };
  return list;
}

const SweepParameter* find_sweep_parameter(const std::string& name) {
  for (const SweepParameter& p : sweep_parameters())
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace colibri
