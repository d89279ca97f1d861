// Pitt-Peters dynamic inflow (aerodynamics issue): after a step in collective, the inflow
// states relax with the time constants of the model's apparent-mass matrix. Closed form for
// a hovering rotor of rigid, untwisted blades with lift slope a (small angles, no tip loss):
//   linearized rows  rho A R M_k vdot_k + (d(momentum)/dv_k - d(forcing)/dv_k) v_k = 0,
//   uniform:  tau_0 = R M_0 / (4 v_0 + sigma a Omega R / 4),      M_0 = 8/(3 pi),
//   cyclic:   tau_c = R M_c / (v_0 + sigma a Omega R / 16),       M_c = 16/(45 pi),
// (momentum 2 rho A v_0^2 and rho A V_m v_c / 2 with V_m = 2 v_0; blade-element forcing
// dT/dv_0 = -rho A sigma a Omega R / 4 and dT_s/dv_s = -rho A sigma a Omega R / 16).
// Three routes: the time march (fit of the decay), the eigen analysis about the hover
// equilibrium (real roots -1/tau), and the closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/inflow.hpp"
#include "analysis/eigen_analysis.hpp"
#include "hover_cases.hpp"
#include "solve/generalized_alpha.hpp"

using namespace colibri;
using namespace colibri::test;

namespace {

// Decay rate of |x(t) - x_inf| by a log-linear least-squares fit over [t0, t1].
double decay_rate(const std::vector<double>& t, const std::vector<double>& x, double x_inf,
                  double t0, double t1) {
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    const double y = std::log(std::abs(x[i] - x_inf));
    n += 1;
    st += t[i];
    sy += y;
    stt += t[i] * t[i];
    sty += t[i] * y;
  }
  return -(n * sty - st * sy) / (n * stt - st * st);
}

TEST(PittPeters, StepInCollectiveRelaxesWithTheApparentMassTimeConstants) {
  HoverRotor h;
  h.inflow = "pitt_peters";
  h.collective = 8.0 * M_PI / 180.0;
  h.elements = 6;
  h.stations = 3;
  // Equilibrium before the step (7.8 deg) and after it (8 deg).
  HoverRotor before = h;
  before.collective = 7.8 * M_PI / 180.0;
  const Solved s0 = solve(hover_case(before), h.omega, 0);
  ASSERT_TRUE(s0.status.converged) << s0.status.message;
  Solved s1 = solve(hover_case(h), h.omega, 0);
  ASSERT_TRUE(s1.status.converged) << s1.status.message;
  const RotorModel& rotor = *s1.rotor;
  ASSERT_EQ(rotor.inflow_states.size(), 3u);
  const double v0_before = s0.state.scalars[0].q, v0 = s1.state.scalars[0].q;
  EXPECT_NEAR(s1.state.scalars[1].q, 0.0, 1e-9 * v0) << "no cyclic inflow in hover";
  EXPECT_NEAR(s1.state.scalars[2].q, 0.0, 1e-9 * v0);

  // Steady hover is momentum theory: the uniform-inflow model gives the same v_0.
  HoverRotor u = h;
  u.inflow = "uniform";
  const Solved su = solve(hover_case(u), h.omega, 0);
  EXPECT_NEAR(su.state.scalars[0].q / v0, 1.0, 1e-9);

  // Closed-form time constants.
  const double R = h.radius, sigma = h.blades * h.chord / (M_PI * R);
  const double tau0 =
      R * PittPetersInflow::apparent_mass_0 / (4.0 * v0 + sigma * kLiftSlope * h.omega * R / 4.0);
  const double tauc =
      R * PittPetersInflow::apparent_mass_cyclic / (v0 + sigma * kLiftSlope * h.omega * R / 16.0);

  // March: the rigid blades at 8 deg with the inflow of 7.8 deg, and a cyclic disturbance.
  State state = s1.state;
  state.scalars[0].q = v0_before;
  state.scalars[1].q = 0.05 * v0;
  state.scalars[2].q = -0.03 * v0;
  for (auto& q : state.scalars) q.v = 0.0;
  FunctionSchedule data;
  data.frame = [&rotor, &h](double t) { return hub_motion(rotor, h.omega, h.omega * t); };
  data.load_factor = [](double) { return 1.0; };
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 0.8;
  GeneralizedAlpha integrator(rotor.model, opt);
  ASSERT_TRUE(integrator.initialize(state, data));
  const double dt = tau0 / 100.0;
  std::vector<double> t, a0, as, ac;
  while (state.time < 4.0 * tau0) {
    const StepStatus st = integrator.step(state, dt, data);
    ASSERT_TRUE(st.converged) << st.message;
    t.push_back(state.time);
    a0.push_back(state.scalars[0].q);
    as.push_back(state.scalars[1].q);
    ac.push_back(state.scalars[2].q);
  }
  // The cyclic states are carried in the rotating frame H: the tilt of the inflow plane
  // turns backwards at Omega while it decays; its magnitude decays at 1/tau_c.
  std::vector<double> tilt(as.size());
  for (size_t i = 0; i < as.size(); ++i) tilt[i] = std::hypot(as[i], ac[i]);
  const double rate0 = decay_rate(t, a0, v0, 0.5 * tau0, 3.0 * tau0);
  const double rates = decay_rate(t, tilt, 0.0, 0.5 * tauc, 3.0 * tauc);
  std::printf("tau_0: closed form %.5f s, march %.5f s; tau_c: closed form %.5f s, march %.5f s\n",
              tau0, 1.0 / rate0, tauc, 1.0 / rates);
  // Small-angle closed form against the exact geometry of the model: within 2 %.
  EXPECT_NEAR(rate0 * tau0, 1.0, 0.02);
  EXPECT_NEAR(rates * tauc, 1.0, 0.02);

  // Eigen analysis about the equilibrium, in H: the uniform root is real, -1/tau_0; the
  // cyclic pair, fixed in F, is seen in H as -1/tau_c +- i Omega (the stiff blades' modes
  // are far above).
  Assembler assembler(rotor.model);
  EigenSpec e;
  e.modes = 6;
  const std::vector<Mode> modes = eigen_modes(rotor, s1.state, linearize(assembler, s1.state), e);
  double real_root = 0.0;
  const Mode* cyclic = nullptr;
  for (const Mode& m : modes) {
    if (m.imag == 0.0 && m.real < 0.0 && real_root == 0.0) real_root = -m.real;
    if (m.imag > 0.5 * h.omega && m.imag < 1.5 * h.omega && m.damping_ratio > 0.2) cyclic = &m;
  }
  ASSERT_GT(real_root, 0.0);
  ASSERT_NE(cyclic, nullptr);
  std::printf("eigen: uniform root %.5f 1/s; cyclic pair %.5f +- %.5f i 1/s\n", real_root,
              cyclic->real, cyclic->imag);
  EXPECT_NEAR(real_root / rate0, 1.0, 5e-3);
  EXPECT_NEAR(-cyclic->real / rates, 1.0, 5e-3);
  EXPECT_NEAR(cyclic->imag / h.omega, 1.0, 5e-3);
  EXPECT_EQ(cyclic->label, "inflow");
}

}  // namespace
