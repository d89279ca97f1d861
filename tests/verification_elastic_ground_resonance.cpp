// Isotropic ground resonance with elastic blades (rotor issue: hub and elastic blades):
// the rotor of tests/verification_ground_resonance.cpp (4 blades of 50 kg, 5 m from lag
// hinges at 0.3 m; hub 1800 kg on 3.2e5 N/m) with stiff elastic blades (4 finite-volume
// elements, EI = 1e9 N m^2) on revolute lag hinges welded to a hub node that moves in the
// hub plane (structure/hub_node.hpp, the in_plane joint), in the rotating frame, through
// the case file cases/ground_resonance_elastic_blades.yaml. The unstable band's edges by
// the fan plot's bisection against the independent multiblade model
// (tests/ground_resonance_reference.hpp), without and with dampers (hub 2530 N s/m, lag
// 1000 N m s/rad): within 1e-5 relative (measured 2e-7..5e-6; the rest is the blades'
// flexibility); stable outside the band, unstable inside.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>

#include "analysis/run_case.hpp"
#include "analysis/time_march.hpp"
#include "ground_resonance_reference.hpp"
#include "io/case_reader.hpp"

using namespace colibri;
namespace gr = ground_resonance_reference;

TEST(ElasticGroundResonance, BandEdgesMatchTheMultibladeModel) {
  for (bool damped : {false, true}) {
    CaseSpec spec = read_case("cases/ground_resonance_elastic_blades.yaml");
    const gr::Params p = gr::issue_isotropic_rotor(damped);
    if (!damped) {
      spec.rotor.hub.damping_x = spec.rotor.hub.damping_y = 0.0;
      spec.rotor.blade.hinges[0].damper = 0.0;
    }
    spec.output.clear();
    const Results r = run_case(spec, nullptr);
    const std::pair<double, double> ref = gr::unstable_band(p, 1.0, 40.0, 1e-10);
    ASSERT_EQ(r.boundaries.size(), 2u) << (damped ? "damped" : "undamped");
    EXPECT_TRUE(r.boundaries[0].becomes_unstable);
    EXPECT_FALSE(r.boundaries[1].becomes_unstable);
    std::printf("%s, elastic blades: band %.7f .. %.7f rad/s, multiblade model %.7f .. %.7f\n",
                damped ? "damped" : "undamped", r.boundaries[0].omega, r.boundaries[1].omega,
                ref.first, ref.second);
    EXPECT_NEAR(r.boundaries[0].omega / ref.first, 1.0, 1e-5);
    EXPECT_NEAR(r.boundaries[1].omega / ref.second, 1.0, 1e-5);
    for (const SweepPoint& point : r.points) {
      const bool inside = point.omega > ref.first && point.omega < ref.second;
      EXPECT_EQ(unstable(point.modes), inside) << "Omega " << point.omega;
    }
    // At 1 rad/s the two hub modes (label hub): a fixed-frame root of the multiblade model
    // seen from H, shifted by -+ Omega.
    const SweepPoint& first = r.points.front();
    const std::vector<std::complex<double>> fixed = gr::eigenvalues(p, first.omega);
    int hub = 0;
    for (const Mode& m : first.modes) {
      if (m.label != "hub") continue;
      ++hub;
      double best = 1e300;
      for (const std::complex<double>& sf : fixed)
        for (double shift : {-first.omega, first.omega})
          best = std::min(best, std::abs(std::abs(m.imag) - std::abs(sf.imag() + shift)) +
                                    std::abs(m.real - sf.real()));
      EXPECT_LT(best, 1e-4 * m.frequency) << "hub mode at " << m.frequency << " rad/s";
    }
    EXPECT_EQ(hub, 2);
  }
}

