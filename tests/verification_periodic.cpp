// The periodic orbit by shooting and the wind-tunnel trim (analyses periodic and trim,
// issue 13) against the independent flap reference of tests/flap_reference.hpp: a rigid
// articulated blade (e = 0, uniform rod, linear lift, no drag, the inflow set through the
// freestream), Lock number 8, theta0 = 8 deg, lambda = 0.04, solved there by RK4 with 4000
// steps per revolution and Newton shooting on the RK4 map; here by colibri from a case file,
// Newton shooting on the generalized-alpha map (720 steps per revolution, rho_inf 0.9).
// The time discretization is the only difference: second order, measured 1.7e-5, 3.8e-5
// and 5.8e-5 of the flap amplitude at 360 steps for mu = 0.1, 0.3 and 0.5, a quarter of that
// at 720, so the stated tolerance 1e-4 relative has a margin of about 7 at mu = 0.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "aero/airfoil_table.hpp"
#include "aero/c81.hpp"
#include "analysis/analysis_registry.hpp"
#include "analysis/sweep.hpp"
#include "analysis/time_march.hpp"
#include "flap_reference.hpp"
#include "hover_cases.hpp"
#include "io/case_reader.hpp"
#include "orbit_march.hpp"

using namespace colibri;
using namespace colibri::test;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kLambda = 0.04;
constexpr int kSteps = 720;

// The reference's rotor with the lift of the very table the product reads (its Akima spline
// rounds the corner at +-90 deg, which reverse flow crosses).
FlapRotor lock8_rotor(const AirfoilTable& table) {
  FlapRotor r;
  r.set_lock_number(8.0);
  r.lift = [&table](double alpha) { return table.evaluate(alpha, 0.0).cl; };
  return r;
}

const AirfoilTable& product_table() {
  static const AirfoilTable table(read_c81(airfoil_file(0.0)), "linear test airfoil");
  return table;
}

// Runs `analysis_block` + the rotor through the case reader and the one sweep.
SweepPoint run_case(const FlapRotor& rotor, const FlapFlight& flight, const FlapControls& c,
                    const std::string& analysis_block, const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("colibri_periodic_" + name + ".yaml")).string();
  {
    std::string text = flap_case_yaml(rotor, flight, c, airfoil_file(0.0), analysis_block);
    // Without cyclic the keys are left out (an equilibrium refuses them).
    if (c.theta1c == 0.0 && c.theta1s == 0.0)
      for (const char* key : {"  cyclic_cos_deg: 0\n", "  cyclic_sin_deg: 0\n"})
        text.erase(text.find(key), std::string(key).size());
    std::ofstream out(path);
    out << text;
  }
  const CaseSpec spec = read_case(path);
  const Results r = run_sweep(spec, case_analysis(spec), nullptr);
  EXPECT_EQ(r.points.size(), 1u);
  return r.points.at(0);
}

std::string periodic_block(double omega) {
  std::ostringstream os;
  os.precision(17);
  os << "analysis: periodic\nomega: " << omega << "\nperiodic: {steps_per_revolution: " << kSteps
     << "}\n";
  return os.str();
}

}  // namespace

// The orbit against the reference at mu = 0.1, 0.3 and 0.5 (at 0.5 the stations inboard of
// 0.5 R on the retreating side are in reverse flow): blade 1's flap angle at every step,
// the thrust and the harmonics, within 1e-4 of the flap amplitude (relative for the thrust).
TEST(PeriodicOrbit, RigidFlappingBladeMatchesTheIndependentSolution) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const FlapControls controls{8.0 * kDeg, 0.0, 0.0};
  for (const double mu : {0.1, 0.3, 0.5}) {
    const FlapFlight flight = FlapFlight::from_ratios(rotor, mu, kLambda);
    const FlapReference ref(rotor, flight, controls);
    const FlapOrbit exact = flap_orbit(ref);
    const SweepPoint p = run_case(rotor, flight, controls, periodic_block(rotor.omega),
                                  "mu" + std::to_string(static_cast<int>(10 * mu)));
    const OrbitRecord& o = p.orbit;
    ASSERT_TRUE(o.present);
    ASSERT_EQ(o.azimuth.size(), kSteps + 1);
    double amplitude = 0.0, error = 0.0;
    for (Eigen::Index k = 0; k <= kSteps; ++k) {
      const double beta = exact.state_at(ref, o.azimuth[k])[0];
      amplitude = std::max(amplitude, std::abs(beta));
      error = std::max(error, std::abs(o.flap(k, 0) - beta));
    }
    std::printf("mu %.1f: flap max |beta| %.5f rad, orbit vs reference %.3e rad (%.2e relative); "
                "thrust %.6g N vs %.6g N; beta1c %.6f vs %.6f, beta1s %.6f vs %.6f rad; "
                "%d shooting iterations, residual %.2e\n",
                mu, amplitude, error, error / amplitude, o.thrust, exact.thrust, o.flap1c,
                exact.beta1c, o.flap1s, exact.beta1s, o.iterations, o.residual);
    EXPECT_LE(error, 1e-4 * amplitude) << "mu " << mu;
    EXPECT_NEAR(o.thrust, exact.thrust, 1e-4 * exact.thrust) << "mu " << mu;
    EXPECT_NEAR(o.flap0, exact.beta0, 1e-4 * amplitude);
    EXPECT_NEAR(o.flap1c, exact.beta1c, 1e-4 * amplitude);
    EXPECT_NEAR(o.flap1s, exact.beta1s, 1e-4 * amplitude);
    EXPECT_LE(o.residual, 1e-9);  // periodic.tolerance, the default
    EXPECT_NEAR(o.advance_ratio, mu, 1e-12);
    // Every blade flies the same orbit, shifted by its place (120 deg).
    for (Eigen::Index k = 0; k < kSteps; ++k) {
      const Eigen::Index shifted = (k + kSteps / 3) % kSteps;
      EXPECT_NEAR(o.flap(k, 1), o.flap(shifted, 0), 1e-6 * amplitude);
    }
  }
}

