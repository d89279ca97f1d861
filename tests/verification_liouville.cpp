// Liouville's formula on the Floquet analysis of the rigid flapping blade (issue 18,
// acceptance "Liouville", and item 6: det(Phi) against exp(integral of tr A)).
//
// The blade of tests/flap_reference.hpp, alone on the hub (one blade: one flap dof beta,
// hinge at e = 0, uniform rod, the linear drag-free test airfoil, no inflow model; the
// inflow ratio lambda through the freestream), theta0 = 8 deg, lambda = 0.04, Lock number
// gamma = 6 and 12, mu = 0, 0.3, 0.6, 1.0; the orbit by Newton shooting on the
// generalized-alpha map (rho_inf 0.9, analysis/periodic_orbit.hpp), the monodromy Phi of
// that map over the revolution (propagate_along_orbit, as floquet_point forms it), and
// tr A = -C/M from the model's own damping and mass blocks along the orbit
// (analysis/liouville.hpp).
//
// Which multipliers are physical. y = (q, v, vdot, a) has 4 entries per dof, and the map has
// 2 physical multipliers per dof (exp(s T) to the scheme's accuracy) and 2 of the scheme's:
// vdot_{n+1} is a function of (q, v)_{n+1}, so one is exactly 0; the other comes from the
// algorithmic acceleration, (1 - alpha_m) a_{n+1} + alpha_m a_n = ..., a root
// -alpha_m / (1 - alpha_m) = -8/11 per step at rho_inf 0.9, (8/11)^N < 1e-24 over a
// revolution of N >= 180 steps. Both sit at the rounding level of the eigensolver
// (measured <= 8e-18 in the scaled monodromy). The rule (floquet_point's): multipliers with
// |z| < 1e-6 are the scheme's; checked here with the gap stated (physical ones >= 1.0e-3
// measured, the smallest at gamma = 12, mu = 1; at gamma = 12, mu >= 0.3 the flap pair has
// split into two real negative multipliers).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "analysis/liouville.hpp"
#include "analysis/periodic_orbit.hpp"
#include "analysis/periodic_point.hpp"
#include "flap_reference.hpp"
#include "hover_cases.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "solve/generalized_alpha.hpp"
#include "solve/newton.hpp"

using namespace colibri;
using namespace colibri::test;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kTheta0 = 8.0 * kDeg, kLambda = 0.04;
constexpr double kParasitic = 1e-6;  // floquet_point's rule

// One blade of the reference's rotor at Lock number gamma, built from its case text, with
// the orbit's first guess (the axial-flight equilibrium, as the periodic analysis makes it).
struct BladeCase {
  FlapRotor blade;
  CaseSpec spec;
  std::unique_ptr<RotorModel> rotor;
  OperatingPoint op;
  OrbitStart guess;
  double period() const { return 2.0 * M_PI / op.omega; }
};

std::unique_ptr<BladeCase> blade_case(double gamma, double mu, double lambda, double theta0) {
  auto c = std::make_unique<BladeCase>();
  c->blade.blades = 1;
  c->blade.set_lock_number(gamma);
  const FlapFlight flight = FlapFlight::from_ratios(c->blade, mu, lambda);
  std::ostringstream block;
  block.precision(17);
  block << "analysis: periodic\nomega: " << c->blade.omega << "\n";
  std::string text = flap_case_yaml(c->blade, flight, FlapControls{theta0, 0.0, 0.0},
                                    airfoil_file(0.0), block.str());
  for (const char* key : {"  cyclic_cos_deg: 0\n", "  cyclic_sin_deg: 0\n"})
    text.erase(text.find(key), std::string(key).size());
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("colibri_liouville_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  {
    std::ofstream out(path);
    out << text;
  }
  c->spec = read_case(path);
  std::filesystem::remove(path);
  c->rotor = build_rotor_model(c->spec);
  c->op = case_operating_point(c->spec);
  NewtonSolver newton(c->rotor->model);
  PointWorkspace workspace{newton};
  const WarmStart rest(operating_state(*c->rotor, c->op), 0.0, 0.0);
  Equilibrium frozen;
  std::string message;
  EXPECT_TRUE(orbit_guess(c->spec, *c->rotor, c->op, rest, workspace, c->guess, frozen, message))
      << message;
  return c;
}

ShootingOptions options_at(const BladeCase& c, int steps) {
  ShootingOptions o = shooting_options(c.spec.periodic);
  o.steps_per_revolution = steps;
  return o;
}

