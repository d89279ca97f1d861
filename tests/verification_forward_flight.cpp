// Forward flight of the 4-blade elastic hingeless rotor (issue 13): the periodic orbit of
// cases/forward_flight_periodic.yaml (mu = 0.2, no trim, pitch-rate terms on) by Newton
// shooting, against the other route to the same answer, a long time march of the same
// rotor from its equilibrium frozen at azimuth 0 with the same step (T/120) and rho_inf.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/analysis_registry.hpp"
#include "analysis/sweep.hpp"
#include "analysis/time_march.hpp"
#include "io/case_reader.hpp"
#include "orbit_march.hpp"

using namespace colibri;
using namespace colibri::test;

namespace {
constexpr double kDeg = M_PI / 180.0;
}

// Over the last of `revolutions` the march's tip elevation of blade 1 equals the orbit's
// within 1e-6 of the flap amplitude: the orbit's multipliers are at most 0.8 in magnitude,
// so the march's transient (about 0.1 of the amplitude at the start) is below 1e-7 of it
// after 60 revolutions. The header numbers of the case are asserted to their printed
// digits.
TEST(ForwardFlight, ElasticRotorOrbitEqualsALongMarch) {
  const CaseSpec periodic = read_case("cases/forward_flight_periodic.yaml");
  const Results r = run_sweep(periodic, case_analysis(periodic), nullptr);
  ASSERT_EQ(r.points.size(), 1u);
  const OrbitRecord& o = r.points[0].orbit;
  ASSERT_TRUE(o.present);
  EXPECT_LE(o.residual, 1e-9);
  EXPECT_NEAR(o.advance_ratio, 0.2, 1e-3);
  EXPECT_NEAR(o.thrust, 44.2e3, 0.05e3);
  EXPECT_NEAR(o.flap0 / kDeg, 9.97, 0.005);
  EXPECT_NEAR(o.flap1c / kDeg, -2.90, 0.005);
  EXPECT_NEAR(o.flap1s / kDeg, -2.54, 0.005);
  EXPECT_LE(o.iterations, 8);

  // Hub loads in the fixed frame. Over a period the rotor's momentum returns, so the mean
  // load on the hub is the mean aerodynamic load: its thrust component equals the mean
  // thrust of the strips (to the periodicity residual). Identical blades pass only
  // multiples of 4/rev to the fixed frame: the 1/rev to 3/rev harmonics vanish.
  ASSERT_EQ(o.hub_loads.rows(), o.steps_per_revolution + 1);
  EXPECT_NEAR(o.hub_mean[2], o.thrust, 1e-6 * o.thrust);
  EXPECT_LE(o.hub_other_harmonics, 1e-6 * o.thrust);
  EXPECT_GT(o.hub_nrev[2], 1e-3 * o.thrust);  // the 4/rev thrust is there (0.6 %)
  EXPECT_NEAR(o.ch, 5.19e-4, 0.005e-4);  // the case header's numbers
  EXPECT_NEAR(o.hub_nrev[2], 265.0, 0.5);
  // The mean shaft moment is the rotor torque: minus the mean power over Omega.
  EXPECT_NEAR(-o.hub_mean[5] * periodic.omega, o.power, 1e-6 * o.power);
  std::printf("hub: mean force %.6g %.6g %.6g N (strips' mean thrust %.6g N), 4/rev thrust "
              "amplitude %.4g N, other harmonics at most %.2e N; CH %.4g CY %.4g\n",
              o.hub_mean[0], o.hub_mean[1], o.hub_mean[2], o.thrust, o.hub_nrev[2],
              o.hub_other_harmonics, o.ch, o.cy);

  const int N = o.steps_per_revolution, revolutions = 60;
  std::string message;
  const std::vector<double> elevation = march_tip_elevation(periodic, N, revolutions, message);
  ASSERT_FALSE(elevation.empty()) << message;
  ASSERT_EQ(static_cast<int>(elevation.size()), revolutions * N + 1);
  // Amplitude: half the peak-to-peak tip elevation over the orbit.
  const double amplitude = 0.5 * (o.flap.col(0).maxCoeff() - o.flap.col(0).minCoeff());
  for (int rev : {20, 40, revolutions}) {
    double error = 0.0;
    for (int k = 0; k <= N; ++k)
      error = std::max(error, std::abs(elevation[static_cast<size_t>((rev - 1) * N + k)] -
                                       o.flap(k, 0)));
    std::printf("elastic rotor, mu = 0.2: orbit in %d shooting iterations, %d revolutions "
                "(%d with transitions); march over revolution %d: %.3e of the flap "
                "amplitude %.5f rad\n",
                o.iterations, o.revolutions, o.transition_revolutions, rev, error / amplitude,
                amplitude);
    if (rev == revolutions) {
      EXPECT_LE(error, 1e-6 * amplitude);
    }
  }
}

