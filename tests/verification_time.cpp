// The generalized-alpha integrator on the rotating cantilever:
// - the frequency of a small free vibration (fit of the time response, zero crossings)
//   agrees with the eigen analysis of the same model within 1e-4 relative;
// - the observed order of accuracy in displacement is at least 1.9 for a large-amplitude
//   (nonlinear) rotating free vibration, over four step sizes (0.01 s / 2^j, 85 to 680 steps
//   per flap period), against SUNDIALS IDA at rtol 1e-11, for rho_inf 0, 0.5, 0.8; the
//   error is the largest over 16 instants of the flap displacement (the unresolved axial
//   vibration the launch excites, about 1e-6 m, is not the scheme's truncation error).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "beam_cases.hpp"
#include "time_response.hpp"
#include "solve/generalized_alpha.hpp"
#include "solve/ida_integrator.hpp"

using namespace colibri;

TEST(GeneralizedAlpha, SmallFreeVibrationMatchesEigenFrequency) {
  const double omega = 6.0;
  const CaseSpec spec = test::uniform_case(test::wright_beam(8));
  test::Solved s = test::solve(spec, omega, 4);
  ASSERT_TRUE(s.status.converged);
  const Mode* flap = test::first_mode(s.modes, "flap");
  ASSERT_NE(flap, nullptr);
  // Start on the mode shape (phase-aligned real vector), tip amplitude 1 mm.
  const Model& model = s.rotor->model;
  const int tip = s.rotor->blades[0].nodes.back();
  const Eigen::VectorXd dq = test::mode_vector(model, *flap, tip, 1e-3);
  State state = s.state;
  const double z0 = state.nodes[static_cast<size_t>(tip)].x.z();
  model.retract(state, dq);
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  GeneralizedAlpha integrator(model, opt);
  const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
  ASSERT_TRUE(integrator.initialize(state, data));
  const double period = 2.0 * M_PI / flap->frequency;
  const double h = period / 400.0;
  const test::CrossingFrequency fit = test::crossing_frequency(
      integrator, state, data, h, 4000,
      [tip, z0](const State& st) { return st.nodes[static_cast<size_t>(tip)].x.z() - z0; });
  ASSERT_TRUE(fit.ok) << fit.message;
  ASSERT_GE(fit.crossings, 10);
  const double measured = fit.frequency;
  EXPECT_NEAR(measured / flap->frequency - 1.0, 0.0, 1e-4)
      << "eigen " << flap->frequency << " rad/s, time response " << measured << " rad/s";
}

TEST(GeneralizedAlpha, SecondOrderInDisplacementForNonlinearFreeVibration) {
  // Launched from the hover equilibrium with a flap-mode velocity of 10 m/s at the tip (an
  // amplitude of about 4 % of the span): smooth data, so the error is the scheme's own and
  // not that of unresolved axial or shear modes a released point load would excite.
  const double omega = 6.0;
  test::Solved s = test::solve(test::uniform_case(test::wright_beam(4)), omega, 4);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Mode* flap = test::first_mode(s.modes, "flap");
  ASSERT_NE(flap, nullptr);
  const Model& model = s.rotor->model;
  const int tip = s.rotor->blades[0].nodes.back();
  const Eigen::VectorXd v0 = test::mode_vector(model, *flap, tip, 10.0);
  State start = s.state;
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    start.nodes[i].v = v0.segment<3>(k);
    start.nodes[i].w = v0.segment<3>(k + 3);
  }
  // Reference: SUNDIALS IDA (variable order and step) at tight tolerances.
  Eigen::VectorXd reference(16);
  {
    const FunctionSchedule inputs = test::constant_speed(*s.rotor, omega);
    IdaIntegrator ida(model, inputs, 1e-11, 1e-12);
    ASSERT_TRUE(ida.initialize(start)) << ida.message();
    State out = start;
    for (int k = 0; k < 16; ++k) {
      ASSERT_TRUE(ida.advance(0.04 * (k + 1), out)) << ida.message();
      reference[k] = out.nodes[static_cast<size_t>(tip)].x.z();
    }
    {
      const IdaStatistics st = ida.statistics();
      std::printf("IDA reference: %ld steps, %ld residuals, %ld Jacobians, last order %d\n",
                  st.steps, st.residual_evaluations, st.jacobian_evaluations, st.last_order);
    }
  }
  for (double rho : {0.0, 0.5, 0.8}) {
    // The flap displacement of the tip at t = 0.04 k s (k = 1..16), the common samples of
    // every step size; the error is the largest over them (one instant alone can sit where
    // the phase error crosses zero).
    auto run = [&](double h) {
      State state = start;
      GeneralizedAlphaOptions opt;
      opt.rho_inf = rho;
      opt.tolerance = 1e-13;
      GeneralizedAlpha integrator(model, opt);
      const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
      EXPECT_TRUE(integrator.initialize(state, data));
      const int per_sample = static_cast<int>(std::lround(0.04 / h));
      Eigen::VectorXd z(16);
      for (int k = 0; k < 16; ++k) {
        for (int n = 0; n < per_sample; ++n) EXPECT_TRUE(integrator.step(state, h, data).converged);
        z[k] = state.nodes[static_cast<size_t>(tip)].x.z();
      }
      return z;
    };
    EXPECT_GT((reference.array() - s.state.nodes[static_cast<size_t>(tip)].x.z()).abs().maxCoeff(),
              0.5);  // the motion is large
    double err[4];
    for (int j = 0; j < 4; ++j)
      err[j] = (run(0.01 / (1 << j)) - reference).lpNorm<Eigen::Infinity>();
    for (int j = 0; j < 3; ++j)
      EXPECT_GE(std::log2(err[j] / err[j + 1]), 1.9) << "errors " << err[j] << " " << err[j + 1];
    // Two routes, one answer: at a 256 times finer step the two integrators agree.
    if (rho == 0.8) {
      EXPECT_LT((run(0.01 / 256.0) - reference).lpNorm<Eigen::Infinity>(), 1e-7);
    }
    std::printf("rho_inf %.1f: max tip flap errors at h = 0.01/2^j: %.3e %.3e %.3e %.3e m\n", rho,
                err[0], err[1], err[2], err[3]);
  }
}