PeriodicOrbit orbit_at(const BladeCase& c, int steps) {
  ShootingWorkspace ws;
  PeriodicOrbit orbit = solve_periodic_orbit(*c.rotor, c.op, c.guess, options_at(c, steps), ws);
  EXPECT_TRUE(orbit.converged) << orbit.message;
  return orbit;
}

// The monodromy's eigenvalues, largest modulus first. Computed with v scaled by h and
// vdot, a by h^2 (docs/formulation.md, step transition: unscaled, the blocks differ by 1e7).
std::vector<std::complex<double>> multipliers(const BladeCase& c, const PeriodicOrbit& orbit,
                                              int steps) {
  const Eigen::Index n = c.rotor->model.dof_count();
  Eigen::MatrixXd Phi;
  std::string message;
  EXPECT_TRUE(propagate_along_orbit(*c.rotor, c.op, orbit.start, options_at(c, steps),
                                    Eigen::MatrixXd::Identity(4 * n, 4 * n), Phi, nullptr, message))
      << message;
  const double h = c.period() / steps;
  Eigen::VectorXd S(4 * n);
  S << Eigen::VectorXd::Ones(n), Eigen::VectorXd::Constant(n, h),
      Eigen::VectorXd::Constant(2 * n, h * h);
  const Eigen::MatrixXd scaled = S.asDiagonal() * Phi * S.cwiseInverse().asDiagonal();
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(scaled).eigenvalues();
  std::vector<std::complex<double>> out(z.data(), z.data() + z.size());
  std::sort(out.begin(), out.end(), [](std::complex<double> a, std::complex<double> b) {
    return std::abs(a) > std::abs(b);
  });
  return out;
}

// int_0^T tr A dt along the orbit's samples, `refine` instants per step.
double trace_integral(const BladeCase& c, const PeriodicOrbit& orbit, int refine) {
  LiouvilleTrace trace(c.rotor->model);
  double value = 0.0;
  std::string message;
  EXPECT_TRUE(trace.integral(orbit.states, c.period(), SteadySchedule(*c.rotor, c.op), refine, value,
                             message))
      << message;
  return value;
}

// int_0^T tr(A^3) dt along the orbit's samples (the leading error term below).
double cubed_trace_integral(const BladeCase& c, const PeriodicOrbit& orbit) {
  LiouvilleTrace trace(c.rotor->model);
  Eigen::MatrixXd A;
  const size_t N = orbit.states.size() - 1;
  double sum = 0.0;
  for (size_t k = 0; k < N; ++k) {
    EXPECT_TRUE(trace.first_order_matrix(orbit.states[k], A));
    sum += (A * A * A).trace();
  }
  return sum * c.period() / static_cast<double>(N);
}

double flap_amplitude(const BladeCase& c, const PeriodicOrbit& orbit) {
  const int beta = c.rotor->blades[0].coordinate;
  double a = 0.0;
  for (const State& s : orbit.states)
    a = std::max(a, std::abs(s.scalars[static_cast<size_t>(beta)].q));
  return a;
}

// The small-angle error of the trace integral against the classical -pi gamma / 4.
double small_angle_error(double integral, double gamma) {
  return integral / (-M_PI * gamma / 4.0) - 1.0;
}

}  // namespace