TEST(ElasticGroundResonance, RootLoadsAreTheRootWeldsReaction) {
  // A short march from the equilibrium at 10 rad/s: each blade's root force is its
  // centrifugal tension m Omega^2 (R^2 - e^2) / 2 = 14000 N, pulling inwards.
  CaseSpec spec = read_case("cases/ground_resonance_elastic_blades.yaml");
  spec.analysis = "march";
  spec.speed.profile = "constant";
  spec.speed.omega = 10.0;
  spec.march.t_end = 0.02;
  spec.march.dt = 0.005;
  spec.march.start = "equilibrium";
  spec.output.clear();
  const MarchSummary m = run_march(spec, nullptr, nullptr);
  ASSERT_TRUE(m.completed) << m.message;
  for (Eigen::Index b = 0; b < m.last.root_loads.rows(); ++b)
    EXPECT_NEAR(m.last.root_loads(b, 0) / -14000.0, 1.0, 1e-6) << "blade " << b + 1;
}

TEST(ElasticGroundResonance, AnInoperativeLagDamperGivesTheRigidRotorsRoots) {
  // A damper-failure study: blade 2's lag damper inoperative (blade_changes). On an
  // isotropic hub the rotating frame stays time-invariant with dissimilar blades; the
  // elastic route (stiff blades on lag hinges) and the rigid-blade route give the same
  // roots (all six: four blades and the hub's two directions; within 2e-5 relative,
  // measured 2.5e-6), and the same band through cases/ground_resonance_elastic_damper_failure
  // (12.88 to 22.95 rad/s; within 1e-5).
  CaseSpec elastic = read_case("cases/ground_resonance_elastic_blades.yaml");
  CaseSpec rigid = read_case("cases/ground_resonance_isotropic.yaml");
  BladeChangeSpec change;
  change.blade = 2;
  change.has_damper = true;
  change.damper = 0.0;
  rigid.rotor.blade_changes = {change};
  change.hinge = "lag";
  elastic.rotor.blade_changes = {change};
  ASSERT_FALSE(elastic.rotor.identical_blades());
  for (CaseSpec* s : {&elastic, &rigid}) {
    s->sweep_omega = {8.0, 16.0, 30.0};
    s->eigen.modes = 6;
    s->output.clear();
  }
  const Results a = run_case(elastic, nullptr), b = run_case(rigid, nullptr);
  ASSERT_EQ(a.points.size(), 3u);
  ASSERT_EQ(b.points.size(), 3u);
  double worst = 0.0;
  for (size_t p = 0; p < 3; ++p) {
    ASSERT_EQ(a.points[p].modes.size(), 6u);
    ASSERT_EQ(b.points[p].modes.size(), 6u);
    for (const Mode& m : a.points[p].modes) {
      double best = 1e300;
      for (const Mode& r : b.points[p].modes)
        best = std::min(best, std::abs(std::complex<double>(m.real - r.real, m.imag - r.imag)) /
                                  r.frequency);
      worst = std::max(worst, best);
      EXPECT_LT(best, 2e-5) << "Omega " << a.points[p].omega << ": " << m.real << " + "
                            << m.imag << " i";
    }
  }
  std::printf("inoperative lag damper on blade 2: elastic vs rigid route, worst root %.2e\n",
              worst);
  // The failure matters: at 16 rad/s the rotor is unstable (it is at the 1000 N m s/rad of
  // every blade too, inside the band), and more so with one damper gone.
  EXPECT_TRUE(unstable(a.points[1].modes));
  // The case's band, against the rigid route's over the same sweep.
  CaseSpec c = read_case("cases/ground_resonance_elastic_damper_failure.yaml");
  c.output.clear();
  rigid.sweep_omega = c.sweep_omega;
  const Results band = run_case(c, nullptr), ref = run_case(rigid, nullptr);
  ASSERT_EQ(band.boundaries.size(), 2u);
  ASSERT_EQ(ref.boundaries.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(band.boundaries[i].becomes_unstable, i == 0);
    EXPECT_NEAR(band.boundaries[i].omega / ref.boundaries[i].omega, 1.0, 1e-5);
  }
  std::printf("band %.7f .. %.7f rad/s, rigid route %.7f .. %.7f\n", band.boundaries[0].omega,
              band.boundaries[1].omega, ref.boundaries[0].omega, ref.boundaries[1].omega);
}
