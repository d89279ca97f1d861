// Structural damping of the finite-volume beam (issue 18, item 5) against the classical
// results for viscous damping proportional to the stiffness:
// - the eigen analysis of the non-rotating uniform cantilever (Wright et al. 1982 beam,
//   in vacuum) with D_v = (2 zeta / omega_ref) D gives every mode the damping ratio
//   zeta_k = zeta omega_k / omega_ref and leaves |s_k| at the undamped omega_k: at rest and
//   unstressed the damping matrix is exactly (2 zeta / omega_ref) K (both are A R D B), so
//   M s^2 + alpha K s + K = 0 has s^2 + alpha omega_k^2 s + omega_k^2 = 0 for each mode;
// - a damping matrix on the flap curvature alone damps the flap modes only, with
//   zeta_k = c omega_k / (2 EI_flap) up to the shear share of the modal strain energy;
// - a time march of the damped free vibration (generalized-alpha at rho_inf = 1, which
//   adds no numerical damping) decays at the eigen analysis' rate -Re(s);
// - cases/hover_elastic_rotor_damped.yaml: 1 % at the lag frequency raises the lag modes'
//   damping of the 4-blade hover rotor by the numbers its header states.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "analysis/run_case.hpp"
#include "beam_cases.hpp"
#include "io/case_reader.hpp"
#include "solve/generalized_alpha.hpp"
#include "time_response.hpp"

using namespace colibri;

TEST(StructuralDamping, CantileverModalDampingIsTheRatioTimesFrequencyOverReference) {
  // zeta = 1 % at the first flap frequency; the six lowest modes (flap and lag 1-3, up to
  // 62 rad/s: zeta_k up to 0.18). Overdamped high modes leave a real root near
  // omega_ref / (2 zeta) = 176 rad/s, far above them. The relation is exact for the
  // discrete model; the tolerances (1e-8 on |s|, 1e-7 on zeta) are the eigensolver's: its
  // 1e-12 residual on the balanced pencil leaves ~1e-10 rad/s in Re(s) (measured 7.7e-9
  // relative in zeta_1).
  const CaseSpec plain = test::uniform_case(test::wright_beam(16));
  const test::Solved undamped = test::solve(plain, 0.0, 6);
  ASSERT_TRUE(undamped.status.converged);
  ASSERT_EQ(undamped.modes.size(), 6u);
  const double zeta = 0.01, omega_ref = undamped.modes[0].frequency;
  CaseSpec spec = plain;
  spec.rotor.blade.damping_ratio = zeta;
  spec.rotor.blade.damping_frequency = omega_ref;
  const test::Solved damped = test::solve(spec, 0.0, 6);
  ASSERT_TRUE(damped.status.converged);
  ASSERT_EQ(damped.modes.size(), 6u);
  for (size_t k = 0; k < 6; ++k) {
    const Mode& u = undamped.modes[k];
    const Mode& d = damped.modes[k];
    SCOPED_TRACE("mode " + std::to_string(k + 1) + " (" + u.label + ", " +
                 std::to_string(u.frequency) + " rad/s)");
    EXPECT_EQ(d.label, u.label);
    EXPECT_LT(std::abs(u.damping_ratio), 1e-10);
    EXPECT_NEAR(d.frequency / u.frequency, 1.0, 1e-8);
    const double expected = zeta * u.frequency / omega_ref;
    std::printf("mode %zu %s: %.6f rad/s (undamped %.6f), zeta %.10e, expected %.10e\n", k + 1,
                d.label.c_str(), d.frequency, u.frequency, d.damping_ratio, expected);
    EXPECT_NEAR(d.damping_ratio / expected, 1.0, 1e-7) << "found " << d.damping_ratio;
  }
  // The reference mode itself has the ratio given.
  EXPECT_NEAR(damped.modes[0].damping_ratio, zeta, 1e-10);
}

