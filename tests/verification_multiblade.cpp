// The multiblade route (analysis/multiblade.hpp): blades in their rotating frames, the hub in
// the fixed frame, transformed into multiblade coordinates, where identical blades on any hub
// are time-invariant.
//  - Hammond (1974), anisotropic hub (cases/hammond1974_ground_resonance*.yaml): every root
//    against the independent Lagrange model of tests/ground_resonance_reference.hpp within
//    1e-6 over Omega = 0..40 rad/s; the two unstable bands without dampers located by the
//    case's bisection within 1e-6 of the reference's; stable at every speed with them.
//  - Two routes, one answer: the isotropic case through the rotating frame and through
//    multiblade coordinates: the same least-damped real part, and every fixed-frame root s
//    is a rotating-frame root s -+ i Omega (or the blade's own, collective/differential).
//  - Dissimilar blades: the transformed system depends on the azimuth; the analysis refuses.
//  - The fixed-frame hub coupling's Jacobians against central differences.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/eigen_analysis.hpp"
#include "analysis/multiblade.hpp"
#include "analysis/run_case.hpp"
#include "analysis/time_march.hpp"
#include "ground_resonance_reference.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "spec/input_error.hpp"
#include "test_support.hpp"

using namespace colibri;
namespace gr = ground_resonance_reference;

