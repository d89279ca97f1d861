// The stability verdict of a set of modes (analysis/results.hpp: unstable): rounding-level
// real parts are neutral, so are real parts within their discretization bound (3 times the
// mesh's spurious part), and with eigen.neutral_damping_ratio so are damping ratios within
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

TEST(StabilityVerdict, DiscretizationBound) {
  // A mode growing at 2.8e-6 1/s (damping ratio -1.9e-8 at 149 rad/s: above rounding,
  // 1.5e-6 here) whose spurious part, the mesh's, is 2.7e-6: within 3 times it, neutral.
  Mode spurious = mode(2.8e-6, 149.0);
  spurious.spurious_real = 2.7e-6;
  EXPECT_DOUBLE_EQ(discretization_bound(spurious), 3.0 * 2.7e-6);
  EXPECT_TRUE(unstable({mode(2.8e-6, 149.0)}));
  EXPECT_FALSE(unstable({spurious}));
  // The bound is on |spurious_real|: a spurious part of either sign.
  spurious.spurious_real = -2.7e-6;
  EXPECT_FALSE(unstable({spurious}));
  // Growth beyond the bound (a third of it spurious) is resolved: unstable, and named.
  Mode resolved = mode(2.8e-6, 149.0);
  resolved.spurious_real = 0.9e-6;
  const std::vector<Mode> both = {spurious, resolved};
  const Mode* least = nullptr;
  EXPECT_TRUE(unstable(both, &least));
  EXPECT_EQ(least, &both[1]);
  // The user's band still applies on top.
  EXPECT_FALSE(unstable(both, nullptr, 1e-7));
}