TEST(StructuralDamping, FlapCurvatureDampingMatrixDampsTheFlapModesOnly) {
  // D_v = c e5 e5^T (kappa2: flap bending), c = 2e5 N m^2 s: flap mode k gets
  // zeta_k = c omega_k / (2 EI_flap) times its share of bending in the modal strain energy,
  // 1 - (EI / GA) k_k^2 with k_k the mode's wavenumber (the shear share: 6e-5 for flap 3;
  // measured 4.6e-6, 3.2e-5, 7.7e-5 below the ratio for flap 1-3); lag modes stay
  // undamped. Overdamped high flap modes leave real roots near EI / c = 500 rad/s.
  // Tolerance 2e-4.
  const CaseSpec plain = test::uniform_case(test::wright_beam(16));
  CaseSpec spec = plain;
  const double c = 2e5, EI = 1e8;
  spec.rotor.blade.sections[0].damping(4, 4) = c;
  const test::Solved damped = test::solve(spec, 0.0, 6);
  ASSERT_TRUE(damped.status.converged);
  ASSERT_EQ(damped.modes.size(), 6u);
  int flaps = 0;
  for (const Mode& m : damped.modes) {
    SCOPED_TRACE(m.label + " at " + std::to_string(m.frequency) + " rad/s");
    if (m.label == "flap") {
      ++flaps;
      const double expected = c * m.frequency / (2.0 * EI);
      std::printf("flap curvature damping: %.4f rad/s, zeta %.8e, c w / (2 EI) %.8e\n", m.frequency,
                  m.damping_ratio, expected);
      EXPECT_NEAR(m.damping_ratio / expected, 1.0, 2e-4);
    } else {
      EXPECT_EQ(m.label, "lag");
      EXPECT_LT(std::abs(m.damping_ratio), 1e-10);
    }
  }
  EXPECT_EQ(flaps, 3);
}

TEST(StructuralDamping, DampedFreeVibrationDecaysAtTheEigenRate) {
  // Start on the first flap mode (tip 1 mm, at rest), zeta = 2 % at its frequency, march at
  // rho_inf = 1 (the trapezoidal rule: no numerical damping, a relative error of
  // (omega h)^2 / 12 = 2e-5 in the roots at 400 steps per period) over 12 periods; the peaks
  // of the tip flap are fitted by least squares in ln|peak| against time. Tolerance 3e-4
  // relative on the decay rate (the scheme's 2e-5, peak interpolation and the fit; measured
  // 5.9e-5).
  CaseSpec spec = test::uniform_case(test::wright_beam(8));
  const test::Solved undamped = test::solve(spec, 0.0, 2);
  ASSERT_TRUE(undamped.status.converged);
  const double zeta = 0.02, omega_ref = undamped.modes[0].frequency;
  spec.rotor.blade.damping_ratio = zeta;
  spec.rotor.blade.damping_frequency = omega_ref;
  test::Solved s = test::solve(spec, 0.0, 2);
  ASSERT_TRUE(s.status.converged);
  const Mode* flap = test::first_mode(s.modes, "flap");
  ASSERT_NE(flap, nullptr);
  const double rate = -flap->real;
  EXPECT_NEAR(rate, zeta * omega_ref, 1e-9 * omega_ref);
  const Model& model = s.rotor->model;
  const int tip = s.rotor->blades[0].nodes.back();
  State state = s.state;
  const double z0 = state.nodes[static_cast<size_t>(tip)].x.z();
  model.retract(state, test::mode_vector(model, *flap, tip, 1e-3));
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  GeneralizedAlpha integrator(model, opt);
  const FunctionSchedule data = test::constant_speed(*s.rotor, 0.0);
  ASSERT_TRUE(integrator.initialize(state, data));
  const double period = 2.0 * M_PI / flap->imag;
  const double h = period / 400.0;
  // Peaks of |z - z0| by a parabola through three samples.
  std::vector<double> times, logs;
  double z_m2 = 0.0, z_m1 = state.nodes[static_cast<size_t>(tip)].x.z() - z0;
  for (int n = 0; n < 12 * 400; ++n) {
    ASSERT_TRUE(integrator.step(state, h, data).converged) << "step " << n;
    const double z = state.nodes[static_cast<size_t>(tip)].x.z() - z0;
    if (n >= 1 && std::abs(z_m1) > std::abs(z_m2) && std::abs(z_m1) >= std::abs(z)) {
      const double a = 0.5 * (z_m2 + z) - z_m1, b = 0.5 * (z - z_m2);
      const double x = -b / (2.0 * a);  // offset of the vertex from the middle sample, in steps
      times.push_back(state.time - h + x * h);
      logs.push_back(std::log(std::abs(z_m1 + b * x + a * x * x)));
    }
    z_m2 = z_m1;
    z_m1 = z;
  }
  ASSERT_GE(times.size(), 20u);
  // Least squares: ln|peak| = c0 - rate t (skip the first half period, the start).
  double st = 0, sl = 0, stt = 0, stl = 0;
  int n = 0;
  for (size_t i = 1; i < times.size(); ++i, ++n) {
    st += times[i];
    sl += logs[i];
    stt += times[i] * times[i];
    stl += times[i] * logs[i];
  }
  const double slope = (n * stl - st * sl) / (n * stt - st * st);
  std::printf("decay rate: march %.8f 1/s, eigen %.8f 1/s (%zu peaks)\n", -slope, rate,
              times.size());
  EXPECT_NEAR(-slope / rate, 1.0, 3e-4) << "march " << -slope << " 1/s, eigen " << rate << " 1/s";
}