// Hover limit: at mu = 0 the orbit is the static equilibrium (the same model, analysis
// equilibrium) to 1e-9 rad, and the coning agrees with the reference's steady root.
TEST(PeriodicOrbit, InHoverItIsTheStaticEquilibrium) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const FlapControls controls{8.0 * kDeg, 0.0, 0.0};
  const FlapFlight flight = FlapFlight::from_ratios(rotor, 0.0, kLambda);
  const SweepPoint orbit = run_case(rotor, flight, controls, periodic_block(rotor.omega), "hover");
  std::ostringstream eq;
  eq.precision(17);
  eq << "analysis: equilibrium\nomega: " << rotor.omega
     << "\nequilibrium: {tolerance: 1.0e-13}\n";
  const SweepPoint statics = run_case(rotor, flight, controls, eq.str(), "hover_eq");
  const double coning = statics.equilibrium.coning;
  const FlapReference ref(rotor, flight, controls);
  std::printf("hover: equilibrium coning %.12f rad, orbit %.12f .. %.12f, reference %.12f\n",
              coning, orbit.orbit.flap.col(0).minCoeff(), orbit.orbit.flap.col(0).maxCoeff(),
              hover_coning(ref));
  for (Eigen::Index k = 0; k < orbit.orbit.flap.rows(); ++k)
    for (Eigen::Index b = 0; b < orbit.orbit.flap.cols(); ++b)
      EXPECT_NEAR(orbit.orbit.flap(k, b), coning, 1e-9);
  EXPECT_NEAR(coning, hover_coning(ref), 1e-9);
  EXPECT_NEAR(orbit.orbit.thrust, statics.equilibrium.thrust, 1e-9 * statics.equilibrium.thrust);
}

// Wind-tunnel trim to beta1c = beta1s = 0 at 30 kN, from the case's controls (the hover
// collective, no cyclic: a cold start) at mu = 0.1 .. 0.4 (mu = 0: the hover test below):
// the controls against the reference's trim within 1e-4 rad, in at most 8 Newton
// iterations (issue 13's cold-start bound).
TEST(Trim, RigidFlappingBladeCyclicMatchesTheIndependentTrim) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const double thrust = 30000.0;
  for (const double mu : {0.1, 0.2, 0.3, 0.4}) {
    const FlapFlight flight = FlapFlight::from_ratios(rotor, mu, kLambda);
    const FlapControls guess{8.0 * kDeg, 0.0, 0.0};
    const FlapTrim exact = flap_trim(rotor, flight, thrust, guess, 1000);  // RK4: 1e-9 rad
    std::ostringstream block;
    block.precision(17);
    block << periodic_block(rotor.omega) << "trim: {thrust: " << thrust << "}\n";
    std::string text = block.str();
    text.replace(text.find("analysis: periodic"), 18, "analysis: trim");
    const SweepPoint p =
        run_case(rotor, flight, guess, text, "trim" + std::to_string(static_cast<int>(10 * mu)));
    const OrbitRecord& o = p.orbit;
    std::printf("mu %.1f trim: theta0 %.8f (reference %.8f), theta1c %.8f (%.8f), theta1s %.8f "
                "(%.8f) rad; %d trim iterations, %d revolutions (%d with transitions), "
                "condition %.3g\n",
                mu, o.theta0, exact.controls.theta0, o.theta1c, exact.controls.theta1c,
                o.theta1s, exact.controls.theta1s, o.trim_iterations, o.revolutions,
                o.transition_revolutions, o.jacobian_condition);
    ASSERT_TRUE(o.trimmed);
    EXPECT_LE(o.trim_iterations, 8);
    EXPECT_NEAR(o.theta0, exact.controls.theta0, 1e-4);
    EXPECT_NEAR(o.theta1c, exact.controls.theta1c, 1e-4);
    EXPECT_NEAR(o.theta1s, exact.controls.theta1s, 1e-4);
    EXPECT_NEAR(o.thrust, thrust, 1e-8 * thrust);
    EXPECT_LE(std::abs(o.flap1c), 1e-8);
    EXPECT_LE(std::abs(o.flap1s), 1e-8);
  }
}