// The rule's grounds: the step transition of one step from the orbit's start (the factor the
// monodromy multiplies N of) has the two physical roots near 1 (exp(s h)) and the scheme's
// two at 0 (measured <= 4e-16) and -alpha_m / (1 - alpha_m) = -8/11 (rho_inf 0.9) up to
// O(h^2) (measured 2.1e-4 .. 2.5e-4 off at 180 steps, 5.4e-5 .. 6.1e-5 at 720; asserted
// 5e-4, 1.5e-4), on the orbits of gamma = 12 at mu = 0 and 1; over a revolution these give
// the multipliers of |z| <= 8e-18 below.
TEST(Liouville, TheSchemesRootsOfOneStepAreZeroAndMinusEightElevenths) {
  for (const double mu : {0.0, 1.0}) {
    const auto c = blade_case(12.0, mu, kLambda, kTheta0);
    for (const int N : {180, 720}) {
      const PeriodicOrbit orbit = orbit_at(*c, N);
      const ShootingOptions o = options_at(*c, N);
      GeneralizedAlphaOptions ga;
      ga.rho_inf = o.rho_inf;
      ga.tolerance = o.step_tolerance;
      ga.max_iterations = 40;
      GeneralizedAlpha integrator(c->rotor->model, ga);
      const SteadySchedule inputs(*c->rotor, c->op);
      State state = orbit.start.state;
      state.time = 0.0;
      inputs.set(0.0, state);
      integrator.set_algorithmic_state(orbit.start.accelerations, orbit.start.algorithmic);
      const double h = c->period() / N;
      ASSERT_TRUE(integrator.step(state, h, inputs).converged);
      const Eigen::Index n = c->rotor->model.dof_count();
      Eigen::MatrixXd T;
      ASSERT_TRUE(
          integrator.apply_last_step_transition(state, Eigen::MatrixXd::Identity(4 * n, 4 * n), T));
      Eigen::VectorXd S(4 * n);
      S << Eigen::VectorXd::Ones(n), Eigen::VectorXd::Constant(n, h),
          Eigen::VectorXd::Constant(2 * n, h * h);
      const Eigen::VectorXcd z =
          Eigen::EigenSolver<Eigen::MatrixXd>(S.asDiagonal() * T * S.cwiseInverse().asDiagonal())
              .eigenvalues();
      std::vector<std::complex<double>> r(z.data(), z.data() + z.size());
      std::sort(r.begin(), r.end(), [](std::complex<double> a, std::complex<double> b) {
        return std::abs(a) > std::abs(b);
      });
      std::printf("mu %.1f N %d: one step's roots %.6f%+.6fi, %.6f%+.6fi, %.6f%+.6fi, %.1e\n", mu,
                  N, r[0].real(), r[0].imag(), r[1].real(), r[1].imag(), r[2].real(), r[2].imag(),
                  std::abs(r[3]));
      EXPECT_NEAR(std::abs(r[1]), 1.0, 0.1);
      EXPECT_NEAR(r[2].real(), -8.0 / 11.0, N == 180 ? 5e-4 : 1.5e-4) << "mu " << mu << " N " << N;
      EXPECT_EQ(r[2].imag(), 0.0);
      EXPECT_LE(std::abs(r[3]), 1e-12);
    }
  }
}

