// The stability verdict of a set of modes (analysis/results.hpp: unstable): rounding-level
// real parts are neutral, and with eigen.neutral_damping_ratio so are damping ratios within
// the band; the least stable mode named is the fastest-growing one that counts.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/results.hpp"

using namespace colibri;

namespace {

Mode mode(double real, double imag) {
  Mode m;
  m.real = real;
  m.imag = imag;
  m.frequency = std::hypot(real, imag);
  m.damping_ratio = -real / m.frequency;
  return m;
}

}  // namespace

TEST(StabilityVerdict, RoundingAndTheNeutralBand) {
  // A spurious -3e-7 damping ratio on a 380 rad/s mode: growing without a band, neutral
  // within +-1e-5.
  const std::vector<Mode> spurious = {mode(-0.5, 20.0), mode(380.0 * 3e-7, 380.0)};
  EXPECT_TRUE(unstable(spurious));
  EXPECT_FALSE(unstable(spurious, nullptr, 1e-5));
  // Rounding: a real part below 1e-8 of the largest |s| is neutral either way.
  EXPECT_FALSE(unstable({mode(380.0 * 5e-9, 380.0), mode(-1.0, 10.0)}));
  // A genuinely growing low mode (damping ratio -1e-3, real part 2e-3) beside a spurious
  // one that grows faster (-8e-6 of 380 rad/s: 3.0e-3): the genuine one is named.
  const std::vector<Mode> both = {mode(2.0 * 1e-3, 2.0), mode(380.0 * 8e-6, 380.0)};
  const Mode* least = nullptr;
  EXPECT_TRUE(unstable(both, &least, 1e-5));
  ASSERT_NE(least, nullptr);
  EXPECT_EQ(least, &both[0]);
  // Without growth, the least stable mode is the largest real part.
  const std::vector<Mode> stable = {mode(-0.5, 20.0), mode(-0.1, 30.0)};
  EXPECT_FALSE(unstable(stable, &least));
  EXPECT_EQ(least, &stable[1]);
}