// Free-flight trim (trim.free_flight) against the reference's own (tests/flap_reference.hpp
// flap_free_flight_trim: the airframe's statics written there again, the orbit by RK4): the
// controls and the shaft's tilt and roll within 1e-4 rad at mu 0.15 and 0.35 (the time
// discretization's error, as for the wind-tunnel trim above), and the balance itself on the
// product's record: the rotor's mean force tilted forward by the drag, its line of action
// through the centre of mass.
TEST(Trim, FreeFlightMatchesTheIndependentTrim) {
  const FlapRotor rotor = lock8_rotor(product_table());
  FlapAirframe airframe;
  airframe.weight = 30000.0;         // N
  airframe.drag_area = 1.5;          // m^2
  airframe.cg_below_hub = 1.2;       // m
  airframe.pitching_moment = -3000;  // N m, nose down
  for (const double mu : {0.15, 0.35}) {
    const double V = mu * rotor.omega * rotor.radius;
    const FlapControls guess{8.0 * kDeg, 0.0, 0.0};
    const FlapFreeFlightTrim exact =
        flap_free_flight_trim(rotor, V, airframe, guess, 2.0 * kDeg, 1000);
    FlapFlight flight;
    flight.forward_velocity = V;
    flight.shaft_tilt = 2.0 * kDeg;  // the product's first guess
    std::ostringstream block;
    block.precision(17);
    block << periodic_block(rotor.omega) << "trim:\n  free_flight: {weight: " << airframe.weight
          << ", drag_area: " << airframe.drag_area << ", cg_below_hub: " << airframe.cg_below_hub
          << ", pitching_moment: " << airframe.pitching_moment << "}\n";
    std::string text = block.str();
    text.replace(text.find("analysis: periodic"), 18, "analysis: trim");
    const SweepPoint p = run_case(rotor, flight, guess, text,
                                  "free_flight" + std::to_string(static_cast<int>(100 * mu)));
    const OrbitRecord& o = p.orbit;
    std::printf("mu %.2f free flight: theta0 %.8f (reference %.8f), theta1c %.8f (%.8f), "
                "theta1s %.8f (%.8f), tilt %.8f (%.8f), roll %.8f (%.8f) rad; %d iterations "
                "(reference %d), condition %.3g\n",
                mu, o.theta0, exact.controls.theta0, o.theta1c, exact.controls.theta1c,
                o.theta1s, exact.controls.theta1s, o.shaft_tilt, exact.shaft_tilt, o.shaft_roll,
                exact.shaft_roll, o.trim_iterations, exact.iterations, o.jacobian_condition);
    ASSERT_TRUE(o.trimmed);
    EXPECT_EQ(o.trim_kind, "free_flight");
    EXPECT_NEAR(o.theta0, exact.controls.theta0, 1e-4);
    EXPECT_NEAR(o.theta1c, exact.controls.theta1c, 1e-4);
    EXPECT_NEAR(o.theta1s, exact.controls.theta1s, 1e-4);
    EXPECT_NEAR(o.shaft_tilt, exact.shaft_tilt, 1e-4);
    EXPECT_NEAR(o.shaft_roll, exact.shaft_roll, 1e-4);
    // The balance on the product's own numbers: vertical, the weight and the drag's share;
    // along the shaft's normal, the force through the centre of mass (M_y + h F_x + M_f = 0).
    const double D = 0.5 * rotor.rho * V * V * airframe.drag_area;
    EXPECT_NEAR(o.drag, D, 1e-12 * D);
    const double a = o.shaft_tilt, ph = o.shaft_roll;
    EXPECT_NEAR(o.air_force.z(), (airframe.weight * std::cos(a) + D * std::sin(a)) * std::cos(ph),
                1e-7 * airframe.weight);
    EXPECT_NEAR(o.air_moment.y() + airframe.cg_below_hub * o.air_force.x() +
                    airframe.pitching_moment,
                0.0, 1e-7 * airframe.weight * rotor.radius);
    // No drag in the airfoil, no induced inflow: all the power is parasite (propulsive), and
    // in balance that is the airframe's drag times the speed.
    EXPECT_NEAR(o.parasite_power, o.power, 1e-5 * o.power);
    EXPECT_NEAR(o.parasite_power, D * V, 1e-7 * D * V);
    EXPECT_NEAR(o.induced_power, 0.0, 1e-12 * o.power);
  }
}