namespace {

// Hammond's rotor and hub (../shared/benchmarks/hammond1974_ground_resonance_params.csv).
gr::Params hammond(bool damped) {
  gr::Params p;
  p.blades = 4;
  p.blade_mass = 94.9;
  p.first_moment = 289.1;
  p.second_moment = 1084.7;
  p.hinge_offset = 0.3048;
  p.hub_mass = 8026.6;
  p.hub_mass_y = 3283.6;
  p.kx = p.ky = 1240481.8;
  if (damped) {
    p.lag_damper = 4067.5;
    p.cx = 51078.7;
    p.cy = 25539.3;
  }
  return p;
}

std::vector<std::complex<double>> roots(const std::vector<Mode>& modes) {
  std::vector<std::complex<double>> r;
  for (const Mode& m : modes) r.emplace_back(m.real, m.imag);
  return r;
}

double distance(const std::vector<std::complex<double>>& set, std::complex<double> s) {
  double best = 1e300;
  for (const auto& z : set) best = std::min(best, std::abs(z - s));
  return best;
}

TEST(Multiblade, HammondEveryRootMatchesTheReference) {
  for (bool damped : {false, true}) {
    CaseSpec spec = read_case(damped ? "cases/hammond1974_ground_resonance.yaml"
                                     : "cases/hammond1974_ground_resonance_undamped.yaml");
    spec.eigen.modes = 12;  // every root (overdamped lag roots are real: one mode each)
    EXPECT_EQ(spec.eigen.frame, "multiblade");
    const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
    Assembler assembler(rotor->model);
    const gr::Params p = hammond(damped);
    double worst = 0.0;
    for (double omega = 0.0; omega <= 40.0 + 1e-9; omega += 2.0) {
      const std::vector<Mode> modes =
          multiblade_modes(*rotor, assembler, operating_state(*rotor, rotor->case_point), omega, spec.eigen);
      ASSERT_GE(modes.size(), 6u);
      const std::vector<std::complex<double>> ours = roots(modes);
      for (const std::complex<double>& s : gr::eigenvalues(p, omega)) {
        if (s.imag() < 0.0) continue;
        const double scale = std::max(std::abs(s), 1.0);
        const double d = distance(ours, s);
        worst = std::max(worst, d / scale);
        EXPECT_LT(d, 1e-6 * scale) << "Omega " << omega << " root " << s;
      }
      // Collective and differential lag: the blade alone, I s^2 + C s + e S Omega^2 = 0.
      const double I = p.second_moment, S = p.first_moment, C = p.lag_damper;
      const std::complex<double> root =
          (-C + std::sqrt(std::complex<double>(C * C - 4.0 * I * p.hinge_offset * S * omega * omega,
                                               0.0))) /
          (2.0 * I);
      const std::complex<double> upper(root.real(), std::abs(root.imag()));
      int found = 0;
      for (const auto& z : ours) found += std::abs(z - upper) < 1e-6 * std::max(1.0, std::abs(upper));
      // Two modes (collective, differential) when underdamped; an overdamped double real
      // root may come out as a conjugate pair split by rounding (one upper member).
      const bool overdamped = root.imag() == 0.0;
      if (omega > 0.0) {
        EXPECT_GE(found, overdamped ? 1 : 2) << "collective and differential lag at " << omega;
      }
    }
    std::printf("Hammond %s: worst root difference %.2e (relative)\n",
                damped ? "damped" : "undamped", worst);
  }
}

TEST(Multiblade, HammondBandsByTheCaseBisection) {
  const Results undamped =
      run_case(read_case("cases/hammond1974_ground_resonance_undamped.yaml"), nullptr);
  const auto bands = gr::unstable_bands(hammond(false), 0.5, 40.0, 1e-10);
  ASSERT_EQ(bands.size(), 2u);
  ASSERT_EQ(undamped.boundaries.size(), 4u);
  for (size_t b = 0; b < 2; ++b) {
    const StabilityBoundary& on = undamped.boundaries[2 * b];
    const StabilityBoundary& off = undamped.boundaries[2 * b + 1];
    std::printf("band %zu: colibri %.7f .. %.7f rad/s, reference %.7f .. %.7f rad/s\n", b + 1,
                on.omega, off.omega, bands[b].first, bands[b].second);
    EXPECT_TRUE(on.becomes_unstable);
    EXPECT_FALSE(off.becomes_unstable);
    EXPECT_NEAR(on.omega / bands[b].first, 1.0, 1e-6);
    EXPECT_NEAR(off.omega / bands[b].second, 1.0, 1e-6);
  }
  // The bands the case states (4 digits).
  EXPECT_NEAR(undamped.boundaries[0].omega, 14.126, 5e-4);
  EXPECT_NEAR(undamped.boundaries[1].omega, 19.245, 5e-4);
  EXPECT_NEAR(undamped.boundaries[2].omega, 21.010, 5e-4);
  EXPECT_NEAR(undamped.boundaries[3].omega, 32.039, 5e-4);

  // With its dampers: stable at every point, no boundary; the reference agrees.
  const Results damped = run_case(read_case("cases/hammond1974_ground_resonance.yaml"), nullptr);
  EXPECT_TRUE(damped.boundaries.empty());
  EXPECT_TRUE(gr::unstable_bands(hammond(true), 0.5, 40.0, 1e-8).empty());
  double least = 1e300;
  for (const SweepPoint& point : damped.points) {
    EXPECT_FALSE(unstable(point.modes)) << "Omega " << point.omega;
    const Mode* worst = nullptr;
    unstable(point.modes, &worst);
    if (point.omega > 0.0) least = std::min(least, worst->damping_ratio);
  }
  EXPECT_GT(least, 0.01);
  std::printf("Hammond with dampers: smallest damping ratio over the sweep %.4f\n", least);
}

// The isotropic case of the issue, through both routes.
TEST(Multiblade, TwoRoutesOneAnswer) {
  CaseSpec rotating = read_case("cases/ground_resonance_isotropic.yaml");
  ASSERT_EQ(rotating.eigen.frame, "rotating");
  CaseSpec fixed = rotating;
  fixed.eigen.frame = "multiblade";
  const std::unique_ptr<RotorModel> a = build_rotor_model(rotating);
  const std::unique_ptr<RotorModel> b = build_rotor_model(fixed);
  Assembler assembler_a(a->model), assembler_b(b->model);
  for (double omega : {5.0, 13.0, 18.0, 22.67, 30.0}) {
    State sa = operating_state(*a, a->case_point);
    sa.frame = hub_motion(*a, omega);
    const std::vector<Mode> ma =
        eigen_modes(*a, sa, linearize(assembler_a, sa), rotating.eigen);
    const std::vector<Mode> mb =
        multiblade_modes(*b, assembler_b, operating_state(*b, b->case_point), omega, fixed.eigen);
    const Mode *wa = nullptr, *wb = nullptr;
    unstable(ma, &wa);
    unstable(mb, &wb);
    EXPECT_NEAR(wa->real, wb->real, 1e-9 * std::max(1.0, wb->frequency)) << "Omega " << omega;
    // Rotating-frame roots, with their conjugates (a root shifted by -i Omega may land in the
    // lower half plane).
    std::vector<std::complex<double>> ra = roots(ma);
    for (const Mode& m : ma) ra.emplace_back(m.real, -m.imag);
    for (const Mode& m : mb) {
      const std::complex<double> s(m.real, m.imag);
      double best = distance(ra, s);
      for (double shift : {-omega, omega})
        best = std::min(best, distance(ra, s + std::complex<double>(0.0, shift)));
      EXPECT_LT(best, 1e-7 * std::max(1.0, std::abs(s))) << "Omega " << omega << " root " << s;
    }
  }
}

TEST(Multiblade, DissimilarBladesAreRefused) {
  // Through the case reader: a damper inoperative on blade 2 of Hammond's rotor.
  try {
    read_case("tests/data/bad/hammond_damper_inoperative.yaml");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Floquet"), std::string::npos) << e.what();
  }
  // A time march of that rotor is a time-domain damper-failure study: accepted, and it runs
  // (the hub in the fixed frame, periodic coefficients integrated as they are).
  {
    const std::string path =
        (std::filesystem::temp_directory_path() / "colibri_hammond_failed_damper_march.yaml")
            .string();
    std::ifstream in("tests/data/bad/hammond_damper_inoperative.yaml");
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const std::string sweep = "analysis: fan_plot\nsweep:\n  omega_range: {from: 0.0, to: 40.0, points: 41}\n";
    ASSERT_NE(yaml.find(sweep), std::string::npos);
    yaml.replace(yaml.find(sweep), sweep.size(),
                 "analysis: march\nspeed: {profile: constant, omega: 20.0}\n"
                 "march: {t_end: 0.5, dt: 0.005, initial: [{coordinate: hub.x, value: 0.001}]}\n");
    std::ofstream(path) << yaml;
    const CaseSpec march = read_case(path);
    const MarchSummary m = run_march(march, nullptr, nullptr);
    EXPECT_TRUE(m.completed) << m.message;
    EXPECT_EQ(m.last.coordinates.size(), 6);
  }
  // Through the analysis itself: the transformed matrices depend on the azimuth.
  CaseSpec spec = read_case("cases/hammond1974_ground_resonance.yaml");
  BladeChangeSpec change;
  change.blade = 2;
  change.has_damper = true;
  change.damper = 0.0;
  spec.rotor.blade_changes.push_back(change);
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  Assembler assembler(rotor->model);
  EXPECT_THROW(
      multiblade_modes(*rotor, assembler, operating_state(*rotor, rotor->case_point), 20.0, spec.eigen),
      std::runtime_error);
  // Identical blades pass the same check.
  spec.rotor.blade_changes.clear();
  const std::unique_ptr<RotorModel> same = build_rotor_model(spec);
  Assembler assembler_same(same->model);
  EXPECT_NO_THROW(
      multiblade_modes(*same, assembler_same, operating_state(*same, same->case_point), 20.0, spec.eigen));
}

// The transform itself: T(psi) z reproduces each blade's coordinate, and the derivatives
// of T are those of the harmonics (central differences in psi).
TEST(Multiblade, TransformAndItsDerivatives) {
  const CaseSpec spec = read_case("cases/hammond1974_ground_resonance.yaml");
  for (int blades : {3, 4, 5}) {
    CaseSpec s = spec;
    s.rotor.blades = blades;
    const std::unique_ptr<RotorModel> rotor = build_rotor_model(s);
    const MultibladeCoordinates mbc = rigid_rotor_multiblade(*rotor);
    ASSERT_EQ(mbc.size(), rotor->model.dof_count());
    const double psi = 0.7, h = 1e-5;
    Eigen::MatrixXd T, T1, T2, Tp, Tm, d1, d2;
    mbc.transform(psi, T, T1, T2);
    mbc.transform(psi + h, Tp, d1, d2);
    mbc.transform(psi - h, Tm, d1, d2);
    EXPECT_LT((T1 - (Tp - Tm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT((T2 - (Tp - 2 * T + Tm) / (h * h)).cwiseAbs().maxCoeff(), 1e-4);
    // A cyclic 1c deflection: blade k deflects by cos(psi_k).
    Eigen::VectorXd z = Eigen::VectorXd::Zero(mbc.size());
    z[mbc.z_index(0, 1)] = 1.0;
    const Eigen::VectorXd q = T * z;
    for (int k = 0; k < blades; ++k)
      EXPECT_NEAR(q[mbc.blade_dofs[0][static_cast<size_t>(k)]],
                  std::cos(psi + 2.0 * M_PI * k / blades), 1e-15);
    EXPECT_LT((T.inverse() * T - Eigen::MatrixXd::Identity(T.rows(), T.cols())).norm(), 1e-12);
  }
}

// Blade-hub coupling with the hub in the fixed frame (any azimuth) and the anisotropic
// support: every Jacobian block against central differences at a moving, deformed state.
TEST(Multiblade, FixedFrameHubJacobiansMatchFiniteDifferences) {
  CaseSpec spec = read_case("cases/hammond1974_ground_resonance.yaml");
  spec.rotor.rigid_blade.spring = 3e4;
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  State s = operating_state(*rotor, rotor->case_point);
  const double q[6][3] = {{0.01, -0.02, 0.3}, {-0.015, 0.01, -0.2}, {0.2, -0.4, 1.1},
                          {-0.1, 0.3, -0.7},  {0.05, 0.2, 0.4},     {-0.25, -0.1, 0.9}};
  for (size_t i = 0; i < s.scalars.size(); ++i)
    s.scalars[i] = ScalarState{q[i][0], q[i][1], q[i][2]};
  s.frame = hub_motion(*rotor, 17.0, 0.9);
  s.frame.omega_dot = Vec3(0.0, 0.0, 0.8);
  s.frame.acceleration = Vec3(0.3, -0.2, 0.0);
  test::expect_jacobians_match(rotor->model, s);
}

}  // namespace

namespace {

// A parameter sweep (analysis parameter_sweep) over the lag damper at 18 rad/s, inside the
// isotropic rotor's band: the damper that makes it stable, by the case's bisection, against
// the independent model's (bisection on the damper of its largest real part).
TEST(ParameterSweep, LagDamperThatStabilizesMatchesTheReference) {
  const Results r = run_case(read_case("cases/ground_resonance_damper_sweep.yaml"), nullptr);
  ASSERT_EQ(r.points.size(), 17u);
  ASSERT_EQ(r.boundaries.size(), 1u);
  EXPECT_FALSE(r.boundaries[0].becomes_unstable);
  EXPECT_EQ(r.parameter, "rotor.rigid_blade.damper");
  gr::Params p;
  p.blades = 4;
  p.blade_mass = 50.0;
  p.blade_length = 5.0;
  p.hinge_offset = 0.3;
  p.hub_mass = 1800.0;
  p.kx = p.ky = 3.2e5;
  p.cx = p.cy = 2530.0;
  double lo = 0.0, hi = 8000.0;  // unstable at lo, stable at hi
  auto grows = [&](double c) {
    gr::Params q = p;
    q.lag_damper = c;
    // colibri's criterion: growing when Re s > kNeutralRealPart max |s|.
    double size = 1.0;
    for (const auto& z : gr::eigenvalues(q, 18.0)) size = std::max(size, std::abs(z));
    return gr::max_real_part(q, 18.0) > kNeutralRealPart * size;
  };
  ASSERT_TRUE(grows(lo));
  ASSERT_FALSE(grows(hi));
  while (hi - lo > 1e-8) ((grows(0.5 * (lo + hi))) ? lo : hi) = 0.5 * (lo + hi);
  std::printf("stabilizing lag damper at 18 rad/s: colibri %.6f, reference %.6f N m s/rad\n",
              r.boundaries[0].parameter, 0.5 * (lo + hi));
  // 1e-6: the criterion's threshold is relative to the largest |s|, which the rotating
  // frame (colibri here) and the fixed frame (the reference) see shifted by Omega: 2e-7 apart.
  EXPECT_NEAR(r.boundaries[0].parameter / (0.5 * (lo + hi)), 1.0, 1e-6);
  // Every point on the right side of it.
  for (const SweepPoint& point : r.points)
    EXPECT_EQ(unstable(point.modes), point.parameter < r.boundaries[0].parameter)
        << "damper " << point.parameter;
}

}  // namespace
