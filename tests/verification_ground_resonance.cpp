// Isotropic ground resonance (rotor issue): 4 rigid blades hinged in lag (blade mass 50 kg,
// uniform rod of 5 m from the hinge, hinge offset 0.3 m, no lag spring), hub of 1800 kg on
// 3.2e5 N/m springs in both in-plane directions, with and without dampers (hub 2530 N s/m,
// lag 1000 N m s/rad). Two routes, one answer:
//  - colibri: hinged rigid blades and the hub support written in the rotating hub frame H
//    (time-invariant for an isotropic hub), linearized by the elements' own Jacobians;
//  - the independent constant-coefficient model in multiblade coordinates of
//    tests/ground_resonance_reference.hpp (Lagrange's equations, fixed frame).
// A fixed-frame root s appears in H as s -+ i Omega (the hub's whirl seen from the rotor),
// so the real parts agree exactly and the imaginary parts by a shift of Omega; the
// collective and differential lag roots are the blade's own. Every root within 1e-6 of
// the root's size over Omega = 0..40 rad/s; the unstable bands (about 13.04-23.46 rad/s
// without damping, 12.49-22.67 with) located by bisection in both routes.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "analysis/eigen_analysis.hpp"
#include "analysis/run_case.hpp"
#include "ground_resonance_reference.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "structure/hinged_rigid_blade.hpp"
#include "test_support.hpp"

using namespace colibri;
namespace gr = ground_resonance_reference;

namespace {

struct GroundResonanceRotor {
  RotorModel rotor;
  explicit GroundResonanceRotor(const gr::Params& p) {
    Scalar hub;
    hub.second_order = true;
    hub.unit = "m";
    hub.label = "hub.x";
    const int hx = rotor.model.add_scalar(hub);
    hub.label = "hub.y";
    const int hy = rotor.model.add_scalar(hub);
    RigidBladeProperties b = RigidBladeProperties::uniform_rod(p.blade_mass / p.blade_length,
                                                               p.blade_length, p.hinge_offset);
    b.spring = p.lag_spring;
    b.damper = p.lag_damper;
    for (int k = 0; k < p.blades; ++k) {
      Scalar lag;
      lag.second_order = true;
      lag.unit = "rad";
      lag.label = "blade" + std::to_string(k + 1) + ".lag";
      const int q = rotor.model.add_scalar(lag);
      rotor.model.add_element(std::make_unique<HingedRigidBlade>(
          lag.label, q, 2.0 * M_PI * k / p.blades, HingedRigidBlade::Hinge::lag, b, hx, hy));
    }
    HubSupportProperties h;
    h.mass_x = h.mass_y = p.hub_mass;
    h.stiffness_x = h.stiffness_y = p.kx;
    h.damping_x = h.damping_y = p.cx;
    rotor.model.add_element(std::make_unique<HubSupport>("hub", hx, hy, h, HubFrame::rotating));
    rotor.model.finalize();
  }

  // All roots of M s^2 + G s + K about the rest state at Omega (dense: 6 dofs).
  std::vector<std::complex<double>> roots(double omega) const {
    State s = operating_state(rotor, rotor.case_point);
    s.frame = hub_motion(rotor, omega);
    Assembler assembler(rotor.model);
    const LinearizedSystem sys = linearize(assembler, s);
    const Eigen::MatrixXd M(sys.M), G(sys.G), K(sys.K);
    const Eigen::Index n = M.rows();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    const Eigen::MatrixXd Mi = M.inverse();
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Mi * K;
    A.bottomRightCorner(n, n) = -Mi * G;
    const Eigen::VectorXcd ev = A.eigenvalues();
    return std::vector<std::complex<double>>(ev.data(), ev.data() + ev.size());
  }
  double max_real_part(double omega) const {
    double m = -1e300;
    for (const auto& s : roots(omega)) m = std::max(m, s.real());
    return m;
  }
};

gr::Params issue_rotor(bool damped) { return gr::issue_isotropic_rotor(damped); }

// Bisection of the sign change of f (unstable > 0) between lo and hi to tol.
template <class F>
double bisect(F&& f, double lo, double hi, double tol) {
  const bool lo_unstable = f(lo) > 0.0;
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0.0) == lo_unstable ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(GroundResonance, EveryRootMatchesTheMultibladeModel) {
  for (bool damped : {false, true}) {
    const gr::Params p = issue_rotor(damped);
    const GroundResonanceRotor colibri(p);
    double worst = 0.0;
    for (double omega = 0.0; omega <= 40.0 + 1e-9; omega += 2.5) {
      const std::vector<std::complex<double>> ours = colibri.roots(omega);
      // Each fixed-frame root s appears as s - i Omega or s + i Omega in H.
      for (const std::complex<double>& s : gr::eigenvalues(p, omega)) {
        double best = 1e300;
        for (const std::complex<double>& z : ours)
          for (double shift : {-omega, omega, 0.0})
            best = std::min(best, std::abs(z - (s + std::complex<double>(0.0, shift))));
        const double scale = std::max(std::abs(s), 1.0);
        worst = std::max(worst, best / scale);
        EXPECT_LT(best, 1e-6 * scale) << "Omega " << omega << " root " << s;
      }
      // The collective and differential lag roots: the blade alone, I s^2 + C s + e S Omega^2.
      const double S = p.blade_mass * p.blade_length / 2.0;
      const double I = p.blade_mass * p.blade_length * p.blade_length / 3.0;
      const std::complex<double> disc = std::sqrt(std::complex<double>(
          p.lag_damper * p.lag_damper - 4.0 * I * p.hinge_offset * S * omega * omega, 0.0));
      for (const std::complex<double>& s :
           {(-p.lag_damper + disc) / (2.0 * I), (-p.lag_damper - disc) / (2.0 * I)}) {
        int found = 0;
        for (const std::complex<double>& z : ours)
          found += std::abs(z - s) < 1e-6 * std::max(std::abs(s), 1.0) ? 1 : 0;
        EXPECT_GE(found, 2) << "collective and differential lag at Omega " << omega;
      }
    }
    std::printf("%s: worst root difference %.2e (relative)\n", damped ? "damped" : "undamped",
                worst);
  }
}

TEST(GroundResonance, UnstableBandsByBisection) {
  for (bool damped : {false, true}) {
    const gr::Params p = issue_rotor(damped);
    const GroundResonanceRotor colibri(p);
    auto growth = [&colibri](double omega) { return colibri.max_real_part(omega) - 1e-9; };
    const std::pair<double, double> ref = gr::unstable_band(p, 1.0, 40.0, 1e-9);
    const double lo = bisect(growth, 5.0, 18.0, 1e-9), hi = bisect(growth, 18.0, 35.0, 1e-9);
    std::printf("%s band: colibri %.6f .. %.6f rad/s, reference %.6f .. %.6f rad/s\n",
                damped ? "damped" : "undamped", lo, hi, ref.first, ref.second);
    EXPECT_NEAR(lo / ref.first, 1.0, 1e-6);
    EXPECT_NEAR(hi / ref.second, 1.0, 1e-6);
    // The numbers of the issue (4 digits).
    EXPECT_NEAR(lo, damped ? 12.49 : 13.04, 0.006);
    EXPECT_NEAR(hi, damped ? 22.67 : 23.46, 0.006);
    EXPECT_GT(colibri.max_real_part(0.5 * (lo + hi)), 0.0);
  }
}

}  // namespace