// The power split of a free-flight trim with drag and Glauert's momentum inflow
// (cases/rigid_rotor_free_flight_sweep.yaml at 45 m/s, mu 0.3): induced, parasite and
// profile power add up to the shaft power (energy over a periodic orbit; 1e-5, the
// scheme's error in the mean of the flapping's work), the parasite power is the airframe's
// D V, and the induced power is Glauert's T v_i with v_i solved here from the thrust, speed
// and shaft tilt, v_i = T / (2 rho A sqrt((V cos a)^2 + (V sin a + v_i)^2)): at each azimuth
// to 1e-6, and within 0.5 % from the mean thrust (measured 0.13 %).
TEST(Trim, FreeFlightPowerSplitAddsUpAndFollowsGlauert) {
  CaseSpec spec = read_case(std::string(COLIBRI_SOURCE_DIR) +
                            "/cases/rigid_rotor_free_flight_sweep.yaml");
  spec.sweep_values = {45.0};
  spec.output.clear();
  const Results r = run_sweep(spec, case_analysis(spec), nullptr);
  ASSERT_EQ(r.points.size(), 1u);
  const OrbitRecord& o = r.points[0].orbit;
  ASSERT_TRUE(o.trimmed);
  const double rho = spec.aero.density, R = 5.0, A = M_PI * R * R, V = 45.0;
  const double D = 0.5 * rho * V * V * spec.trim.airframe.drag_area;
  auto glauert = [&](double T) {  // the induced velocity of thrust T at the trimmed attitude
    double v = std::sqrt(std::abs(T) / (2.0 * rho * A));
    for (int it = 0; it < 200; ++it)
      v = T / (2.0 * rho * A *
               std::hypot(V * std::cos(o.shaft_tilt), V * std::sin(o.shaft_tilt) + v));
    return v;
  };
  // Uniform momentum inflow is algebraic: it follows the 3/rev thrust, so the induced power is
  // the mean of T v_i(T) over the revolution, a little above T v_i(T) of the mean thrust (by
  // about the thrust's relative variance).
  const Eigen::Index N = o.thrust_history.size() - 1;
  double per_azimuth = 0.0;
  for (Eigen::Index k = 0; k < N; ++k)
    per_azimuth += o.thrust_history[k] * glauert(o.thrust_history[k]) / static_cast<double>(N);
  const double v = glauert(o.thrust);
  std::printf("power %.6g W: induced %.6g (Glauert %.6g of the mean thrust, %.6g over the "
              "azimuths), parasite %.6g (D V %.6g), profile %.6g; sum - power %.3g W\n",
              o.power, o.induced_power, o.thrust * v, per_azimuth, o.parasite_power, D * V,
              o.profile_power, o.induced_power + o.parasite_power + o.profile_power - o.power);
  EXPECT_NEAR(o.induced_power + o.parasite_power + o.profile_power, o.power, 1e-5 * o.power);
  EXPECT_NEAR(o.parasite_power, D * V, 1e-7 * D * V);
  EXPECT_NEAR(o.induced_power, per_azimuth, 1e-6 * per_azimuth);
  EXPECT_NEAR(o.induced_power, o.thrust * v, 5e-3 * o.thrust * v);
}

// A thrust the rotor cannot reach (30 times the stall-free range of this blade): the trim
// stops with a failure naming the target that failed, never a silent answer.
TEST(Trim, AnUnreachableThrustNamesTheTarget) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const FlapFlight flight = FlapFlight::from_ratios(rotor, 0.3, kLambda);
  const FlapControls guess{8.0 * kDeg, 0.0, 0.0};
  std::string text = periodic_block(rotor.omega) + "trim: {thrust: 1.0e6, max_iterations: 6}\n";
  text.replace(text.find("analysis: periodic"), 18, "analysis: trim");
  try {
    run_case(rotor, flight, guess, text, "trim_unreachable");
    FAIL() << "an unreachable thrust was trimmed";
  } catch (const std::runtime_error& e) {
    std::printf("unreachable: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("trim.thrust"), std::string::npos) << e.what();
  }
}

// A weight the rotor cannot carry in free flight: the trim stops naming the balance that
// failed (the vertical one), never a silent answer.
TEST(Trim, AnUnreachableWeightInFreeFlightNamesTheBalance) {
  const FlapRotor rotor = lock8_rotor(product_table());
  FlapFlight flight;
  flight.forward_velocity = 0.3 * rotor.omega * rotor.radius;
  const FlapControls guess{8.0 * kDeg, 0.0, 0.0};
  std::string text = periodic_block(rotor.omega) +
                     "trim:\n  free_flight: {weight: 1.0e6, drag_area: 1.0, cg_below_hub: 1.0}\n"
                     "  max_iterations: 6\n";
  text.replace(text.find("analysis: periodic"), 18, "analysis: trim");
  try {
    run_case(rotor, flight, guess, text, "free_flight_unreachable");
    FAIL() << "an unreachable weight was trimmed";
  } catch (const std::runtime_error& e) {
    std::printf("unreachable weight: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("vertical force balance"), std::string::npos) << e.what();
  }
}

// Hover limit of the trim: at mu = 0 the trimmed cyclic vanishes and the trimmed collective
// is the hover equilibrium's for the same thrust (the equilibrium at that collective gives
// the target thrust to 1e-8).
TEST(Trim, InHoverTheCollectiveIsTheEquilibriumOne) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const double thrust = 30000.0;
  const FlapFlight flight = FlapFlight::from_ratios(rotor, 0.0, kLambda);
  const FlapControls guess{8.0 * kDeg, 0.0, 0.0};
  std::string text = periodic_block(rotor.omega) + "trim: {thrust: 30000.0, tolerance: 1.0e-11}\n";
  text.replace(text.find("analysis: periodic"), 18, "analysis: trim");
  const OrbitRecord o = run_case(rotor, flight, guess, text, "trim_hover").orbit;
  ASSERT_TRUE(o.trimmed);
  EXPECT_LE(std::abs(o.theta1c), 1e-9);
  EXPECT_LE(std::abs(o.theta1s), 1e-9);
  std::ostringstream eq;
  eq.precision(17);
  eq << "analysis: equilibrium\nomega: " << rotor.omega << "\nequilibrium: {tolerance: 1.0e-13}\n";
  const SweepPoint statics =
      run_case(rotor, flight, FlapControls{o.theta0, 0.0, 0.0}, eq.str(), "trim_hover_eq");
  std::printf("hover trim: theta0 %.10f rad, theta1c %.2e, theta1s %.2e; equilibrium at that "
              "collective: thrust %.10g N\n",
              o.theta0, o.theta1c, o.theta1s, statics.equilibrium.thrust);
  EXPECT_NEAR(statics.equilibrium.thrust, thrust, 1e-8 * thrust);
}