// Floquet analysis of elastic blades, the two methods on one orbit: the monodromy formed
// densely and all its eigenvalues, against Krylov-Schur on the stored step transitions, on
// the elastic articulated rotor under cyclic (periodic coefficients; 3 blades of 2
// elements). The 6 least-damped resolved modes agree: the multipliers z = exp(eta T) within
// 1e-8 (Re eta and the resolved frequency within 1e-8 / T), and both set apart the same
// unresolved modes.
TEST(Floquet, KrylovSchurAndTheDenseMonodromyAgreeOnElasticBlades) {
  CaseSpec spec = read_case("cases/articulated_rotor_cyclic_periodic.yaml");
  spec.analysis = "floquet";
  spec.floquet.modes = 6;
  spec.floquet.method = "dense";
  const Results dense = run_sweep(spec, case_analysis(spec), nullptr);
  spec.floquet.method = "krylov";
  const Results krylov = run_sweep(spec, case_analysis(spec), nullptr);
  ASSERT_EQ(dense.points.size(), 1u);
  ASSERT_EQ(krylov.points.size(), 1u);
  const SweepPoint& d = dense.points[0];
  const SweepPoint& k = krylov.points[0];
  EXPECT_EQ(d.floquet.method, "dense");
  EXPECT_EQ(k.floquet.method, "krylov");
  EXPECT_GT(k.floquet.applications, 0);
  ASSERT_EQ(d.modes.size(), 6u);
  ASSERT_EQ(k.modes.size(), 6u);
  const double T = 2.0 * M_PI / spec.omega;
  for (size_t i = 0; i < d.modes.size(); ++i) {
    std::printf("mode %zu: dense Re %.10f freq %.10f; krylov Re %.10f freq %.10f\n", i,
                d.modes[i].real, d.modes[i].imag, k.modes[i].real, k.modes[i].imag);
    EXPECT_NEAR(k.modes[i].real, d.modes[i].real, 1e-8 / T);
    EXPECT_NEAR(k.modes[i].imag, d.modes[i].imag, 1e-8 / T);
  }
  std::printf("Krylov-Schur: %ld applications of the linearized revolution; set apart: dense "
              "%d, krylov %d\n",
              k.floquet.applications, d.floquet.unresolved, k.floquet.unresolved);
}

// The case's header numbers: cases/forward_flight_floquet.yaml, the orbit of
// forward_flight_periodic.yaml and its 4 least-damped modes by Krylov-Schur, the coupled
// flap-lag modes at 1.85-1.87/rev with damping ratios 1.9 % to 3.1 %, the 4 unresolved high
// modes before them set apart.
TEST(Floquet, ElasticRotorInForwardFlightHasItsHeaderModes) {
  const CaseSpec spec = read_case("cases/forward_flight_floquet.yaml");
  const Results r = run_sweep(spec, case_analysis(spec), nullptr);
  ASSERT_EQ(r.points.size(), 1u);
  const SweepPoint& p = r.points[0];
  EXPECT_EQ(p.floquet.method, "krylov");
  EXPECT_EQ(p.floquet.unresolved, 4);
  EXPECT_NEAR(p.floquet.largest_unresolved, 0.79, 0.005);
  EXPECT_FALSE(p.floquet.liouville);  // nodes: tr A is not formed for them
  ASSERT_EQ(p.modes.size(), 4u);
  for (const Mode& m : p.modes) {
    std::printf("mode: %.4f/rev, damping ratio %.4f\n", m.imag / spec.omega, m.damping_ratio);
    EXPECT_GE(m.imag / spec.omega, 1.845);
    EXPECT_LE(m.imag / spec.omega, 1.870);
    EXPECT_GE(m.damping_ratio, 0.0185);
    EXPECT_LE(m.damping_ratio, 0.0315);
  }
  EXPECT_FALSE(unstable(p.modes));
}

