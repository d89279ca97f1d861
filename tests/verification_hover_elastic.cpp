// Hover of the 4-blade elastic rotor of the aerodynamics issue (cases/hover_elastic_rotor
// *.yaml: 10 m blades, m = 10 kg/m, EI_flap = 1e5, EI_lag = 4e6, GJ = 1e5 N m^2, chord
// 0.6 m, cut-out 2 m, NACA 0012, collective 8 deg, 12 rad/s, sea level). Two routes, one
// answer:
//  - the equilibrium by Newton in the rotating frame and the eigen analysis about it say
//    the rotor is stable; the time march of the same rotor from rest settles to the same
//    thrust within 0.2 %;
//  - the softer blade (EI_lag = 9e5, GJ = 1e4 N m^2) is flap-lag unstable by the eigen
//    analysis, and a small disturbance of the equilibrium grows in the time march at the
//    rate of the least stable eigenvalue within 5 %.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/run_case.hpp"
#include "analysis/time_march.hpp"
#include "io/case_reader.hpp"
#include "rotor/rotor_model.hpp"

using namespace colibri;

namespace {

const Mode& least_stable(const std::vector<Mode>& modes) {
  size_t k = 0;
  for (size_t i = 0; i < modes.size(); ++i)
    if (modes[i].real > modes[k].real) k = i;
  return modes[k];
}

TEST(HoverElastic, NewtonAndMarchAgreeOnThrustAndTheRotorIsStable) {
  const CaseSpec spec = read_case("cases/hover_elastic_rotor.yaml");
  const Results r = run_case(spec, nullptr);
  ASSERT_EQ(r.points.size(), 1u);
  const SweepPoint& p = r.points[0];
  ASSERT_TRUE(p.equilibrium.converged);
  ASSERT_TRUE(p.equilibrium.aero);
  EXPECT_GT(p.equilibrium.thrust, 1e4);
  EXPECT_GT(p.equilibrium.figure_of_merit, 0.5);
  EXPECT_LT(p.equilibrium.figure_of_merit, 0.9);
  ASSERT_GE(p.modes.size(), 8u);
  EXPECT_LT(least_stable(p.modes).real, 0.0) << "the stiff rotor is stable";
  // Blade deflections and coning are reported: the tip cones up under thrust, and the
  // coning is the angle of the deformed tip over the root in the blade frame.
  const Eigen::Vector3d& tip = p.equilibrium.tip_deflection;
  EXPECT_GT(tip.z(), 0.5);
  EXPECT_NEAR(p.equilibrium.coning, std::atan2(tip.z(), 10.0 + tip.x()), 1e-12);

  const CaseSpec march = read_case("cases/hover_elastic_rotor_march.yaml");
  const MarchSummary m = run_march(march, nullptr, nullptr);
  ASSERT_TRUE(m.completed) << m.message;
  EXPECT_NEAR(m.last.thrust / p.equilibrium.thrust, 1.0, 2e-3);
  EXPECT_NEAR(m.last.power / p.equilibrium.power, 1.0, 2e-3);
  EXPECT_NEAR(m.last.inflow / p.equilibrium.inflow, 1.0, 2e-3);
}

TEST(HoverElastic, CollectiveSweepGivesTheSameEquilibriaAndMonotoneThrust) {
  const CaseSpec sweep = read_case("cases/hover_collective_sweep.yaml");
  const Results r = run_case(sweep, nullptr);
  ASSERT_EQ(r.points.size(), 6u);
  for (size_t i = 1; i < r.points.size(); ++i) {
    EXPECT_GT(r.points[i].equilibrium.thrust, r.points[i - 1].equilibrium.thrust);
    EXPECT_GT(r.points[i].equilibrium.power, r.points[i - 1].equilibrium.power);
  }
  // The 8 deg point is the hover case's equilibrium.
  const Results one = run_case(read_case("cases/hover_elastic_rotor.yaml"), nullptr);
  EXPECT_NEAR(r.points[3].collective, 8.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(r.points[3].equilibrium.thrust / one.points[0].equilibrium.thrust, 1.0, 1e-9);
}

// cases/hover_climb_sweep.yaml: the numbers its header states (within 0.5 %), on one model;
// its hover point is the hover case's equilibrium.
TEST(HoverElastic, ClimbSweepCaseGivesItsStatedNumbers) {
  const CaseSpec spec = read_case("cases/hover_climb_sweep.yaml");
  const int before = rotor_model_builds();
  const Results r = run_case(spec, nullptr);
  EXPECT_EQ(rotor_model_builds() - before, 1);
  ASSERT_EQ(r.points.size(), 5u);
  const double thrust[5] = {30.3e3, 0.0, 22.5e3, 0.0, 12.0e3};
  const double power[5] = {243e3, 0.0, 0.0, 0.0, 169e3};
  for (size_t i = 0; i < 5; ++i) {
    const Equilibrium& eq = r.points[i].equilibrium;
    if (thrust[i] > 0.0) {
      EXPECT_NEAR(eq.thrust / thrust[i], 1.0, 5e-3) << "point " << i;
    }
    if (power[i] > 0.0) {
      EXPECT_NEAR(eq.power / power[i], 1.0, 5e-3) << "point " << i;
    }
    for (const Mode& m : r.points[i].modes) EXPECT_GT(m.damping_ratio, 0.0) << "point " << i;
    if (i > 0) {
      EXPECT_LT(eq.thrust, r.points[i - 1].equilibrium.thrust);
    }
  }
  EXPECT_NEAR(r.points[4].parameter * r.points[4].equilibrium.thrust / 96e3, 1.0, 5e-3);
  const Results hover = run_case(read_case("cases/hover_elastic_rotor.yaml"), nullptr);
  EXPECT_NEAR(r.points[0].equilibrium.thrust / hover.points[0].equilibrium.thrust, 1.0, 1e-9);
}

CaseSpec soft_blade(CaseSpec spec) {
  for (SectionSpec& s : spec.rotor.blade.sections) {
    const double scale_lag = 9e5 / 4e6, scale_torsion = 1e4 / 1e5;
    s.stiffness(5, 5) *= scale_lag;  // EI_lag about axis 3
    s.stiffness(3, 3) *= scale_torsion;
  }
  return spec;
}

TEST(HoverElastic, SoftBladeGrowsAtTheRateOfTheLeastStableMode) {
  const CaseSpec spec = soft_blade(read_case("cases/hover_elastic_rotor.yaml"));
  const Results r = run_case(spec, nullptr);
  ASSERT_TRUE(r.points[0].equilibrium.converged);
  const Mode& unstable = least_stable(r.points[0].modes);
  ASSERT_GT(unstable.real, 0.05) << "flap-lag instability of the soft blade";
  // The verdict: its Re s is resolved, far beyond its discretization bound (the
  // finite-volume beam's spurious share of it, times 3; measured 1.47e-3 1/s, 0.6 %).
  EXPECT_TRUE(colibri::unstable(r.points[0].modes));
  EXPECT_LT(discretization_bound(unstable), 1e-2 * unstable.real);
  std::printf("soft blade: Re s %.4f 1/s, discretization bound %.2e 1/s\n", unstable.real,
              discretization_bound(unstable));

  // March from the equilibrium, disturbed by a short lag force pulse at every blade tip
  // (the same on all: the collective mode), and fit the growth of the lag response.
  CaseSpec march = soft_blade(read_case("cases/hover_elastic_rotor_march.yaml"));
  march.march.start = "equilibrium";
  march.march.t_end = 8.0;
  march.march.dt = 0.005;
  march.march.output_every = 1;
  LoadSpec pulse;
  pulse.r = march.rotor.blade.length;
  pulse.force = Vec3(0.0, 50.0, 0.0);
  pulse.history.type = "pulse";
  pulse.history.t_on = 0.01;  // after the start: the initial equilibrium is without it
  pulse.history.t_off = 0.03;
  march.loads.push_back(pulse);
  std::vector<double> t, lag;
  const MarchSummary m = run_march(march, nullptr, [&](const TimeRecord& rec, int, int) {
    t.push_back(rec.time);
    lag.push_back(rec.tip_deflection(0, 1));
  });
  ASSERT_TRUE(m.completed) << m.message;
  // Peaks of |lag - lag(0)| over the last half (the flap-dominated modes have died out
  // there): log-linear fit of the envelope.
  std::vector<double> pt, pa;
  for (size_t i = lag.size() / 2; i + 1 < lag.size(); ++i) {
    const double a = std::abs(lag[i] - lag[0]), b = std::abs(lag[i - 1] - lag[0]),
                 c = std::abs(lag[i + 1] - lag[0]);
    if (a > b && a >= c) {
      pt.push_back(t[i]);
      pa.push_back(std::log(a));
    }
  }
  ASSERT_GE(pt.size(), 6u);
  double st = 0, sa = 0, stt = 0, sta = 0;
  const double n = static_cast<double>(pt.size());
  for (size_t i = 0; i < pt.size(); ++i) {
    st += pt[i];
    sa += pa[i];
    stt += pt[i] * pt[i];
    sta += pt[i] * pa[i];
  }
  const double rate = (n * sta - st * sa) / (n * stt - st * st);
  std::printf("least stable eigenvalue %.6f +- %.6f i 1/s, march growth rate %.6f 1/s\n",
              unstable.real, unstable.imag, rate);
  EXPECT_NEAR(rate / unstable.real, 1.0, 0.05);
}

}  // namespace