namespace {

// The flap multipliers of the reference's RK4 map at its orbit: eigenvalues of the 2 x 2
// Jacobian of one revolution (central differences in (beta, beta_dot)).
Eigen::Vector2cd reference_multipliers(const FlapReference& ref, const FlapOrbit& orbit) {
  const Eigen::Vector2d x0(orbit.beta[0], orbit.beta_dot[0]);
  Eigen::Matrix2d J;
  for (int j = 0; j < 2; ++j) {
    const double h = j == 0 ? 1e-6 : 1e-6 * ref.rotor().omega;
    Eigen::Vector2d a = x0, b = x0;
    a[j] += h;
    b[j] -= h;
    J.col(j) = (ref.revolution(a, orbit.steps) - ref.revolution(b, orbit.steps)) / (2.0 * h);
  }
  return Eigen::EigenSolver<Eigen::Matrix2d>(J).eigenvalues();
}

}  // namespace

// Floquet analysis of the rigid flapping blade. Hover: the characteristic exponents are the
// eigenvalues of the eigen analysis of the same model (time-invariant: the frequency resolved
// by the harmonic content is the eigen frequency, not modulo Omega), within the scheme's
// error at 360 steps (2e-5 of the frequency). Forward flight, mu = 0.3 and 0.5: the
// multipliers' modulus and the damping (Re eta) against the reference's RK4 monodromy.
TEST(Floquet, RigidFlappingBladeMatchesEigenInHoverAndTheReferenceInForwardFlight) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const FlapControls controls{8.0 * kDeg, 0.0, 0.0};
  const double period = 2.0 * M_PI / rotor.omega;
  std::string floquet = periodic_block(rotor.omega);
  floquet.replace(floquet.find("analysis: periodic"), 18, "analysis: floquet");
  {
    const FlapFlight flight = FlapFlight::from_ratios(rotor, 0.0, kLambda);
    const SweepPoint f = run_case(rotor, flight, controls, floquet, "floquet_hover");
    std::ostringstream eigen;
    eigen.precision(17);
    eigen << "analysis: eigen\nomega: " << rotor.omega << "\neigen: {modes: 6}\n";
    const SweepPoint e = run_case(rotor, flight, controls, eigen.str(), "floquet_hover_eigen");
    ASSERT_EQ(f.modes.size(), 3u);  // one of each conjugate pair, three blades
    ASSERT_GE(e.modes.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      std::printf("hover mode %zu: Floquet %.8f %+.8fi, eigen %.8f %+.8fi 1/s\n", i,
                  f.modes[i].real, f.modes[i].imag, e.modes[i].real, e.modes[i].imag);
      EXPECT_NEAR(f.modes[i].imag, e.modes[i].imag, 2e-4 * e.modes[i].frequency);
      EXPECT_NEAR(f.modes[i].real, e.modes[i].real, 2e-4 * e.modes[i].frequency);
    }
  }
  for (const double mu : {0.3, 0.5}) {
    const FlapFlight flight = FlapFlight::from_ratios(rotor, mu, kLambda);
    const FlapReference ref(rotor, flight, controls);
    const FlapOrbit exact = flap_orbit(ref);
    const Eigen::Vector2cd z = reference_multipliers(ref, exact);
    const SweepPoint f = run_case(rotor, flight, controls, floquet,
                                  "floquet_mu" + std::to_string(static_cast<int>(10 * mu)));
    ASSERT_EQ(f.modes.size(), 3u) << "mu " << mu;
    const double ref_real = std::log(std::abs(z[0])) / period;
    for (const Mode& m : f.modes) {
      std::printf("mu %.1f: Floquet Re eta %.8f, Im %.6f 1/s; reference |z| %.8f %.8f, Re eta "
                  "%.8f\n",
                  mu, m.real, m.imag, std::abs(z[0]), std::abs(z[1]), ref_real);
      EXPECT_NEAR(m.real, ref_real, 2e-4 * rotor.omega) << "mu " << mu;
      // The frequency agrees with the reference's arg(z) / T modulo Omega (either member of
      // the pair).
      const double ref_imag = std::arg(z[0]) / period;
      const double off = std::min(std::abs(std::remainder(m.imag - ref_imag, rotor.omega)),
                                  std::abs(std::remainder(m.imag + ref_imag, rotor.omega)));
      EXPECT_LE(off, 2e-4 * rotor.omega) << "mu " << mu;
    }
    EXPECT_NEAR(std::abs(z[0]), std::abs(z[1]), 1e-9);  // a complex pair
  }
}

