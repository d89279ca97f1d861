// Hover aerodynamics against independent blade-element-momentum theory
// (tests/bemt_reference.hpp, written apart from colibri): rigid blades (beams stiff enough
// that their deflections change the loads by < 1e-7), constant lift slope.
//  1. Untwisted blades, uniform momentum inflow: thrust and induced power against the
//     classic small-angle closed form (0.1 %), and against the exact-geometry uniform-
//     inflow computation (same physics, 1e-5).
//  2. Linear twist, Prandtl tip loss, root cut-out, drag: colibri's blade-element momentum
//     inflow against the annulus-by-annulus computation (0.5 % asked; 2e-4 asserted, 5e-5
//     measured).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "aero/c81.hpp"
#include "aero_support.hpp"
#include "beam_cases.hpp"
#include "bemt_reference.hpp"
#include "hover_cases.hpp"
#include "analysis/run_case.hpp"
#include "rotor/rotor_model.hpp"
#include "rotor/rotor_performance.hpp"

using namespace colibri;
using namespace colibri::test;

namespace {

bemt_reference::Rotor reference_rotor(const HoverRotor& h) {
  bemt_reference::Rotor r;
  r.blades = h.blades;
  r.radius = h.radius;
  r.root_cutout = h.cutout;
  r.chord = h.chord;
  r.omega = h.omega;
  r.rho = h.rho;
  r.lift_slope = kLiftSlope;
  r.cd0 = h.cd0;
  r.tip_loss = h.tip_loss;
  const double th0 = h.collective, tw = h.twist, R = h.radius;
  r.pitch = [th0, tw, R](double x) { return th0 + tw * x / R; };
  return r;
}

RotorPerformance hover(const HoverRotor& h) {
  test::Solved s = test::solve(hover_case(h), h.omega, 0);
  EXPECT_TRUE(s.status.converged) << s.status.message;
  return rotor_performance(*s.rotor, s.state);
}

TEST(HoverBemt, UntwistedUniformInflowMatchesClosedForm) {
  HoverRotor h;
  h.collective = 3.0 * M_PI / 180.0;
  const RotorPerformance p = hover(h);
  const bemt_reference::Rotor ref = reference_rotor(h);
  const auto cf = bemt_reference::closed_form_uniform_small_angle(
      ref, bemt_reference::Twist::linear, h.collective);
  const auto exact = bemt_reference::uniform_inflow(ref, 64);
  ASSERT_GT(p.thrust, 1e3);
  std::printf("thrust vs closed form %+.2e, induced power %+.2e; vs exact uniform %+.2e\n",
              p.thrust / cf.thrust - 1, p.thrust * p.inflow / cf.induced_power - 1,
              p.thrust / exact.thrust - 1);
  // Induced power T v_0 (no drag here: it is the whole power, checked as well).
  EXPECT_NEAR(p.thrust / cf.thrust, 1.0, 1e-3);
  EXPECT_NEAR(p.thrust * p.inflow / cf.induced_power, 1.0, 1e-3);
  EXPECT_NEAR(p.thrust / exact.thrust, 1.0, 1e-6);
  EXPECT_NEAR(p.inflow / exact.inflow_velocity[0], 1.0, 1e-5);
  EXPECT_NEAR(p.power / exact.power, 1.0, 1e-5);
  EXPECT_NEAR(p.power / (p.thrust * p.inflow), 1.0, 1e-5);
}

TEST(HoverBemt, LinearTwistWithTipLossMatchesAnnulusBemt) {
  HoverRotor h;
  h.collective = 12.0 * M_PI / 180.0;
  h.twist = -8.0 * M_PI / 180.0;
  h.cutout = 1.0;
  h.cd0 = 0.01;
  h.inflow = "bemt";
  h.tip_loss = true;
  h.elements = 16;
  h.stations = 4;
  const RotorPerformance p = hover(h);
  const auto ref = bemt_reference::annulus_bemt(reference_rotor(h), 200);
  ASSERT_GT(p.thrust, 1e3);
  std::printf("annulus BEMT with tip loss: thrust %+.2e, power %+.2e\n", p.thrust / ref.thrust - 1,
              p.power / ref.power - 1);
  EXPECT_NEAR(p.thrust / ref.thrust, 1.0, 2e-4);
  EXPECT_NEAR(p.power / ref.power, 1.0, 2e-4);
  // Without tip loss the thrust is higher: the loss is really applied.
  h.tip_loss = false;
  EXPECT_GT(hover(h).thrust, 1.01 * p.thrust);
}

}  // namespace

