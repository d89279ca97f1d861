// Self-checks of the independent flap reference (tests/flap_reference.hpp) before it is used
// as the second route against colibri's periodic orbit and wind-tunnel trim (issue 13):
//  (1) hover: the orbit is the steady coning root, which is tan(beta) = gamma J / 2 exactly,
//      and its gap to linear theory gamma (theta0/8 - lambda/6) is explained term by term;
//  (2) periodicity and convergence of the RK4 shooting in steps per revolution;
//  (3) the classical first harmonics (Johnson, Helicopter Theory, sec. 5.3) against the
//      reference at mu = 0.1..0.3, with their truncation error measured and bounded: a part
//      linear in the amplitude (the dropped higher harmonics, growing like mu^2 for beta1c
//      and beta1s, mu^4 for beta0) and a cubic part (small-angle geometry);
//  (4) the wind-tunnel trim round trip, and its hover limit;
//  (5) reverse flow at mu = 0.5: the stations inboard on the retreating side see the air from
//      behind; the orbit is periodic and converged.
// The rotor of every test: 3 blades, R = 5 m, m = 60 kg (I = 500 kg m^2), Omega = 30 rad/s,
// rho = 1.225, a = 5.9 / rad, chord for Lock number 8 (0.885 m), 20 stations, theta0 = 8 deg,
// inflow ratio lambda = 0.04 through the climb velocity (6 m/s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flap_reference.hpp"

using namespace colibri::test;

namespace {

constexpr double kDeg = M_PI / 180.0, kGamma = 8.0, kLambda = 0.04, kTheta0 = 8.0 * kDeg;

FlapRotor lock8_rotor() {
  FlapRotor r;
  r.set_lock_number(kGamma);
  return r;
}

}  // namespace

TEST(FlapReference, StationsAreGaussLegendre) {
  const auto g = gauss_legendre(20, 0.0, 5.0);
  ASSERT_EQ(g.size(), 20u);
  for (int k = 0; k <= 39; ++k) {
    double sum = 0.0;
    for (const auto& [s, w] : g) sum += w * std::pow(s / 5.0, k);
    EXPECT_NEAR(sum, 5.0 / (k + 1), 1e-14) << k;
  }
  EXPECT_NEAR(lock8_rotor().lock_number(), kGamma, 1e-14);
}

// (1) Hover, lambda = 0.04 from a 6 m/s climb. In hover the section sees U_T = Omega s
// cos(beta), U_P = V_c cos(beta): the angle of attack theta - atan(lambda / x) does not depend
// on beta, U = cos(beta) Omega R sqrt(x^2 + lambda^2), so Q = cos^2(beta) Q(0) and the
// equilibrium I Omega^2 sin(beta) cos(beta) = Q is exactly
//   tan(beta) = gamma J / 2,  J = sum_i w_i x_i^2 sqrt(x_i^2 + lambda^2) (theta0 - atan(lambda/x_i))
// (x = s / R over the same stations). Linear theory, tan(beta) ~ beta and J ~ theta0/4 -
// lambda/3, gives gamma (theta0/8 - lambda/6); the gap is
//   beta - beta_lin ~ (gamma/2) (theta0 lambda^2/4 - lambda^3/6) - beta^3/3
//                   = +1.81e-4 - 2.14e-4 = -3.3e-5 rad
// (the full U = sqrt(U_T^2 + U_P^2) and atan(lambda/x) gain lift; tan(beta) > beta loses
// coning), asserted to 3e-6 (the next terms, O(lambda^4 ln lambda) and beta^5).
TEST(FlapReference, HoverOrbitIsTheSteadyConing) {
  const FlapRotor r = lock8_rotor();
  const FlapReference ref(r, FlapFlight::from_ratios(r, 0.0, kLambda), FlapControls{kTheta0, 0, 0});
  const double beta = hover_coning(ref);
  double J = 0.0;
  for (const auto& [s, w] : gauss_legendre(r.stations, 0.0, r.radius)) {
    const double x = s / r.radius;
    J += w / r.radius * x * x * std::sqrt(x * x + kLambda * kLambda) * (kTheta0 - std::atan(kLambda / x));
  }
  EXPECT_NEAR(beta, std::atan(kGamma * J / 2.0), 1e-13);
  const FlapOrbit o = flap_orbit(ref, 2000);
  double spread = 0.0;
  for (size_t i = 0; i < o.beta.size(); ++i) {
    spread = std::max(spread, std::abs(o.beta[i] - beta));
    EXPECT_LT(std::abs(o.beta_dot[i]), 1e-12 * r.omega);
  }
  EXPECT_LT(spread, 1e-12);
  EXPECT_NEAR(o.beta0, beta, 1e-12);
  EXPECT_LT(std::hypot(o.beta1c, o.beta1s), 1e-12);
  const double linear = kGamma * (kTheta0 / 8.0 - kLambda / 6.0);
  const double estimate = kGamma / 2.0 * (kTheta0 * kLambda * kLambda / 4.0 - std::pow(kLambda, 3) / 6.0) -
                          std::pow(beta, 3) / 3.0;
  std::printf("hover coning %.9f rad, linear theory %.9f, gap %.3e (estimate %.3e)\n", beta, linear,
              beta - linear, estimate);
  EXPECT_NEAR(beta - linear, estimate, 3e-6);
  EXPECT_NEAR(beta - linear, -3.3e-5, 0.2e-5);
  // The thrust is the blades' normal force: T = blades cos(beta) sum_i w_i rho c U U_T cl / 2.
  EXPECT_NEAR(o.thrust, r.blades * ref.loads(0.0, beta, 0.0).thrust, 1e-9 * o.thrust);
}

