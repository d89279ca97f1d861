// Spin-up of a flexible beam (cases/spin_up_simo_vu_quoc.yaml; Kane, Ryan and Banerjee 1987,
// the beam of Simo and Vu-Quoc 1986): the march stays bounded, converges in time step and
// elements, and after the spin-up oscillates about the centrifugally stiffened equilibrium,
// while the model without geometric stiffening (linearized about the stress-free blade at
// the final speed) has a divergent root.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "rotor/operating_point.hpp"
#include "analysis/time_march.hpp"
#include "beam_cases.hpp"
#include "io/case_reader.hpp"

using namespace colibri;

namespace {

struct History {
  std::vector<double> t, lag;
  MarchSummary summary;
};

History march(int elements, double dt) {
  CaseSpec spec = read_case("cases/spin_up_simo_vu_quoc.yaml");
  spec.rotor.blade.elements = elements;
  spec.march.dt = dt;
  spec.march.output_every = 1;
  History h;
  h.summary = run_march(spec, nullptr, [&h](const TimeRecord& r, int, int) {
    h.t.push_back(r.time);
    h.lag.push_back(r.tip_deflection(0, 1));
  });
  return h;
}

double value_at(const History& h, double t) {
  for (size_t i = 1; i < h.t.size(); ++i)
    if (h.t[i] >= t) {
      const double a = (t - h.t[i - 1]) / (h.t[i] - h.t[i - 1]);
      return (1 - a) * h.lag[i - 1] + a * h.lag[i];
    }
  return h.lag.back();
}

}  // namespace

TEST(SpinUp, BoundedConvergedAndStiffened) {
  const History coarse = march(10, 0.01), fine = march(20, 0.005);
  ASSERT_TRUE(coarse.summary.completed) << coarse.summary.message;
  ASSERT_TRUE(fine.summary.completed) << fine.summary.message;
  double peak = 0.0, late_max = 0.0, late_mean = 0.0;
  int late_n = 0;
  for (size_t i = 0; i < fine.t.size(); ++i) {
    peak = std::max(peak, std::abs(fine.lag[i]));
    if (fine.t[i] > 17.0) {
      late_max = std::max(late_max, std::abs(fine.lag[i]));
      late_mean += fine.lag[i];
      ++late_n;
    }
  }
  late_mean /= late_n;
  std::printf("spin-up: peak |tip lag| %.4f m, after spin-up |lag| <= %.4f m, mean %.2e m\n", peak,
              late_max, late_mean);
  EXPECT_LT(peak, 0.1 * 10.0);      // bounded: a tenth of the span
  EXPECT_GT(peak, 1e-3);            // and the spin-up does bend the blade
  EXPECT_LT(late_max, 0.5 * peak);  // oscillates with less than the spin-up deflection
  // About the stiffened equilibrium, whose in-plane deflection is zero at constant speed.
  EXPECT_LT(std::abs(late_mean), 0.2 * late_max + 1e-4);
  // Converged in time step and elements: the two discretizations agree along the history.
  for (double t : {5.0, 10.0, 15.0, 20.0, 25.0})
    EXPECT_NEAR(value_at(coarse, t), value_at(fine, t), 0.02 * peak) << "t = " << t;
}

TEST(SpinUp, WithoutGeometricStiffeningTheBladeDiverges) {
  CaseSpec spec = read_case("cases/spin_up_simo_vu_quoc.yaml");
  const double omega = 6.0;
  // Linearized about the stress-free blade (what a linear-strain model sees): centrifugal
  // softening without the stiffening of the tension, omega_lag^2 ~ omega_0^2 - Omega^2 < 0.
  auto rotor = build_rotor_model(spec);
  Assembler assembler(rotor->model);
  State free_state = operating_state(*rotor, rotor->case_point);
  free_state.frame = hub_motion(*rotor, omega);
  EigenSpec e;
  e.modes = 6;
  const auto soft = eigen_modes(*rotor, free_state, linearize(assembler, free_state), e);
  double max_growth = 0.0;
  for (const Mode& m : soft) max_growth = std::max(max_growth, m.real);
  // The rigid-hub estimate: Omega^2 - omega_0^2 with omega_0 = 3.516 sqrt(EI/(m L^4)).
  const double w0 = 3.5160 * std::sqrt(1.4e4 / (1.2 * 1e4));
  EXPECT_GT(max_growth, 0.5 * std::sqrt(omega * omega - w0 * w0));
  // About the true (tensioned) equilibrium every root is on the imaginary axis.
  const test::Solved stiff = test::solve(spec, omega, 6);
  ASSERT_TRUE(stiff.status.converged);
  for (const Mode& m : stiff.modes) EXPECT_LT(std::abs(m.real), 1e-6 * m.frequency) << m.label;
  std::printf("without stiffening: growth rate %.4f 1/s; stiffened lag 1 at %.4f rad/s\n",
              max_growth, stiff.modes[0].frequency);
}
