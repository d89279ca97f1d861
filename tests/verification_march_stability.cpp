// Numerical stability of the time march on hard cases (issue 3):
// - a rotating blade run for 100 revolutions (a) at rho_inf = 1 with dt = 1e-3 s and (b) at
//   the default rho_inf with dt = 1/50 of the first lag period does not diverge (10 m blade,
//   m = 10 kg/m, EI_flap = 1e5, EI_lag = 4e5, GJ = 1e5 N m^2, EA = 1e9 N, Omega = 12 rad/s;
//   a peer code measured here fails on exactly these settings);
// - a stiff blade (EA L^2 / EI = 1e6) stepped at 1/20 of its first flap period, far above
//   the axial period, stays stable and accurate in flap at rho_inf = 0.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/time_march.hpp"
#include "beam_cases.hpp"

using namespace colibri;

namespace {

CaseSpec blade_case(int elements) {
  CaseSpec spec = test::uniform_case(test::ten_metre_blade(elements));
  spec.analysis = "march";
  LoadSpec kick;  // a short tip pulse in flap and lag
  kick.r = 10.0;
  kick.force = Vec3(0.0, 1e2, 2e2);
  kick.history.type = "pulse";
  kick.history.t_on = 0.0;
  kick.history.t_off = 0.05;
  spec.loads.push_back(kick);
  return spec;
}

struct Envelope {
  MarchSummary summary;
  double early = 0.0, late = 0.0;  // max |tip flap| + |tip lag| in the first / last 10 %
  std::vector<double> t, flap;
};

Envelope march(CaseSpec spec) {
  Envelope e;
  const double t_end = spec.march.t_end;
  e.summary = run_march(spec, nullptr, [&e, t_end](const TimeRecord& r, int, int) {
    const double a = std::abs(r.tip_deflection(0, 2)) + std::abs(r.tip_deflection(0, 1));
    if (r.time > 0.05 && r.time < 0.1 * t_end) e.early = std::max(e.early, a);
    if (r.time > 0.9 * t_end) e.late = std::max(e.late, a);
    e.t.push_back(r.time);
    e.flap.push_back(r.tip_deflection(0, 2));
  });
  return e;
}

}  // namespace

TEST(MarchStability, HundredRevolutionsAtRhoOneAndAtDefault) {
  const double omega = 12.0, revolution = 2.0 * M_PI / omega;
  CaseSpec spec = blade_case(10);
  spec.speed.omega = omega;
  spec.march.t_end = 100.0 * revolution;
  // (a) no numerical dissipation, dt = 1 ms.
  spec.march.rho_inf = 1.0;
  spec.march.dt = 1e-3;
  spec.march.output_every = 10;
  const Envelope a = march(spec);
  ASSERT_TRUE(a.summary.completed) << a.summary.message;
  std::printf(
      "rho_inf 1, dt 1 ms: %d steps, tip envelope first 10 revs %.4e m, last 10 revs %.4e m, "
      "%.2f Newton/step\n",
      a.summary.steps, a.early, a.late,
      static_cast<double>(a.summary.newton_iterations) / a.summary.steps);
  EXPECT_GT(a.early, 1e-4);
  EXPECT_LT(a.late, 1.2 * a.early);  // no growth (structurally undamped: about equal)
  // (b) default rho_inf, dt = 1/50 of the first lag period about the equilibrium.
  const test::Solved eq = test::solve(spec, omega, 6);
  double lag1 = 0.0;
  for (const Mode& m : eq.modes)
    if (m.label == "lag") {
      lag1 = m.frequency;
      break;
    }
  ASSERT_GT(lag1, 0.0);
  spec.march.rho_inf = MarchSpec{}.rho_inf;
  spec.march.dt = 2.0 * M_PI / lag1 / 50.0;
  spec.march.output_every = 1;
  const Envelope b = march(spec);
  ASSERT_TRUE(b.summary.completed) << b.summary.message;
  std::printf("rho_inf %.1f, dt %.4f s (lag period / 50): %d steps, envelope %.4e -> %.4e m\n",
              spec.march.rho_inf, spec.march.dt, b.summary.steps, b.early, b.late);
  EXPECT_GT(b.early, 1e-4);
  EXPECT_LT(b.late, 1.2 * b.early);
}

TEST(MarchStability, StiffBladeAtOneTwentiethOfTheFlapPeriod) {
  // EA L^2 / EI_flap = 1e9 * 100 / 1e5 = 1e6; the axial period is about 2e-3 s.
  CaseSpec spec = blade_case(8);
  spec.speed.omega = 0.0;
  // Released from the static deflection under the tip load (on at t = 0 only), so that the
  // coarse and fine steps see the same load history.
  spec.loads[0].history.t_off = 1e-9;
  const test::Solved eq = test::solve(spec, 0.0, 4);
  const double flap1 = eq.modes[0].frequency;  // non-rotating: flap 1 is the lowest
  ASSERT_EQ(eq.modes[0].label, "flap");
  const double period = 2.0 * M_PI / flap1;
  spec.march.t_end = 5.0 * period;
  spec.march.rho_inf = 0.5;
  spec.march.dt = period / 20.0;
  spec.march.output_every = 1;
  spec.march.start = "equilibrium";
  const Envelope coarse = march(spec);
  ASSERT_TRUE(coarse.summary.completed) << coarse.summary.message;
  // Accurate in flap: the period from zero crossings within 2 % of the eigen analysis
  // (the second-order period error at 20 steps per period is about 1 %) and the amplitude
  // of the fifth cycle at least 90 % of the first (little dissipation in the low band).
  std::vector<double> crossings;
  double first_peak = 0.0, last_peak = 0.0;
  for (size_t i = 1; i < coarse.flap.size(); ++i) {
    const double a = coarse.flap[i - 1], b = coarse.flap[i];
    if ((a < 0.0) != (b < 0.0))
      crossings.push_back(coarse.t[i - 1] + (coarse.t[i] - coarse.t[i - 1]) * a / (a - b));
    if (coarse.t[i] < period) first_peak = std::max(first_peak, std::abs(b));
    if (coarse.t[i] > 4.0 * period) last_peak = std::max(last_peak, std::abs(b));
  }
  ASSERT_GE(crossings.size(), 8u);
  const double measured = M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
  std::printf(
      "stiff blade: flap %.5f rad/s (eigen %.5f), dt = period/20 (%.4f s, axial period "
      "%.2e s): amplitude %.4f -> %.4f m\n",
      measured, flap1, spec.march.dt, 4.0 * spec.rotor.blade.length / std::sqrt(1e9 / 10.0),
      first_peak, last_peak);
  EXPECT_LT(coarse.late, 1.2 * coarse.early);  // stable
  EXPECT_NEAR(measured / flap1 - 1.0, 0.0, 0.02);
  EXPECT_GT(last_peak, 0.9 * first_peak);
}