// Flap instability at high advance ratio (the reverse-flow region covers most of the
// retreating side): at theta0 = 0 and mu = 1.3 the flap root of each blade has split into
// two real multipliers below -1 and above it (locked to 1/2 rev), one of them unstable.
// Both against the reference's RK4 monodromy (damping within 2e-4 Omega), and the sweep's
// verdict: unstable.
TEST(Floquet, FlapInstabilityAtHighAdvanceRatioMatchesTheReference) {
  const FlapRotor rotor = lock8_rotor(product_table());
  const FlapControls controls{0.0, 0.0, 0.0};
  const double period = 2.0 * M_PI / rotor.omega, mu = 1.3;
  const FlapFlight flight = FlapFlight::from_ratios(rotor, mu, kLambda);
  const FlapReference ref(rotor, flight, controls);
  const FlapOrbit exact = flap_orbit(ref);
  const Eigen::Vector2cd z = reference_multipliers(ref, exact);
  std::string floquet = periodic_block(rotor.omega);
  floquet.replace(floquet.find("analysis: periodic"), 18, "analysis: floquet");
  const SweepPoint f = run_case(rotor, flight, controls, floquet, "floquet_mu13");
  std::printf("mu 1.3: reference multipliers %.6f%+.6fi, %.6f%+.6fi\n", z[0].real(), z[0].imag(),
              z[1].real(), z[1].imag());
  ASSERT_EQ(f.modes.size(), 6u);  // two real multipliers per blade
  for (const Mode& m : f.modes) {
    const double ref0 = std::log(std::abs(z[0])) / period, ref1 = std::log(std::abs(z[1])) / period;
    std::printf("  Floquet Re eta %.6f, frequency %.6f rad/s; reference Re eta %.6f, %.6f\n",
                m.real, m.imag, ref0, ref1);
    EXPECT_LE(std::min(std::abs(m.real - ref0), std::abs(m.real - ref1)), 2e-4 * rotor.omega);
    EXPECT_NEAR(m.imag, 0.5 * rotor.omega, 1e-9 * rotor.omega);  // negative real multipliers
  }
  for (int i = 0; i < 2; ++i) {  // real and negative: locked to 1/2 rev
    EXPECT_LT(z[i].real(), 0.0);
    EXPECT_EQ(z[i].imag(), 0.0);
  }
  EXPECT_GT(std::max(std::abs(z[0]), std::abs(z[1])), 1.0);  // unstable
  EXPECT_TRUE(unstable(f.modes));
}

namespace {

// A 4-blade ground-resonance rotor (rigid lag-hinged blades on a hub on springs) at
// 20 rad/s, in the unstable range, as a case text with `analysis` and `extra` given.
std::string ground_resonance_case(const std::string& analysis, const std::string& hub,
                                  const std::string& extra) {
  return "analysis: " + analysis +
         "\nomega: 20.0\n" + extra +
         "rotor:\n  blades: 4\n"
         "  rigid_blade: {hinge: lag, hinge_offset: 0.3, length: 5.0, mass: 50.0, damper: 1000.0}\n"
         "  hub: " + hub + "\n";
}

std::vector<Mode> run_text(const std::string& text, const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("colibri_floquet_" + name + ".yaml")).string();
  {
    std::ofstream out(path);
    out << text;
  }
  const CaseSpec spec = read_case(path);
  const Results r = run_sweep(spec, case_analysis(spec), nullptr);
  return r.points.at(0).modes;
}

}  // namespace