// The product P of the two physical multipliers against exp(I), I = int tr A dt along the
// continuous orbit, at N = 180, 360, 720 steps per revolution.
// - I: the trace integral along the orbit of 2880 and 5760 steps (tr A at 8 instants per
//   step, quintic Hermite states between the samples), Richardson-extrapolated in h^2;
//   measured |I(5760) - I| <= 6e-7.
// - Acceptance: |P(720) - exp(I)| <= 1e-6 (measured 4.0e-8 .. 6.9e-7 at gamma = 6, where
//   P ~ 9e-3 .. 1.1e-2; 1.6e-9 .. 1.0e-7 at gamma = 12, P ~ 9e-5 .. 2.9e-4). In relative
//   terms e(N) = ln P(N) - I: |e(720)| = 3.5e-6 .. 3.5e-4, asserted <= 5e-4.
// - The error in three parts, each measured and asserted:
//   scheme:   ln P - I_N, I_N the trace integral sampled at the N steps of the N-step orbit
//             (the linearization the scheme steps through). The trapezoidal rule's det of
//             one step, det(I + h A_n / 2) / det(I - h A_{n+1} / 2), gives over a revolution
//             ln P - I_N = (h^2 / 12) int tr(A^3) dt + O(h^4) (the h^2 tr(A^2) terms
//             telescope); generalized-alpha at rho_inf 0.9 has that leading term within
//             0.1 .. 2.6 % (all points and N); asserted within 4 %.
//   orbit:    I_N(8) - I, the N-step orbit's own error, second order (asserted 2 +- 0.1
//             where it is not zero: in hover the orbit is the coning at every N).
//   sampling: I_N(1) - I_N(8), tr A sampled at the steps rather than resolved: not smooth in
//             N where a blade station crosses the reverse-flow boundary within a step
//             (measured up to 1.7e-4 at 180 steps and 2.0e-5 at 720, gamma = 12, mu = 1);
//             asserted |.| <= 3e-5 at 720.
//   The product of the multipliers has all three (its own sampling of A is the first sum).
// - Second order of the total, observed order log2(e(N) / e(2N)) = 2 +- 0.1, at every point
//   but one: at gamma = 6, mu = 1 the scheme's and the orbit's h^2 terms cancel (+2.34e-4
//   and -2.35e-4 at 180 steps; asserted: their sum within 2 % of either, measured 0.4 ..
//   1.5 %), and what is left is the sampling part (+1.2e-5, -1.8e-5, +3.5e-6), whose order
//   means nothing. A trace 0.1 % off would move ln P - I by 1e-3 |I| = 5e-3 .. 9e-3, over
//   ten times the largest e(720) (tried: tr A scaled by 1.001 fails 3 of the 4 tests). A
//   wrong damping block of the model itself enters the step transitions and tr A alike, so
//   Liouville does not see it: the hover test below, against the derived damping, does.
TEST(Liouville, ProductOfThePhysicalMultipliersConvergesToTheTraceIntegralAtSecondOrder) {
  const int steps[3] = {180, 360, 720};
  for (const double gamma : {6.0, 12.0})
    for (const double mu : {0.0, 0.3, 0.6, 1.0}) {
      const std::string where = "gamma " + std::to_string(gamma) + " mu " + std::to_string(mu);
      const auto c = blade_case(gamma, mu, kLambda, kTheta0);
      const double I2880 = trace_integral(*c, orbit_at(*c, 2880), 8);
      const double I5760 = trace_integral(*c, orbit_at(*c, 5760), 8);
      const double I = (4.0 * I5760 - I2880) / 3.0;
      EXPECT_LE(std::abs(I5760 - I), 1e-6) << where;
      double e[3], scheme[3], orbit_part[3], sampling[3];
      double amplitude = 0.0;
      for (int i = 0; i < 3; ++i) {
        const int N = steps[i];
        const PeriodicOrbit orbit = orbit_at(*c, N);
        amplitude = flap_amplitude(*c, orbit);
        const std::vector<std::complex<double>> z = multipliers(*c, orbit, N);
        ASSERT_EQ(z.size(), 4u);
        // Two physical, two of the scheme's, well apart on either side of the rule's 1e-6.
        EXPECT_GE(std::abs(z[1]), 1e-4) << where << " N " << N;
        EXPECT_LE(std::abs(z[2]), 1e-12) << where << " N " << N;
        EXPECT_EQ(std::count_if(z.begin(), z.end(),
                                [](std::complex<double> x) { return std::abs(x) >= kParasitic; }),
                  2);
        const std::complex<double> product = z[0] * z[1];
        EXPECT_LE(std::abs(product.imag()), 1e-14 * std::abs(product));  // a pair or two reals
        const double P = product.real();
        const double I1 = trace_integral(*c, orbit, 1), I8 = trace_integral(*c, orbit, 8);
        const double h = c->period() / N;
        const double leading = h * h / 12.0 * cubed_trace_integral(*c, orbit);
        e[i] = std::log(P) - I;
        scheme[i] = std::log(P) - I1;
        orbit_part[i] = I8 - I;
        sampling[i] = I1 - I8;
        std::printf(
            "gamma %4.1f mu %.1f N %3d: z %.6f%+.6fi, %.6f%+.6fi (scheme's %.1e); P "
            "%.10e, |P - exp(I)| %.2e, ln P - I %+.3e = scheme %+.4e (h^2/12 int tr A^3 "
            "%+.4e, ratio %.4f) + orbit %+.3e + sampling %+.3e\n",
            gamma, mu, N, z[0].real(), z[0].imag(), z[1].real(), z[1].imag(), std::abs(z[2]), P,
            std::abs(P - std::exp(I)), e[i], scheme[i], leading, scheme[i] / leading, orbit_part[i],
            sampling[i]);
        EXPECT_NEAR(scheme[i] / leading, 1.0, 0.04) << where << " N " << N;
        if (N == 720) {
          EXPECT_LE(std::abs(P - std::exp(I)), 1e-6) << where;
          EXPECT_LE(std::abs(e[i]), 5e-4) << where;
          EXPECT_LE(std::abs(sampling[i]), 3e-5) << where;
        }
      }
      const double order1 = std::log2(e[0] / e[1]), order2 = std::log2(e[1] / e[2]);
      std::printf(
          "gamma %4.1f mu %.1f: I %.10f (I(5760) - I %.1e; classical %.10f); observed "
          "orders %.3f %.3f; orbit part's %.3f %.3f; max |beta| %.4f rad\n",
          gamma, mu, I, I5760 - I, -M_PI * gamma / 4.0, order1, order2,
          std::log2(orbit_part[0] / orbit_part[1]), std::log2(orbit_part[1] / orbit_part[2]),
          amplitude);
      if (std::abs(orbit_part[0]) < 1e-9) {  // hover: the orbit does not depend on N
        EXPECT_EQ(mu, 0.0);
      } else {
        EXPECT_NEAR(std::log2(orbit_part[0] / orbit_part[1]), 2.0, 0.1) << where;
        EXPECT_NEAR(std::log2(orbit_part[1] / orbit_part[2]), 2.0, 0.1) << where;
      }
      if (gamma == 6.0 && mu == 1.0) {  // the two h^2 terms cancel (see above)
        for (int i = 0; i < 3; ++i)
          EXPECT_LE(std::abs(scheme[i] + orbit_part[i]), 0.02 * std::abs(scheme[i])) << where;
      } else {
        EXPECT_NEAR(order1, 2.0, 0.1) << where;
        EXPECT_NEAR(order2, 2.0, 0.1) << where;
      }
    }
}