TEST(StructuralDamping, HoverCaseRaisesTheLagModesDampingByItsStatedNumbers) {
  // cases/hover_elastic_rotor_damped.yaml against cases/hover_elastic_rotor.yaml: the same
  // equilibrium (the viscous loads vanish at rest in H), the lag modes' damping ratios of
  // the header, within 1e-3 relative (they are stated to 3-4 digits).
  const Results undamped = run_case(read_case("cases/hover_elastic_rotor.yaml"), nullptr);
  const Results damped = run_case(read_case("cases/hover_elastic_rotor_damped.yaml"), nullptr);
  ASSERT_EQ(undamped.points.size(), 1u);
  ASSERT_EQ(damped.points.size(), 1u);
  const SweepPoint& u = undamped.points[0];
  const SweepPoint& d = damped.points[0];
  ASSERT_TRUE(u.equilibrium.converged);
  ASSERT_TRUE(d.equilibrium.converged);
  EXPECT_NEAR(d.equilibrium.thrust / u.equilibrium.thrust, 1.0, 1e-12);
  EXPECT_NEAR(d.equilibrium.thrust, 30321.4, 0.05);
  ASSERT_EQ(u.modes.size(), 12u);
  ASSERT_EQ(d.modes.size(), 12u);
  const double before[3] = {0.00879, 0.02418, 0.9189}, after[3] = {0.01702, 0.03259, 0.9201};
  const size_t mode[3] = {4, 5, 0};  // mode 5, modes 6-8, mode 1 (0-based)
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(u.modes[mode[i]].damping_ratio / before[i], 1.0, 1e-3) << "mode " << mode[i] + 1;
    EXPECT_NEAR(d.modes[mode[i]].damping_ratio / after[i], 1.0, 1e-3) << "mode " << mode[i] + 1;
  }
  for (size_t k = 4; k < 8; ++k) {
    EXPECT_NEAR(d.modes[k].frequency, u.modes[k].frequency, 0.02) << "mode " << k + 1;
    EXPECT_GT(d.modes[k].damping_ratio - u.modes[k].damping_ratio, 0.0080) << "mode " << k + 1;
    EXPECT_LT(d.modes[k].damping_ratio - u.modes[k].damping_ratio, 0.0090) << "mode " << k + 1;
  }
}