// Floquet analysis of systems the eigen analysis also solves, with hub dofs and lag
// dampers: (1) isotropic hub, blade 2's damper failed (dissimilar blades, time-invariant in
// the rotating frame): every exponent equals the eigenvalue of the rotating-frame eigen
// analysis, frequencies included; (2) anisotropic hub (written in the fixed frame),
// identical blades: the decay rates equal those of the multiblade eigen analysis (a decay
// rate does not depend on the frame; frequencies do). Within the scheme's error at 360
// steps per revolution, 2e-4 of the frequency. Ground resonance is unstable at this speed
// in both: the verdicts agree.
TEST(Floquet, GroundResonanceMatchesTheEigenAnalysis) {
  const std::string iso = "{mass: 1800.0, stiffness: 3.2e5, damping: 2530.0}";
  const std::string failed = "  blade_changes:\n    - {blade: 2, damper: 0.0}\n";
  const std::string periodic = "periodic: {steps_per_revolution: 360}\n";
  const std::vector<Mode> f1 =
      run_text(ground_resonance_case("floquet", iso, periodic) + failed, "failed");
  const std::vector<Mode> e1 =
      run_text(ground_resonance_case("eigen", iso, "eigen: {modes: 12}\n") + failed, "failed_e");
  ASSERT_EQ(f1.size(), 6u);
  ASSERT_EQ(e1.size(), f1.size());
  for (size_t i = 0; i < f1.size(); ++i) {
    std::printf("damper failed, mode %zu: Floquet %.6f %+.6fi, eigen %.6f %+.6fi\n", i,
                f1[i].real, f1[i].imag, e1[i].real, e1[i].imag);
    EXPECT_NEAR(f1[i].real, e1[i].real, 2e-4 * e1[i].frequency);
    EXPECT_NEAR(f1[i].imag, e1[i].imag, 2e-4 * e1[i].frequency);
  }
  EXPECT_TRUE(unstable(f1));
  EXPECT_TRUE(unstable(e1));

  const std::string aniso = "{mass: [1800.0, 2600.0], stiffness: [3.2e5, 4.0e5], damping: "
                            "[2530.0, 2530.0]}";
  const std::vector<Mode> f2 = run_text(ground_resonance_case("floquet", aniso, periodic), "aniso");
  const std::vector<Mode> e2 = run_text(
      ground_resonance_case("eigen", aniso, "eigen: {modes: 12, frame: multiblade}\n"), "aniso_e");
  ASSERT_EQ(f2.size(), 6u);
  ASSERT_EQ(e2.size(), f2.size());
  std::vector<double> rf, re;
  for (size_t i = 0; i < f2.size(); ++i) {
    rf.push_back(f2[i].real);
    re.push_back(e2[i].real);
  }
  std::sort(rf.begin(), rf.end());
  std::sort(re.begin(), re.end());
  for (size_t i = 0; i < rf.size(); ++i) {
    std::printf("anisotropic hub: decay rate %zu Floquet %.6f, multiblade eigen %.6f 1/s\n", i,
                rf[i], re[i]);
    EXPECT_NEAR(rf[i], re[i], 2e-4 * 20.0);
  }
  EXPECT_EQ(unstable(f2), unstable(e2));
}

// Two routes, one answer, on elastic blades (node positions and orientations in the
// unknowns): the shooting orbit of cases/articulated_rotor_cyclic_periodic.yaml against a
// time march of the same rotor from its equilibrium with the same step (T/120) and rho_inf,
// compared over the 40th revolution: blade 1's tip elevation within 1e-4 of the flap
// amplitude (measured 5.4e-5: the march's slowest transient still decays, by 2 every 19
// revolutions, so the march needs over 100 more revolutions to reach the orbit's 1e-9;
// the orbit took 8).
TEST(PeriodicOrbit, ElasticBladesUnderCyclicEqualALongMarch) {
  const CaseSpec periodic = read_case("cases/articulated_rotor_cyclic_periodic.yaml");
  const Results r = run_sweep(periodic, case_analysis(periodic), nullptr);
  ASSERT_EQ(r.points.size(), 1u);
  const OrbitRecord& o = r.points[0].orbit;
  const int N = o.steps_per_revolution, revolutions = 40;
  std::string message;
  const std::vector<double> elevation = march_tip_elevation(periodic, N, revolutions, message);
  ASSERT_FALSE(elevation.empty()) << message;
  ASSERT_EQ(static_cast<int>(elevation.size()), revolutions * N + 1);
  const double amplitude = o.flap.col(0).cwiseAbs().maxCoeff();
  double error = 0.0;
  for (int k = 0; k <= N; ++k)
    error = std::max(error, std::abs(elevation[static_cast<size_t>((revolutions - 1) * N + k)] -
                                     o.flap(k, 0)));
  std::printf("elastic orbit: %d shooting iterations, %d revolutions; march over revolution "
              "%d: %.3e of the flap amplitude %.5f rad\n",
              o.iterations, o.revolutions, revolutions, error / amplitude, amplitude);
  EXPECT_LE(error, 1e-4 * amplitude);
  EXPECT_LE(o.residual, 1e-9);
}

// The shooting's two Newton corrections, one orbit: GMRES on Phi - I with the stored step
// transitions (periodic.jacobian: krylov) against the dense Phi - I factored, on the elastic
// articulated rotor under cyclic. The orbits agree to the periodicity tolerance (both are
// fixed points of the same map; the tolerance 1e-9 is on the scaled state, and blade 1's
// tip elevation differs by less than 1e-8 of its amplitude).
TEST(PeriodicOrbit, KrylovAndDenseCorrectionsReachTheSameOrbit) {
  CaseSpec spec = read_case("cases/articulated_rotor_cyclic_periodic.yaml");
  spec.periodic.jacobian = "dense";
  const Results dense = run_sweep(spec, case_analysis(spec), nullptr);
  spec.periodic.jacobian = "krylov";
  const Results krylov = run_sweep(spec, case_analysis(spec), nullptr);
  ASSERT_EQ(dense.points.size(), 1u);
  ASSERT_EQ(krylov.points.size(), 1u);
  const OrbitRecord& d = dense.points[0].orbit;
  const OrbitRecord& k = krylov.points[0].orbit;
  EXPECT_EQ(d.krylov_iterations, 0);
  EXPECT_GT(k.krylov_iterations, 0);
  EXPECT_LE(d.residual, 1e-9);
  EXPECT_LE(k.residual, 1e-9);
  ASSERT_EQ(d.flap.rows(), k.flap.rows());
  const double amplitude = d.flap.col(0).cwiseAbs().maxCoeff();
  const double difference = (d.flap - k.flap).cwiseAbs().maxCoeff();
  std::printf("dense: %d shooting iterations; krylov: %d, %d GMRES iterations; tip elevation "
              "difference %.2e of the amplitude\n",
              d.iterations, k.iterations, k.krylov_iterations, difference / amplitude);
  EXPECT_LE(difference, 1e-8 * amplitude);
  EXPECT_NEAR(k.thrust, d.thrust, 1e-8 * d.thrust);
}