namespace {

// The blade-hub coupling and the hub support: every Jacobian block (stiffness, damping,
// mass; hinge and hub columns) against central differences at a moving, deformed state.
TEST(GroundResonance, CouplingJacobiansMatchFiniteDifferences) {
  gr::Params p = issue_rotor(true);
  p.lag_spring = 2e4;
  const GroundResonanceRotor r(p);
  State s = operating_state(r.rotor, r.rotor.case_point);
  const double q[6][3] = {{0.01, -0.02, 0.3}, {-0.015, 0.01, -0.2}, {0.2, -0.4, 1.1},
                          {-0.1, 0.3, -0.7},  {0.05, 0.2, 0.4},     {-0.25, -0.1, 0.9}};
  for (size_t i = 0; i < s.scalars.size(); ++i)
    s.scalars[i] = ScalarState{q[i][0], q[i][1], q[i][2]};
  s.frame.omega = Vec3(0.0, 0.0, 17.0);
  s.frame.omega_dot = Vec3(0.0, 0.0, 0.8);
  s.frame.acceleration = Vec3(0.3, -0.2, 0.0);
  test::expect_jacobians_match(r.rotor.model, s);
}

}  // namespace

namespace {

// The product's own route: the ground-resonance case file through run_case, whose fan plot
// bisects every change of stability between sweep points.
TEST(GroundResonance, CaseFileLocatesTheBandEdges) {
  const Results r = run_case(read_case("cases/ground_resonance_isotropic.yaml"), nullptr);
  ASSERT_EQ(r.points.size(), 41u);
  ASSERT_EQ(r.boundaries.size(), 2u);
  const std::pair<double, double> ref = gr::unstable_band(issue_rotor(true), 1.0, 40.0, 1e-10);
  EXPECT_TRUE(r.boundaries[0].becomes_unstable);
  EXPECT_FALSE(r.boundaries[1].becomes_unstable);
  EXPECT_NEAR(r.boundaries[0].omega / ref.first, 1.0, 1e-6);
  EXPECT_NEAR(r.boundaries[1].omega / ref.second, 1.0, 1e-6);
  for (const SweepPoint& p : r.points) {
    const bool inside = p.omega > ref.first && p.omega < ref.second;
    EXPECT_EQ(unstable(p.modes), inside) << "Omega " << p.omega;
  }
}

}  // namespace

namespace {

// Hub damping 5000 N s/m and lag dampers 3000 N m s/rad: stable at every rotor speed
// (the issue's third damping level), on a fine scan through both routes and through the
// case file's fan plot with those dampers.
TEST(GroundResonance, StrongDampersStableAtEverySpeed) {
  gr::Params p = issue_rotor(true);
  p.cx = p.cy = 5000.0;
  p.lag_damper = 3000.0;
  const GroundResonanceRotor colibri(p);
  double least = -1e300;
  for (double omega = 0.1; omega <= 40.0 + 1e-9; omega += 0.1) {  // at rest the free hinges have a zero root
    least = std::max(least, colibri.max_real_part(omega));
    EXPECT_LT(colibri.max_real_part(omega), 0.0) << "Omega " << omega;
    EXPECT_LT(gr::max_real_part(p, omega), 0.0) << "reference, Omega " << omega;
  }
  std::printf("hub 5000 N s/m, lag 3000 N m s/rad: largest real part over 0.1..40 rad/s %.4f 1/s\n",
              least);
  CaseSpec spec = read_case("cases/ground_resonance_isotropic.yaml");
  spec.rotor.hub.damping_x = spec.rotor.hub.damping_y = 5000.0;
  spec.rotor.rigid_blade.damper = 3000.0;
  const Results r = run_case(spec, nullptr);
  EXPECT_TRUE(r.boundaries.empty());
  for (const SweepPoint& point : r.points)
    if (point.omega > 0.0) {
      EXPECT_FALSE(unstable(point.modes)) << "Omega " << point.omega;
    }
}

}  // namespace