// (2) Periodic to the shooting tolerance; N = 4000 and 8000 steps per revolution agree to
// 1e-10 rad in beta and 1e-10 rad in beta_dot / Omega at every sample of the coarser run, and
// the mean thrust to 1e-8 relative, from mu = 0.1 to 0.5.
TEST(FlapReference, OrbitIsPeriodicAndConvergedInSteps) {
  const FlapRotor r = lock8_rotor();
  for (double mu : {0.1, 0.3, 0.5}) {
    const FlapReference ref(r, FlapFlight::from_ratios(r, mu, kLambda), FlapControls{kTheta0, 0, 0});
    const FlapOrbit a = flap_orbit(ref, 4000), b = flap_orbit(ref, 8000);
    EXPECT_LE(a.periodicity, 1e-12);
    EXPECT_LE(b.periodicity, 1e-12);
    EXPECT_LE(a.newton_iterations, 5);
    // The end of the revolution is the start (one more RK4 revolution from the sample).
    const Eigen::Vector2d end = ref.revolution(Eigen::Vector2d(a.beta[0], a.beta_dot[0]), 4000);
    EXPECT_NEAR(end[0], a.beta[0], 1e-12);
    double d_beta = 0.0, d_rate = 0.0;
    for (int i = 0; i < 4000; ++i) {
      d_beta = std::max(d_beta, std::abs(a.beta[i] - b.beta[2 * i]));
      d_rate = std::max(d_rate, std::abs(a.beta_dot[i] - b.beta_dot[2 * i]) / r.omega);
    }
    std::printf("mu %.1f: N 4000 vs 8000: beta %.2e, beta'/Omega %.2e, thrust %.2e rel\n", mu,
                d_beta, d_rate, b.thrust / a.thrust - 1.0);
    EXPECT_LT(d_beta, 1e-10) << mu;
    EXPECT_LT(d_rate, 1e-10) << mu;
    EXPECT_NEAR(b.thrust / a.thrust, 1.0, 1e-8) << mu;
    // Between samples: state_at steps from the sample before; the sample itself is returned.
    const Eigen::Vector2d mid = a.state_at(ref, 1.2345);
    const Eigen::Vector2d mid_fine = b.state_at(ref, 1.2345);
    EXPECT_NEAR(mid[0], mid_fine[0], 1e-10);
    EXPECT_EQ(a.state_at(ref, a.psi[17])[0], a.beta[17]);
  }
}