namespace {

// Mach numbers outside a table are clamped and counted, and the count reaches the
// rotor's report: a table that stops at Mach 0.3 on a rotor whose tip runs at 0.59.
TEST(HoverBemt, MachOutsideTheTableIsCountedAndReported) {
  HoverRotor h;
  h.collective = 6.0 * M_PI / 180.0;
  CaseSpec spec = hover_case(h);
  {
    const Solved s = solve(spec, h.omega, 0);
    EXPECT_EQ(rotor_performance(*s.rotor, s.state).mach_out_of_range, 0);
  }
  const C81Data low = test::make_c81(
      "low-Mach table", 1.0, {0.0, 0.3}, [](double a, double) { return kLiftSlope * std::sin(a); },
      [](double, double) { return 0.01; }, [](double, double) { return 0.0; });
  const std::string path =
      (std::filesystem::temp_directory_path() / "colibri_low_mach.c81").string();
  {
    std::ofstream out(path);
    write_c81(low, out);
  }
  spec.aero.sections[0].airfoil = path;
  const Solved s = solve(spec, h.omega, 0);
  ASSERT_TRUE(s.status.converged);
  const RotorPerformance p = rotor_performance(*s.rotor, s.state);
  EXPECT_GT(p.mach_out_of_range, 0);
  const Equilibrium eq = record_equilibrium(*s.rotor, s.state, h.omega, s.status);
  // A count of look-ups since the model was built: the report's own look-ups add to it.
  EXPECT_GE(eq.mach_out_of_range, p.mach_out_of_range);
}

}  // namespace

namespace {

// Axial climb on one built model (the flight condition is an input of the state): a
// parameter sweep over aerodynamics.flight.climb_velocity against the independent uniform-
// inflow computation (tests/bemt_reference.hpp, exact geometry) at every climb speed; the
// thrust falls as the inflow angle grows, and the shaft power includes V_c T.
TEST(HoverBemt, ClimbSweepOnOneModelMatchesUniformInflowMomentum) {
  HoverRotor h;
  h.collective = 8.0 * M_PI / 180.0;
  h.cd0 = 0.01;
  CaseSpec spec = hover_case(h);
  spec.analysis = "parameter_sweep";
  spec.sweep_parameter = "aerodynamics.flight.climb_velocity";
  spec.sweep_values = {0.0, 3.0, 6.0, 9.0};
  spec.omega = h.omega;
  const int before = rotor_model_builds();
  const Results results = run_case(spec, nullptr);
  EXPECT_EQ(rotor_model_builds() - before, 1);
  ASSERT_EQ(results.points.size(), spec.sweep_values.size());
  double previous = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < results.points.size(); ++i) {
    bemt_reference::Rotor ref = reference_rotor(h);
    ref.climb_velocity = spec.sweep_values[i];
    const auto exact = bemt_reference::uniform_inflow(ref, 64);
    const Equilibrium& eq = results.points[i].equilibrium;
    std::printf("climb %.1f m/s: thrust %+.2e, power %+.2e, inflow %+.2e against uniform BEMT\n",
                ref.climb_velocity, eq.thrust / exact.thrust - 1, eq.power / exact.power - 1,
                eq.inflow / exact.inflow_velocity[0] - 1);
    EXPECT_NEAR(eq.thrust / exact.thrust, 1.0, 1e-5);
    EXPECT_NEAR(eq.power / exact.power, 1.0, 1e-5);
    EXPECT_NEAR(eq.inflow / exact.inflow_velocity[0], 1.0, 1e-5);
    EXPECT_LT(eq.thrust, previous);
    previous = eq.thrust;
  }
}

}  // namespace