// Constant coefficients on elastic blades: in hover the orbit is the equilibrium and the
// Floquet exponents of the integrator's map are the eigenvalues of the linearized rotor up
// to the scheme's own error, second order in the step. The coupled flap-lag group of
// cases/hover_elastic_rotor.yaml (4 modes at 1.87-1.89/rev) by Floquet at 60 and 120 steps
// per revolution against the eigen analysis of the same case: each mode's exponent s (real
// part and frequency) within 1e-3 |s| at 120 steps, and the error falls by 3 to 5 from 60 to
// 120 steps (4 at second order). Found on the way (the case's eigen analysis asks for 12
// modes and does not see it): the torsion group at 14.6/rev grows at 0.096 1/s (damping
// ratio -5.5e-4) in the eigen analysis with 80 modes, and the Floquet analysis at 120 steps
// finds it growing too, at 167 rad/s (the scheme's period error at 8.6 steps per period).
TEST(Floquet, ElasticRotorInHoverEqualsTheEigenAnalysisAtSecondOrder) {
  const CaseSpec eigen = read_case("cases/hover_elastic_rotor.yaml");
  const Results e = run_sweep(eigen, case_analysis(eigen), nullptr);
  ASSERT_EQ(e.points.size(), 1u);
  std::vector<Mode> group;  // the eigen modes of the flap-lag group
  for (const Mode& m : e.points[0].modes)
    if (m.imag > 1.5 * eigen.omega && m.imag < 2.5 * eigen.omega) group.push_back(m);
  ASSERT_EQ(group.size(), 4u);
  double error[2] = {0.0, 0.0};
  int level = 0;
  for (int steps : {60, 120}) {
    CaseSpec spec = eigen;
    spec.analysis = "floquet";
    spec.periodic.steps_per_revolution = steps;
    // At 120 steps the 11/rev lag and the 14.6/rev torsion modes are resolved too and come
    // first (less damped: the torsion group grows, as in the eigen analysis, below).
    spec.floquet.modes = steps == 60 ? 4 : 12;
    const Results f = run_sweep(spec, case_analysis(spec), nullptr);
    ASSERT_EQ(f.points.size(), 1u);
    std::vector<Mode> modes;
    for (const Mode& m : f.points[0].modes)
      if (m.imag > 1.5 * eigen.omega && m.imag < 2.5 * eigen.omega) modes.push_back(m);
    ASSERT_EQ(modes.size(), 4u);
    for (const Mode& m : modes) {
      // The nearest eigen mode of the group.
      const Mode* best = nullptr;
      double distance = 1e300;
      for (const Mode& g : group) {
        const double d = std::hypot(m.real - g.real, m.imag - g.imag);
        if (d < distance) {
          distance = d;
          best = &g;
        }
      }
      const double relative = distance / std::hypot(best->real, best->imag);
      std::printf("%d steps: Floquet %.6f %+.6fi, eigen %.6f %+.6fi: %.2e of |s|\n", steps,
                  m.real, m.imag, best->real, best->imag, relative);
      error[level] = std::max(error[level], relative);
    }
    ++level;
  }
  std::printf("largest error: %.3e at 60 steps, %.3e at 120 (ratio %.2f)\n", error[0], error[1],
              error[0] / error[1]);
  EXPECT_LE(error[1], 1e-3);
  // The scheme's relative period error, (w h)^2 / 12 to leading order (that of the
  // trapezoidal rule, which generalized-alpha's physical roots share), at the group's
  // highest frequency: 8.0e-4 at 120 steps; measured 8.25e-4.
  const double wh = group.back().imag * (2.0 * M_PI / eigen.omega / 120.0);
  EXPECT_NEAR(error[1], wh * wh / 12.0, 0.1 * wh * wh / 12.0);
  EXPECT_GE(error[0] / error[1], 3.0);
  EXPECT_LE(error[0] / error[1], 5.0);
}
