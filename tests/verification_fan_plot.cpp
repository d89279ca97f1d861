// Uniform rotating cantilever (DESIGN.md validation 1) through the fan-plot case file:
// flap 1-3 against Wright et al. (1982) / Bir (2009) Table 3a
// (tests/data/rotating_beam_uniform_flap_wright1982.csv, 4 significant digits) within
// 0.05 %, lag 1-2 against rotating_beam_uniform_lag_derived.csv (omega_lag^2 =
// omega_flap^2 - lambda^2) within 0.1 %, at 32 elements and lambda = 0..12; the observed
// order of convergence of flap 2 and 3 over 16, 32, 64 elements at least 1.8.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/run_case.hpp"
#include "io/case_reader.hpp"
#include "io/reference_table.hpp"

using namespace colibri;

namespace {

// The computed mode nearest to a reference frequency.
const Mode& nearest(const std::vector<Mode>& modes, double f) {
  size_t best = 0;
  for (size_t i = 0; i < modes.size(); ++i)
    if (std::abs(modes[i].frequency - f) < std::abs(modes[best].frequency - f)) best = i;
  return modes[best];
}

Results run_with_elements(int elements, const std::vector<double>& omegas) {
  CaseSpec spec = read_case("cases/fan_plot_uniform_beam.yaml");
  spec.rotor.blade.elements = elements;
  spec.sweep_omega = omegas;
  spec.output.clear();
  return run_case(spec, nullptr);
}

}  // namespace

TEST(FanPlot, UniformCantileverMatchesPublishedTables) {
  const auto flap = read_reference_table("tests/data/rotating_beam_uniform_flap_wright1982.csv");
  const auto lag = read_reference_table("tests/data/rotating_beam_uniform_lag_derived.csv");
  ASSERT_EQ(flap.size(), 13u);
  ASSERT_EQ(lag.size(), 13u);
  std::vector<double> omegas;
  for (const auto& row : flap) omegas.push_back(row[0]);
  const Results r = run_with_elements(32, omegas);
  ASSERT_EQ(r.points.size(), 13u);
  for (size_t p = 0; p < 13; ++p) {
    const auto& modes = r.points[p].modes;
    ASSERT_TRUE(r.points[p].equilibrium.converged);
    for (int k = 1; k <= 3; ++k) {
      const Mode& m = nearest(modes, flap[p][static_cast<size_t>(k)]);
      EXPECT_NEAR(m.frequency / flap[p][static_cast<size_t>(k)] - 1.0, 0.0, 5e-4)
          << "flap " << k << " at lambda " << omegas[p];
      if (p > 0) {
        EXPECT_EQ(m.label, "flap") << "flap " << k << " at lambda " << omegas[p];
      }
    }
    for (int k = 1; k <= 2; ++k) {
      const Mode& m = nearest(modes, lag[p][static_cast<size_t>(k)]);
      EXPECT_NEAR(m.frequency / lag[p][static_cast<size_t>(k)] - 1.0, 0.0, 1e-3)
          << "lag " << k << " at lambda " << omegas[p];
      if (p > 0) {
        EXPECT_EQ(m.label, "lag") << "lag " << k << " at lambda " << omegas[p];
      }
    }
  }
}

TEST(FanPlot, FlapFrequenciesConvergeAtSecondOrder) {
  const std::vector<double> omegas = {0.0, 12.0};
  const Results r16 = run_with_elements(16, omegas);
  const Results r32 = run_with_elements(32, omegas);
  const Results r64 = run_with_elements(64, omegas);
  const auto flap = read_reference_table("tests/data/rotating_beam_uniform_flap_wright1982.csv");
  for (size_t p = 0; p < omegas.size(); ++p) {
    const size_t row = p == 0 ? 0 : 12;
    for (int k = 2; k <= 3; ++k) {
      const double f_ref = flap[row][static_cast<size_t>(k)];
      const double f16 = nearest(r16.points[p].modes, f_ref).frequency;
      const double f32 = nearest(r32.points[p].modes, f_ref).frequency;
      const double f64 = nearest(r64.points[p].modes, f_ref).frequency;
      const double order = std::log2(std::abs(f16 - f32) / std::abs(f32 - f64));
      EXPECT_GE(order, 1.8) << "flap " << k << " at Omega " << omegas[p] << ": " << f16 << " "
                            << f32 << " " << f64;
    }
  }
}