// Liouville's check reported with every dense Floquet point of second-order coordinates:
// ln of the product of the physical multipliers against the integral of tr A along the
// orbit (analysis/liouville.hpp; the formula verified in tests/verification_liouville.cpp).
// On cases/rigid_flap_floquet_sweep.yaml at mu = 0.3 (3 rigid flapping blades): the two
// differ by the scheme's O(h^2) error, so the difference falls by 3.5 to 4.5 from 180 to 360
// steps per revolution and is below 2e-4 of the integral at 180 (measured 1.5e-4, ratio
// 4.00).
TEST(Floquet, ReportsLiouvillesCheckAtSecondOrder) {
  CaseSpec spec = read_case("cases/rigid_flap_floquet_sweep.yaml");
  spec.analysis = "floquet";
  spec.aero.forward_velocity = 0.3 * spec.omega * tip_radius(spec.rotor) / std::cos(spec.aero.shaft_tilt);
  double difference[2] = {0.0, 0.0};
  int level = 0;
  for (int steps : {180, 360}) {
    spec.periodic.steps_per_revolution = steps;
    const Results r = run_sweep(spec, case_analysis(spec), nullptr);
    ASSERT_EQ(r.points.size(), 1u);
    const FloquetRecord& f = r.points[0].floquet;
    ASSERT_TRUE(f.liouville);
    std::printf("%d steps: ln det %.9f, integral of tr A %.9f\n", steps, f.log_det,
                f.trace_integral);
    EXPECT_LT(f.trace_integral, 0.0);
    difference[level++] = std::abs(f.log_det - f.trace_integral) / std::abs(f.trace_integral);
  }
  std::printf("relative difference %.3e at 180, %.3e at 360 (ratio %.2f)\n", difference[0],
              difference[1], difference[0] / difference[1]);
  EXPECT_LE(difference[0], 2e-4);
  EXPECT_GE(difference[0] / difference[1], 3.5);
  EXPECT_LE(difference[0] / difference[1], 4.5);
}

// Blade 1's sectional airloads (OrbitRecord::airload_m2cn) on the elastic hingeless rotor of
// cases/forward_flight_periodic.yaml in hover (no forward speed, shaft upright): the same at
// every azimuth (within 1e-9 of their largest value: the orbit is the axisymmetric
// equilibrium), and their normal force, integrated over radius by the trapezoidal rule over
// the stations, (1/2) rho a^2 c M^2 c_n dr, equals the blade's share of the thrust within
// 2 % (the normal force leans from the thrust by the difference of the pitch and inflow
// angles, and by the drag's part: measured 0.13 % here; the trapezoid over 48 stations misses the
// ends' 0.05 m).
TEST(PeriodicOrbit, SectionalAirloadsInHoverAreAxisymmetricAndCarryTheThrust) {
  CaseSpec spec = read_case("cases/forward_flight_periodic.yaml");
  spec.aero.forward_velocity = 0.0;
  spec.aero.shaft_tilt = 0.0;
  const Results r = run_sweep(spec, case_analysis(spec), nullptr);
  ASSERT_EQ(r.points.size(), 1u);
  const OrbitRecord& o = r.points[0].orbit;
  ASSERT_GT(o.airload_radius.size(), 10);
  ASSERT_EQ(o.airload_m2cn.rows(), o.azimuth.size());
  const double largest = o.airload_m2cn.cwiseAbs().maxCoeff();
  double spread = 0.0;
  for (Eigen::Index k = 1; k < o.airload_m2cn.rows(); ++k)
    spread = std::max(spread, (o.airload_m2cn.row(k) - o.airload_m2cn.row(0)).cwiseAbs().maxCoeff());
  const double rho = 1.225, a = 340.294, chord = 0.6;  // ISA sea level; the case's chord
  double normal = 0.0;
  for (Eigen::Index i = 1; i < o.airload_radius.size(); ++i)
    normal += 0.5 * (o.airload_m2cn(0, i) + o.airload_m2cn(0, i - 1)) *
              (o.airload_radius[i] - o.airload_radius[i - 1]);
  normal *= 0.5 * rho * a * a * chord;
  const double share = o.thrust / 4.0;
  std::printf("hover airloads: spread over azimuth %.2e of the largest M^2 c_n %.4f; normal "
              "force %.1f N against a quarter of the thrust %.1f N (%.2e)\n",
              spread / largest, largest, normal, share, normal / share - 1.0);
  EXPECT_LE(spread, 1e-9 * largest);
  EXPECT_NEAR(normal, share, 0.02 * share);
}