// Against the classical exp(-pi gamma / 4), hover. The small-angle flap equation
// beta'' + (gamma / 8) beta' + beta = ... (' = d/psi) has int tr A = -pi gamma / 4 exactly.
// The model's damping, derived for this blade from its strip aerodynamics
// (docs/formulation.md, rigid-blade strip aerodynamics) at the hover coning beta0 (e = 0, no
// drag, the lift linear below 90 deg): at a station s the tangential air speed is
// U_t = Omega s cos(beta0), the normal one w_n = -v cos(beta0) (v = lambda Omega R), the
// inflow angle phi = atan(v / (Omega s)), alpha = theta0 - phi, and
//   C = (rho a c / 2) Omega cos(beta0) sum_i w_i s_i^3 [cos(phi_i) - sin(phi_i)(theta0 - phi_i)],
//   int tr A dt = -(2 pi / Omega) C / I = -(pi gamma / R^4) cos(beta0) sum_i (...),
// over the model's 20 Gauss stations. The model's trace integral equals it within 1e-12
// relative (measured 4e-15: the table's Akima spline reproduces the linear lift exactly
// there). Its small-angle error is, to leading order,
//   eps = lambda^2 - (4/3) lambda theta0 - beta0^2 / 2
// (cos phi - sin phi (theta0 - phi) = 1 + phi^2/2 - phi theta0 + ..., integrated with the
// weight 4 x^3; cos beta0 = 1 - beta0^2 / 2): -0.794 % and -1.417 % at gamma = 6 and 12,
// measured -0.793 % and -1.410 %; asserted within 2 % of eps (the higher orders: the root
// stations, where phi is not small).
TEST(Liouville, InHoverTheTraceIntegralIsTheDerivedFiniteAngleValueNearTheClassical) {
  for (const double gamma : {6.0, 12.0}) {
    const auto c = blade_case(gamma, 0.0, kLambda, kTheta0);
    const PeriodicOrbit orbit = orbit_at(*c, 180);
    const double I = trace_integral(*c, orbit, 1);
    const double beta0 =
        orbit.states[0].scalars[static_cast<size_t>(c->rotor->blades[0].coordinate)].q;
    const double R = c->blade.radius;
    double sum = 0.0;
    for (const auto& [s, w] : gauss_legendre(c->blade.stations, 0.0, R)) {
      const double phi = std::atan(kLambda * R / s);
      sum += w * s * s * s * (std::cos(phi) - std::sin(phi) * (kTheta0 - phi));
    }
    const double derived = -M_PI * c->blade.lock_number() / std::pow(R, 4) * std::cos(beta0) * sum;
    const double eps = small_angle_error(I, gamma);
    const double leading = kLambda * kLambda - 4.0 / 3.0 * kLambda * kTheta0 - 0.5 * beta0 * beta0;
    std::printf(
        "hover gamma %4.1f: beta0 %.6f rad; int tr A %.12f, derived %.12f (%.1e "
        "relative), classical %.12f; small-angle error %+.4e, leading order %+.4e\n",
        gamma, beta0, I, derived, I / derived - 1.0, -M_PI * gamma / 4.0, eps, leading);
    EXPECT_NEAR(I / derived, 1.0, 1e-12);
    EXPECT_NEAR(eps, leading, 0.02 * std::abs(eps));
    for (const State& s : orbit.states)  // the hover orbit is the coning itself
      EXPECT_NEAR(s.scalars[static_cast<size_t>(c->rotor->blades[0].coordinate)].q, beta0, 1e-9);
  }
}

