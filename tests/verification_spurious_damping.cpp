// The finite-volume beam's spurious damping and the stability verdict that knows it
// (issue 14, item 2; analysis/spurious_damping.hpp, docs/formulation.md "Spurious damping of
// the finite-volume beam"). Conservative blades in vacuum, 20 elements: a straight one (the
// 10 m blade of beam_cases.hpp), a swept tip (cases/swept_tip_fan_plot.yaml), a slender
// extensible one (EA L^2 / EI_lag = 5e3, centre of mass 5 cm ahead of the reference line;
// cases/slender_extensible_blade_fan_plot.yaml) and one with a 20 kg tip weight 5 cm off the
// reference line (cases/tip_mass_fan_plot.yaml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/run_case.hpp"
#include "analysis/spurious_damping.hpp"
#include "beam_cases.hpp"
#include "io/case_reader.hpp"
#include "math/rotation.hpp"
#include "structure/rigid_body.hpp"

using namespace colibri;

namespace {

CaseSpec straight_blade(int elements) {
  CaseSpec spec = test::uniform_case(test::ten_metre_blade(elements));
  spec.analysis = "fan_plot";
  spec.eigen.modes = 10;
  return spec;
}

CaseSpec from_case(const char* path, int elements) {
  CaseSpec spec = read_case(path);
  spec.rotor.blade.elements = elements;
  spec.eigen.neutral_damping_ratio = 0.0;  // the default: the verdict on its own
  spec.output.clear();
  return spec;
}

CaseSpec swept_blade(int elements) { return from_case("cases/swept_tip_fan_plot.yaml", elements); }
CaseSpec slender_extensible_blade(int elements) {
  return from_case("cases/slender_extensible_blade_fan_plot.yaml", elements);
}
CaseSpec tip_mass_blade(int elements) {
  return from_case("cases/tip_mass_fan_plot.yaml", elements);
}

struct Blade {
  const char* name;
  CaseSpec (*make)(int);
};

const Blade kBlades[] = {{"straight", straight_blade},
                         {"swept tip", swept_blade},
                         {"slender extensible", slender_extensible_blade},
                         {"tip mass", tip_mass_blade}};

double largest_frequency(const std::vector<Mode>& modes) {
  double size = 1.0;
  for (const Mode& m : modes) size = std::max(size, m.frequency);
  return size;
}

// The verdict before the discretization bound: growth beyond rounding only.
bool grows_beyond_rounding(const std::vector<Mode>& modes) {
  std::vector<Mode> plain = modes;
  for (Mode& m : plain) m.spurious_real = 0.0;
  return unstable(plain);
}

}  // namespace

TEST(SpuriousDamping, ConnectionTermCancelsTheSkewPartOfAnExactGradient) {
  // A 20 kg body off its node (centrifugal forces and moments: the gradient of the
  // centrifugal potential), turned and spinning at 12 rad/s, not in equilibrium: its
  // stiffness is not symmetric in the left-perturbation coordinates, by exactly the
  // connection term -1/2 [r_phi x], and K_sp is zero to rounding.
  RigidInertia body;
  body.mass = 20.0;
  body.offset = Vec3(0.3, 0.05, -0.02);
  body.inertia = Vec3(0.4, 0.2, 0.3).asDiagonal();
  body.inertia(0, 1) = body.inertia(1, 0) = 0.05;
  const RigidBody element("tip", 0, body);
  State state;
  state.nodes.resize(1);
  state.nodes[0].x = Vec3(5.0, 0.2, 0.1);
  state.nodes[0].R = exp_so3(Vec3(0.3, -0.2, 0.5));
  state.frame.omega = Vec3(0.0, 0.0, 12.0);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(6);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 6);
  Eigen::Ref<Eigen::MatrixXd> J_ref(J);
  element.add(state, r, &J_ref, JacobianCoefficients{1.0, 0.0, 0.0});
  Eigen::MatrixXd A;
  element_spurious_stiffness(element, state, A);
  const double skew = (0.5 * (J - J.transpose())).norm();
  std::printf("rigid body: |J| %.3e, |skew J| %.3e, |K_sp| %.3e\n", J.norm(), skew, A.norm());
  EXPECT_GT(skew, 1e-2 * J.norm());       // the connection term is there ...
  EXPECT_LT(A.norm(), 1e-13 * J.norm());  // ... and it is all of the skew part
}

TEST(SpuriousDamping, ShareEqualsTheRealPartOfConservativeBlades) {
  // In vacuum every Re s of these blades is spurious; the share K_sp makes is all of it. The
  // tolerance: 2 % of Re s (the share's own error: the eigenvector's, O(Re s / Im s); measured
  // below 1 % wherever |Re s| > 1e-7) plus 1e-7 1/s (its rounding, eps |K_sp| / |slope|:
  // measured up to 2.0e-8 on the straight blade, whose Re s are rounding).
  for (const Blade& blade : kBlades) {
    const CaseSpec spec = blade.make(20);
    for (double omega : {12.0, 30.0, 50.0}) {
      const test::Solved s = test::solve(spec, omega, 10, 1.0);
      ASSERT_TRUE(s.status.converged) << blade.name << " at " << omega;
      const double rounding = kNeutralRealPart * largest_frequency(s.modes);
      double worst = 0.0, largest = 0.0;
      for (const Mode& m : s.modes) {
        EXPECT_NEAR(m.spurious_real, m.real, 0.02 * std::abs(m.real) + 1e-7)
            << blade.name << " at " << omega << " rad/s, " << m.label << " " << m.imag;
        worst = std::max(worst, std::abs(m.spurious_real - m.real));
        largest = std::max(largest, std::abs(m.real));
        // So the verdict: within the bound, or rounding.
        EXPECT_TRUE(std::abs(m.real) <= discretization_bound(m) || std::abs(m.real) <= rounding)
            << blade.name << " at " << omega << " rad/s, " << m.label << " " << m.imag;
      }
      std::printf("%-18s %2.0f rad/s: largest |Re s| %.3e, largest |share - Re s| %.3e\n",
                  blade.name, omega, largest, worst);
    }
  }
}

