// The controls are inputs of one built model (issue 17: operating point): the residual's
// analytic control columns (rotor/control_derivative.hpp) against central differences of
// the assembled residual at a forward-flight state, for elastic blades on a pitch bearing
// (rigid controls and a pitch link), on a clamped root and on a hub, and for rigid blades;
// a sweep over the operating point builds one model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "analysis/run_case.hpp"
#include "io/case_reader.hpp"
#include "model/assembly.hpp"
#include "rotor/control_derivative.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "test_support.hpp"

namespace colibri {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A generic state in forward flight: the operating state at (6, 2, -1.5) deg, the flight
// condition `V` m/s with the shaft tilted 5 deg forward, at azimuth 0.7 rad, with the nodes
// and the scalars moved off it and moving (so that no term vanishes by symmetry).
State forward_flight_state(const RotorModel& rotor, double omega, double V, unsigned seed) {
  OperatingPoint op;
  op.omega = omega;
  op.controls = Controls{6.0 * kDeg, 2.0 * kDeg, -1.5 * kDeg};
  op.flight.forward_velocity = V;
  op.flight.shaft_tilt = 5.0 * kDeg;
  State s = operating_state(rotor, op);
  s.frame = hub_motion(op.flight, omega, 0.7);
  std::mt19937 g(seed);
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    if (rotor.model.first_dof(static_cast<int>(i)) < 0) continue;
    test::randomize(s.nodes[i], g, 1e-3, 2e-3);
  }
  for (ScalarState& sc : s.scalars) {
    sc.q += 0.01 * test::random_vec(g, 1.0).x();
    sc.v = 0.01 * test::random_vec(g, 1.0).x();
  }
  set_controls(rotor, s.controls, s);  // the driven roots at this azimuth
  return s;
}

// max |B - B_fd| / max |B_fd| over the three control columns.
double control_column_error(const RotorModel& rotor, const State& state) {
  Eigen::MatrixXd B;
  control_derivative(rotor, state, B);
  Assembler assembler(rotor.model);
  const int n = rotor.model.dof_count();
  Eigen::VectorXd rp(n), rm(n);
  Eigen::MatrixXd fd(n, 3);
  const double h = 1e-6;  // rad
  for (int j = 0; j < 3; ++j) {
    State sp = state, sm = state;
    Controls up = state.controls, um = state.controls;
    double* cp[3] = {&up.theta0, &up.theta1c, &up.theta1s};
    double* cm[3] = {&um.theta0, &um.theta1c, &um.theta1s};
    *cp[j] += h;
    *cm[j] -= h;
    set_controls(rotor, up, sp);
    set_controls(rotor, um, sm);
    assembler.assemble(sp, JacobianCoefficients{0.0, 0.0, 0.0}, rp, nullptr);
    assembler.assemble(sm, JacobianCoefficients{0.0, 0.0, 0.0}, rm, nullptr);
    fd.col(j) = (rp - rm) / (2.0 * h);
  }
  const double size = fd.cwiseAbs().maxCoeff();
  std::printf("control columns: max |B_fd| %.3e, error %.3e\n", size, (B - fd).cwiseAbs().maxCoeff() / size);
  EXPECT_GT(size, 0.0) << "the controls change nothing: the test would prove nothing";
  return (B - fd).cwiseAbs().maxCoeff() / size;
}

CaseSpec articulated_in_forward_flight(const std::string& control) {
  CaseSpec spec = read_case("cases/articulated_rotor_cyclic_march.yaml");
  for (HingeSpec& hinge : spec.rotor.blade.hinges)
    if (hinge.type == "pitch") hinge.control = control;
  return spec;
}

TEST(ControlColumns, ElasticBladesOnAPitchLinkInForwardFlight) {
  const CaseSpec spec = articulated_in_forward_flight("link");
  const auto rotor = build_rotor_model(spec);
  ASSERT_NE(rotor->blades[0].pitch_joint, nullptr);
  EXPECT_LT(control_column_error(*rotor, forward_flight_state(*rotor, 30.0, 40.0, 1)), 1e-6);
}

TEST(ControlColumns, ElasticBladesOnRigidControlsInForwardFlight) {
  const CaseSpec spec = articulated_in_forward_flight("prescribed");
  const auto rotor = build_rotor_model(spec);
  EXPECT_LT(control_column_error(*rotor, forward_flight_state(*rotor, 30.0, 40.0, 2)), 1e-6);
}