// (3) The classical first harmonics against the reference, theta0 = 8 deg, lambda = 0.04,
// gamma = 8, no cyclic. Two parts of their error, separated by scaling theta0 and lambda by
// eps (the classical solution is linear in them):
//  - linear part (eps -> 0, measured at eps = 1e-3): the second and higher harmonics the
//    first-harmonic balance drops (the 2nd harmonic is ~mu/4 of the first) and the reverse-flow
//    region (~mu^4). Relative errors measured: beta0 0.13 mu^4 (1.3e-5, 2.0e-4, 1.0e-3 at
//    mu = 0.1, 0.2, 0.3), beta1c 0.053 mu^2 (5.3e-4, 2.1e-3, 4.8e-3), beta1s 0.38 mu^2
//    (3.9e-3, 1.5e-2, 3.2e-2). Asserted: within 0.15 mu^4, 0.06 mu^2, 0.42 mu^2, and the
//    observed order from mu = 0.1 to 0.3 within 0.15 of 4, 2, 2.
//  - cubic part (what remains at eps = 1: sin(beta) cos(beta) ~ beta, cos(beta) in U_T, the
//    full U and atan in the angle of attack): 8e-6, 1.7e-4, 4e-6 rad at mu = 0.1 and 4.6e-4,
//    8.5e-5, 4.0e-4 rad at mu = 0.3 for beta0, beta1c, beta1s; it is cubic in the amplitude
//    (scaling by eps = 0.1 divides it by 1000 +- 20 %: 876 to 1060 measured), and bounded by 0.2 A^3 with A the
//    orbit's largest |beta| (A = 0.119, 0.156, 0.198 at mu = 0.1, 0.2, 0.3).
// So at the acceptance case the closed forms are within 2e-4 rad (mu = 0.1) to 1.6e-3 rad
// (beta1s, mu = 0.3) of the exact first harmonics: the closed forms check signs and
// conventions, the reference checks the product to 1e-4.
TEST(FlapReference, FirstHarmonicsAgainstClassicalClosedFormsWithinTruncation) {
  const FlapRotor r = lock8_rotor();
  auto run = [&](double mu, double eps, double& amplitude) {
    const FlapControls c{kTheta0 * eps, 0, 0};
    const FlapReference ref(r, FlapFlight::from_ratios(r, mu, kLambda * eps), c);
    const FlapOrbit o = flap_orbit(ref, 4000);
    const FlapHarmonics h = classical_first_harmonics(kGamma, mu, kLambda * eps, c);
    amplitude = 0.0;
    for (double b : o.beta) amplitude = std::max(amplitude, std::abs(b));
    return std::array<std::array<double, 2>, 3>{{{o.beta0, h.beta0}, {o.beta1c, h.beta1c},
                                                 {o.beta1s, h.beta1s}}};
  };
  const double C[3] = {0.15, 0.06, 0.42};
  const int order[3] = {4, 2, 2};
  const char* name[3] = {"beta0", "beta1c", "beta1s"};
  std::array<double, 3> rel_first{};
  for (double mu : {0.1, 0.2, 0.3}) {
    double A = 0.0, A_small = 0.0, A_tiny = 0.0;
    const auto full = run(mu, 1.0, A), small = run(mu, 0.1, A_small), tiny = run(mu, 1e-3, A_tiny);
    for (int k = 0; k < 3; ++k) {
      // Signs: coning up, disc tilted back (beta1c < 0) and to the retreating side (beta1s < 0).
      EXPECT_GT(full[k][0] * (k == 0 ? 1.0 : -1.0), 0.0) << name[k];
      EXPECT_GT(full[k][1] * (k == 0 ? 1.0 : -1.0), 0.0) << name[k];
      const double rel_linear = tiny[k][0] / tiny[k][1] - 1.0;
      const double linear = tiny[k][0] / 1e-3 - tiny[k][1] / 1e-3;  // per unit eps
      const double cubic = (full[k][0] - full[k][1]) - linear;
      const double cubic_small = (small[k][0] - small[k][1]) - 0.1 * linear;
      std::printf("mu %.1f %-6s ref %+.7f closed %+.7f diff %+.2e | linear part rel %+.2e "
                  "(bound %.2e), cubic part %+.2e (0.2 A^3 = %.2e, ratio eps 1 : 0.1 = %.0f)\n",
                  mu, name[k], full[k][0], full[k][1], full[k][0] - full[k][1], rel_linear,
                  C[k] * std::pow(mu, order[k]), cubic, 0.2 * A * A * A, cubic / cubic_small);
      EXPECT_LT(std::abs(rel_linear), C[k] * std::pow(mu, order[k])) << name[k] << " mu " << mu;
      EXPECT_LT(std::abs(cubic), 0.2 * A * A * A) << name[k] << " mu " << mu;
      EXPECT_NEAR(cubic / cubic_small, 1000.0, 200.0) << name[k] << " mu " << mu;
      // The total at the acceptance amplitude, as stated above.
      EXPECT_LT(std::abs(full[k][0] - full[k][1]),
                C[k] * std::pow(mu, order[k]) * std::abs(full[k][1]) + 0.2 * A * A * A);
      if (mu == 0.1) rel_first[static_cast<size_t>(k)] = std::abs(rel_linear);
      if (mu == 0.3) {
        const double observed = std::log(std::abs(rel_linear) / rel_first[static_cast<size_t>(k)]) /
                                std::log(3.0);
        std::printf("         %-6s observed order of the linear part in mu: %.2f\n", name[k], observed);
        EXPECT_NEAR(observed, order[k], 0.15) << name[k];
      }
    }
  }
}