// Against the classical exp(-pi gamma / 4), forward flight. The small-angle flap equation
// (Johnson, Helicopter Theory, sec. 5.3, the lift continued through reverse flow as
// u_T u_P) has the damping (gamma / 8)(1 + (4/3) mu sin psi): its integral is again
// pi gamma / 4 at every mu, reverse flow included. The model's finite-angle kinematics
// (cos beta, the inflow and pitch angles not small, the flow angle through 90 deg about the
// reverse-flow boundary u_T = 0) differ from it by the small-angle error
// eps = int tr A / (-pi gamma / 4) - 1, which vanishes with the angles: theta0 and lambda
// scaled by s (the flapping, linear in them, with them). Measured at 720 steps (8 instants
// per step for tr A):
//   s = 1 (theta0 8 deg, lambda 0.04):  gamma 6:  -7.9e-3, -7.6e-3, +7.3e-4, -5.2e-2
//                                       gamma 12: -1.4e-2, -1.6e-2, -1.9e-2, -1.36e-1
//   (mu = 0, 0.3, 0.6, 1.0; max |beta| 0.06 .. 0.72 rad at gamma = 6, 0.13 .. 1.01 rad at
//   gamma = 12: at mu = 1 no angle is small)
//   s = 1/8: every |eps| <= 9.1e-4.
// Asserted: |eps| <= 0.025 (mu <= 0.6) and 0.15 (mu = 1) at s = 1; at mu <= 0.3 second order
// in the angles, eps(1/4) / eps(1/8) = 4 +- 0.02 (measured 3.998 .. 4.000); at mu >= 0.6
// slower in this range of s (the band about u_T = 0 where the flow angles are large is not
// in its asymptotic range; at mu = 1 eps changes sign between s = 1/2 and 1/4), so there
// |eps(1/8)| <= 0.7 |eps(1/4)| (measured <= 0.64) and, everywhere, |eps(1/8)| <= 1e-3.
TEST(Liouville, InForwardFlightTheTraceIntegralTendsToTheClassicalAsTheAnglesVanish) {
  for (const double gamma : {6.0, 12.0})
    for (const double mu : {0.0, 0.3, 0.6, 1.0}) {
      double eps[3];
      const double scales[3] = {1.0, 0.25, 0.125};
      for (int i = 0; i < 3; ++i) {
        const auto c = blade_case(gamma, mu, kLambda * scales[i], kTheta0 * scales[i]);
        eps[i] = small_angle_error(trace_integral(*c, orbit_at(*c, 720), 8), gamma);
      }
      std::printf(
          "gamma %4.1f mu %.1f: small-angle error %+.4e (s = 1), %+.4e (1/4), %+.4e "
          "(1/8); ratio %.4f\n",
          gamma, mu, eps[0], eps[1], eps[2], eps[1] / eps[2]);
      EXPECT_LE(std::abs(eps[0]), mu < 0.7 ? 0.025 : 0.15) << "gamma " << gamma << " mu " << mu;
      EXPECT_LE(std::abs(eps[2]), 1e-3) << "gamma " << gamma << " mu " << mu;
      if (mu < 0.5)
        EXPECT_NEAR(eps[1] / eps[2], 4.0, 0.02) << "gamma " << gamma << " mu " << mu;
      else
        EXPECT_LE(std::abs(eps[2]), 0.7 * std::abs(eps[1])) << "gamma " << gamma << " mu " << mu;
    }
}

// What the formula does not cover is refused, naming the unknown: elastic blades (node
// rotations: their kinematics add a block to A) and a rigid blade with uniform inflow (an
// algebraic state).
TEST(Liouville, ModelsBeyondSecondOrderCoordinatesAreRefused) {
  HoverRotor h;
  h.elements = 2;
  const std::unique_ptr<RotorModel> elastic = build_rotor_model(hover_case(h));
  const std::string why = LiouvilleTrace::refusal(elastic->model);
  std::printf("elastic: %s\n", why.c_str());
  EXPECT_NE(why.find("is a node"), std::string::npos) << why;
  EXPECT_THROW(LiouvilleTrace{elastic->model}, std::invalid_argument);

  const auto rigid = blade_case(6.0, 0.0, kLambda, kTheta0);
  EXPECT_EQ(LiouvilleTrace::refusal(rigid->rotor->model), "");
  CaseSpec inflow = rigid->spec;
  inflow.aero.inflow = "uniform";
  const std::unique_ptr<RotorModel> with_inflow = build_rotor_model(inflow);
  const std::string why2 = LiouvilleTrace::refusal(with_inflow->model);
  std::printf("uniform inflow: %s\n", why2.c_str());
  EXPECT_NE(why2.find("scalar '"), std::string::npos) << why2;
  EXPECT_THROW(LiouvilleTrace{with_inflow->model}, std::invalid_argument);
}