TEST(ControlColumns, CantileverBladesPitchedAtTheirClampedRoot) {
  const CaseSpec spec = read_case("cases/hover_elastic_rotor.yaml");
  const auto rotor = build_rotor_model(spec);
  ASSERT_GE(rotor->blades[0].driven_root, 0);
  EXPECT_LT(control_column_error(*rotor, forward_flight_state(*rotor, 27.0, 50.0, 3)), 1e-6);
}

TEST(ControlColumns, CantileverBladesOnAHubPitchedThroughTheRootWeld) {
  CaseSpec spec = read_case("cases/hover_elastic_rotor.yaml");
  spec.rotor.hub.enabled = true;
  spec.rotor.hub.mass_x = spec.rotor.hub.mass_y = 800.0;
  spec.rotor.hub.stiffness_x = spec.rotor.hub.stiffness_y = 2e5;
  const auto rotor = build_rotor_model(spec);
  ASSERT_NE(rotor->blades[0].pitch_joint, nullptr);
  EXPECT_LT(control_column_error(*rotor, forward_flight_state(*rotor, 27.0, 50.0, 4)), 1e-6);
}

TEST(ControlColumns, RigidBladesInForwardFlight) {
  const CaseSpec spec = read_case("cases/rigid_flap_cyclic_march.yaml");
  const auto rotor = build_rotor_model(spec);
  ASSERT_FALSE(rotor->rigid_strips.empty());
  EXPECT_LT(control_column_error(*rotor, forward_flight_state(*rotor, 30.0, 40.0, 5)), 1e-6);
}

// A rotor whose hinged blades have no pitch bearing has its collective built in: changing
// it is refused with the reason, never silently ignored.
TEST(Controls, BuiltInPitchRefusesOtherControls) {
  const CaseSpec spec = read_case("cases/air_resonance_hover.yaml");
  const auto rotor = build_rotor_model(spec);
  ASSERT_TRUE(rotor->fixed_pitch);
  State s = operating_state(*rotor, rotor->case_point);
  Controls other = rotor->case_point.controls;
  other.theta0 += 1.0 * kDeg;
  try {
    set_controls(*rotor, other, s);
    FAIL() << "expected the change of a built-in collective to be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("add a blade hinge of type pitch"), std::string::npos);
  }
}

// A collective sweep builds one model, and its last point (reached by changing the controls
// of the model built at the case's first collective) equals an eigen case at that collective
// alone: no build-time constant is left of the collective.
TEST(Controls, OneModelServesACollectiveSweep) {
  CaseSpec spec = read_case("cases/hover_collective_sweep.yaml");
  const int before = rotor_model_builds();
  const Results results = run_case(spec, nullptr);
  EXPECT_EQ(rotor_model_builds() - before, 1) << "a collective sweep builds one model";
  ASSERT_EQ(results.points.size(), spec.sweep_collective.size());
  // Against a model built for the last collective alone (an eigen case at that pitch).
  CaseSpec single = spec;
  single.analysis = "eigen";
  single.rotor.collective = spec.sweep_collective.back();
  const Results one = run_case(single, nullptr);
  ASSERT_EQ(one.points.size(), 1u);
  const Equilibrium& a = results.points.back().equilibrium;
  const Equilibrium& b = one.points[0].equilibrium;
  EXPECT_NEAR(a.thrust, b.thrust, 1e-8 * std::abs(b.thrust));
  EXPECT_NEAR(a.power, b.power, 1e-8 * std::abs(b.power));
  EXPECT_NEAR(a.tip_deflection.z(), b.tip_deflection.z(), 1e-9);
}

// A sweep over the flight condition builds one model too: a climb-speed sweep (axial flight,
// time-invariant) and a forward-speed sweep with the shaft along the flight path.
TEST(Controls, OneModelServesAFlightConditionSweep) {
  for (const char* parameter :
       {"aerodynamics.flight.climb_velocity", "aerodynamics.flight.forward_velocity"}) {
    CaseSpec spec = read_case("cases/hover_elastic_rotor.yaml");
    spec.analysis = "parameter_sweep";
    spec.sweep_parameter = parameter;
    spec.sweep_values = {0.0, 2.0, 4.0};
    spec.aero.shaft_tilt = 90.0 * kDeg;  // the flight velocity along the shaft: a climb
    const int before = rotor_model_builds();
    const Results results = run_case(spec, nullptr);
    EXPECT_EQ(rotor_model_builds() - before, 1) << parameter;
    ASSERT_EQ(results.points.size(), 3u) << parameter;
    // Climbing lowers the thrust at a fixed collective.
    EXPECT_LT(results.points[2].equilibrium.thrust, results.points[0].equilibrium.thrust)
        << parameter;
  }
}

}  // namespace
}  // namespace colibri