// (4) Wind-tunnel trim to T = 30 kN, beta1c = beta1s = 0, at mu = 0, 0.1, 0.3, 0.5 (2000
// steps per revolution): the trimmed orbit has beta1c, beta1s below 1e-12 rad and the thrust
// to 1e-10; re-solved cold at 8000 steps the same controls give beta1c, beta1s below 5e-10 rad
// and the thrust within 1e-8 (the trim is not an artefact of its own discretization). The
// cyclic agrees with the classical first-harmonic trim, theta1s = -(8/3) mu (theta0 - 3/4
// lambda) / (1 + 3/2 mu^2), theta1c = (4/3) mu beta0 / (1 + mu^2/2) (beta1c = beta1s = 0 in the
// closed forms of test 3), within the truncation of test 3: 1 % + 0.3 mu^2 relative
// (measured 0.2 % / 0.3 % at mu = 0.1, 2.5 % / 0.6 % at mu = 0.3). At mu = 0 the trim is the
// hover equilibrium: no cyclic, and its collective gives 30 kN at the steady coning.
TEST(FlapReference, WindTunnelTrimRoundTrip) {
  const FlapRotor r = lock8_rotor();
  const double target = 30000.0;
  for (double mu : {0.0, 0.1, 0.3, 0.5}) {
    const FlapFlight f = FlapFlight::from_ratios(r, mu, kLambda);
    const FlapTrim t = flap_trim(r, f, target, FlapControls{kTheta0, 0, 0}, 2000);
    std::printf("mu %.1f trim: theta0 %.8f theta1c %.8f theta1s %.8f rad (%d iterations), "
                "beta0 %.6f\n", mu, t.controls.theta0, t.controls.theta1c, t.controls.theta1s,
                t.iterations, t.orbit.beta0);
    EXPECT_LE(t.iterations, 6);
    EXPECT_LT(std::abs(t.orbit.beta1c), 1e-12);
    EXPECT_LT(std::abs(t.orbit.beta1s), 1e-12);
    EXPECT_NEAR(t.orbit.thrust / target, 1.0, 1e-10);
    const FlapOrbit fine = flap_orbit(FlapReference(r, f, t.controls), 8000);
    EXPECT_LT(std::abs(fine.beta1c), 5e-10);
    EXPECT_LT(std::abs(fine.beta1s), 5e-10);
    EXPECT_NEAR(fine.thrust / target, 1.0, 1e-8);
    if (mu == 0.0) {
      EXPECT_LT(std::abs(t.controls.theta1c) + std::abs(t.controls.theta1s), 1e-12);
      const FlapReference hover(r, f, t.controls);
      const double beta = hover_coning(hover);
      EXPECT_NEAR(r.blades * hover.loads(0.0, beta, 0.0).thrust / target, 1.0, 1e-10);
      EXPECT_NEAR(t.orbit.beta0, beta, 1e-12);
      continue;
    }
    if (mu > 0.3) continue;  // reverse flow: beyond the closed forms
    const double th0 = t.controls.theta0;
    const double t1s = -(8.0 / 3.0) * mu * (th0 - 0.75 * kLambda) / (1.0 + 1.5 * mu * mu);
    const double b0 = kGamma * (th0 * (1.0 + mu * mu) / 8.0 + mu * t1s / 6.0 - kLambda / 6.0);
    const double t1c = (4.0 / 3.0) * mu * b0 / (1.0 + 0.5 * mu * mu);
    const double bound = 0.01 + 0.3 * mu * mu;
    EXPECT_NEAR(t.controls.theta1s / t1s, 1.0, bound) << mu;
    EXPECT_NEAR(t.controls.theta1c / t1c, 1.0, bound) << mu;
    EXPECT_NEAR(t.orbit.beta0 / b0, 1.0, bound) << mu;
  }
}