TEST(SpuriousDamping, FallsWithTheElementSizeSquared) {
  // The slender extensible blade at 30 rad/s: the largest spurious real part, and Re s with
  // it, falls by 4 per halving of the elements (second order), 10 -> 20 -> 40.
  double previous = 0.0;
  for (int elements : {10, 20, 40}) {
    const test::Solved s = test::solve(slender_extensible_blade(elements), 30.0, 6, 1.0);
    ASSERT_TRUE(s.status.converged);
    double share = 0.0, real = 0.0;
    for (const Mode& m : s.modes) {
      share = std::max(share, std::abs(m.spurious_real));
      real = std::max(real, std::abs(m.real));
    }
    std::printf("slender extensible, %d elements: largest |share| %.4e, largest |Re s| %.4e\n",
                elements, share, real);
    EXPECT_NEAR(share / real, 1.0, 0.02);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / share, 4.0, 0.4);
    }
    previous = share;
  }
}

TEST(SpuriousDamping, ConservativeBladesInVacuumAreNeverUnstable) {
  // Each blade swept over 0 .. 50 rad/s (11 points) with default settings: no point
  // unstable and no stability boundary. Without the discretization bound (rounding only)
  // the swept tip, the slender extensible blade and the tip weight are reported unstable.
  for (const Blade& blade : kBlades) {
    CaseSpec spec = blade.make(20);
    spec.analysis = "fan_plot";
    spec.sweep_omega.clear();
    for (int i = 0; i <= 10; ++i) spec.sweep_omega.push_back(5.0 * i);
    const Results r = run_case(spec, nullptr);
    ASSERT_EQ(r.points.size(), 11u) << blade.name;
    int before = 0;
    for (const SweepPoint& p : r.points) {
      EXPECT_FALSE(unstable(p.modes)) << blade.name << " at " << p.omega;
      before += grows_beyond_rounding(p.modes) ? 1 : 0;
    }
    EXPECT_TRUE(r.boundaries.empty()) << blade.name;
    std::printf("%-18s: 0 of 11 points unstable, %zu boundaries; %d unstable by rounding alone\n",
                blade.name, r.boundaries.size(), before);
    if (std::string(blade.name) == "straight")
      EXPECT_EQ(before, 0);  // its coupled modes do not reach the rounding threshold
    else
      EXPECT_GE(before, 5);  // the defect the bound removes
  }
}

TEST(SlenderExtensibleBladeCase, WhatToExpect) {
  // cases/slender_extensible_blade_fan_plot.yaml, its header's numbers (4 digits or as
  // stated there).
  CaseSpec spec = read_case("cases/slender_extensible_blade_fan_plot.yaml");
  spec.output.clear();
  const Results r = run_case(spec, nullptr);
  ASSERT_EQ(r.points.size(), 11u);
  EXPECT_TRUE(r.boundaries.empty());
  const SweepPoint& last = r.points.back();
  ASSERT_DOUBLE_EQ(last.omega, 50.0);
  const Mode* lag = test::first_mode(last.modes, "lag");
  const Mode* flap = test::first_mode(last.modes, "flap");
  ASSERT_TRUE(lag && flap);
  EXPECT_NEAR(lag->frequency / last.omega, 0.2667, 5e-4);
  EXPECT_NEAR(flap->frequency / last.omega, 1.021, 5e-4);
  EXPECT_NEAR(last.equilibrium.tip_deflection.x(), 0.435, 5e-4);   // stretch
  EXPECT_NEAR(last.equilibrium.tip_deflection.y(), -0.189, 5e-4);  // lag, the offset's pull
  double largest = 0.0, zeta = 0.0;
  for (const Mode& m : last.modes) {
    largest = std::max(largest, std::abs(m.real));
    zeta = std::max(zeta, std::abs(m.damping_ratio));
  }
  EXPECT_NEAR(largest, 2.9e-3, 0.05e-3);
  EXPECT_NEAR(zeta, 7.9e-6, 0.05e-6);
  // Unstable by rounding alone from 15 rad/s on (first at 15: a flap mode near 149 rad/s
  // growing at 2.8e-6 1/s, damping ratio -1.9e-8); neutral within discretization error at
  // every point.
  for (const SweepPoint& p : r.points) {
    EXPECT_FALSE(unstable(p.modes)) << p.omega;
    EXPECT_EQ(grows_beyond_rounding(p.modes), p.omega >= 15.0) << p.omega;
  }
  const SweepPoint& first = r.points[3];
  ASSERT_DOUBLE_EQ(first.omega, 15.0);
  const Mode* grows = &first.modes.front();
  for (const Mode& m : first.modes)
    if (m.real > grows->real) grows = &m;
  EXPECT_EQ(grows->label, "flap");
  EXPECT_NEAR(grows->imag, 149.2, 0.05);
  EXPECT_NEAR(grows->real, 2.8e-6, 0.05e-6);
  EXPECT_NEAR(grows->damping_ratio, -1.9e-8, 0.05e-8);
}