// (5) mu = 0.5: the reverse-flow circle (diameter mu R, on the retreating side) covers the
// inboard half of the blade at psi = 270 deg: 10 of the 20 Gauss stations (those at s < 0.5 R,
// |alpha| > 90 deg there), none at psi = 90 deg. The orbit is periodic (1e-12), the 4000- and
// 8000-step orbits agree to 1e-10 (test 2), and the flap stays bounded and smooth: the largest
// |beta| 0.30 rad, the 2nd and 3rd harmonics 2.2e-2 and 2.1e-3 rad.
TEST(FlapReference, ReverseFlowOrbitIsPeriodic) {
  const FlapRotor r = lock8_rotor();
  const FlapReference ref(r, FlapFlight::from_ratios(r, 0.5, kLambda), FlapControls{kTheta0, 0, 0});
  const FlapOrbit o = flap_orbit(ref, 4000);
  EXPECT_LE(o.periodicity, 1e-12);
  const Eigen::Vector2d x270 = o.state_at(ref, 1.5 * M_PI), x90 = o.state_at(ref, 0.5 * M_PI);
  const int reversed = ref.reverse_flow_stations(1.5 * M_PI, x270[0], x270[1]);
  std::printf("mu 0.5: %d stations in reverse flow at psi = 270 deg, %d at 90 deg\n", reversed,
              ref.reverse_flow_stations(0.5 * M_PI, x90[0], x90[1]));
  int inside = 0;
  for (const auto& [s, w] : gauss_legendre(r.stations, 0.0, r.radius)) inside += s < 0.5 * r.radius;
  EXPECT_EQ(reversed, inside);
  EXPECT_EQ(inside, 10);
  EXPECT_EQ(ref.reverse_flow_stations(0.5 * M_PI, x90[0], x90[1]), 0);
  double A = 0.0;
  for (double b : o.beta) A = std::max(A, std::abs(b));
  const auto h2 = o.harmonic(2), h3 = o.harmonic(3);
  std::printf("mu 0.5: beta0 %.6f beta1c %.6f beta1s %.6f, |beta|max %.4f, 2nd %.3e 3rd %.3e\n",
              o.beta0, o.beta1c, o.beta1s, A, std::hypot(h2.first, h2.second),
              std::hypot(h3.first, h3.second));
  EXPECT_NEAR(A, 0.30, 0.01);
  EXPECT_NEAR(std::hypot(h2.first, h2.second), 2.2e-2, 1e-3);
  EXPECT_NEAR(std::hypot(h3.first, h3.second), 2.1e-3, 1e-4);
}

// The case text carries the oracle's numbers (17 digits) under colibri's keys.
TEST(FlapReference, CaseTextHasTheRotor) {
  FlapRotor r = lock8_rotor();
  const FlapFlight f = FlapFlight::from_ratios(r, 0.3, kLambda);
  const std::string text =
      flap_case_yaml(r, f, FlapControls{kTheta0, 0.01, -0.02}, "/tmp/linear.c81",
                     "analysis: march\nspeed: {profile: constant, omega: 30}\n");
  for (const char* key : {"analysis: march", "blades: 3", "collective_deg: 8\n",
                          "rigid_blade: {hinge: flap, hinge_offset: 0.0, length: 5, mass: 60}",
                          "inflow: none", "stations: 20", "forward_velocity: 45",
                          "shaft_tilt_deg: 0", "climb_velocity: 6", "airfoil: /tmp/linear.c81"})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
}
