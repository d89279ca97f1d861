// Energy of an unconstrained flexible beam tumbling in space (no hub rotation, no loads):
// with rho_inf = 1 (no numerical dissipation) the total energy stays within 0.1 % over 1000
// steps; with rho_inf < 1 it ends lower and rises above its start by at most 5e-5 E
// (measured 2.3e-5 at rho_inf 0.8, 0 at 0.5). Step to step it is not monotone: the
// generalized-alpha scheme is energy-decaying for linear problems only, and the
// finite-volume beam's internal forces are not the gradient of a potential (its stiffness
// is not symmetric off the linear straight case), so no scheme can make this energy an
// exact Lyapunov function; single steps gain up to 9e-5 E (dt = 0.01 s; 5e-6 at 0.0025 s,
// so O(dt^2)). The tumbling is sensitive: Newton paths that differ at the solver's
// tolerance move these peaks (the factorization-reuse policy moved 0.8's from 0 to
// 2.3e-5). Linear and angular momentum drift are reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "beam_cases.hpp"
#include "solve/generalized_alpha.hpp"

using namespace colibri;

namespace {

EnergyBalance balance(const Model& model, const State& s) {
  EnergyBalance b;
  for (const auto& e : model.elements()) e->add_energy(s, b);
  return b;
}

}  // namespace

TEST(Energy, TumblingFreeBeam) {
  test::UniformBeam beam;
  beam.length = 10.0;
  beam.mass = 10.0;
  beam.EI_flap = 1e4;
  beam.EI_lag = 2e4;
  beam.GJ = 1e4;
  beam.EA = beam.GA = 1e7;
  beam.inertia_polar = 0.2;
  beam.inertia_flap = beam.inertia_lag = 0.1;
  beam.elements = 8;
  beam.root = "free";
  const CaseSpec spec = test::uniform_case(beam);
  const auto rotor = build_rotor_model(spec);
  const Model& model = rotor->model;
  State start = model.reference_state();
  // Tumbling about an oblique axis through the root, with a flap bending velocity on top.
  const Vec3 spin(0.3, 0.5, 2.0);
  for (size_t i = 0; i < start.nodes.size(); ++i) {
    NodeState& n = start.nodes[i];
    const double s = n.x.x() / beam.length;
    n.w = spin;
    n.v = spin.cross(n.x) + Vec3(0.0, 0.0, 2.0 * std::sin(M_PI * s));
  }
  TimeData data;
  data.frame = [](double) { return HubFrameMotion{}; };
  data.load_factor = [](double) { return 0.0; };
  for (double rho : {1.0, 0.8, 0.5}) {
    State state = start;
    GeneralizedAlphaOptions opt;
    opt.rho_inf = rho;
    opt.tolerance = 1e-12;
    GeneralizedAlpha integrator(model, opt);
    ASSERT_TRUE(integrator.initialize(state, data));
    const EnergyBalance e0 = balance(model, state);
    const double E0 = e0.kinetic + e0.strain;
    double max_dev = 0.0, max_above = 0.0, max_rise = 0.0, previous = E0, L_drift = 0.0,
           P_drift = 0.0;
    for (int n = 0; n < 1000; ++n) {
      ASSERT_TRUE(integrator.step(state, 0.01, data).converged) << "step " << n;
      const EnergyBalance e = balance(model, state);
      const double E = e.kinetic + e.strain;
      max_dev = std::max(max_dev, std::abs(E - E0) / E0);
      max_above = std::max(max_above, (E - E0) / E0);
      max_rise = std::max(max_rise, (E - previous) / E0);
      previous = E;
      L_drift = std::max(
          L_drift, (e.angular_momentum - e0.angular_momentum).norm() / e0.angular_momentum.norm());
      P_drift = std::max(
          P_drift, (e.linear_momentum - e0.linear_momentum).norm() / e0.linear_momentum.norm());
    }
    const EnergyBalance e_end = balance(model, state);
    const double E_end = e_end.kinetic + e_end.strain;
    std::printf(
        "rho_inf %.1f: energy %.6e J, max |E - E0|/E0 %.3e, max (E - E0)/E0 %.3e, largest "
        "rise in one step %.3e, final %.3e; angular momentum drift %.3e, linear %.3e\n",
        rho, E0, max_dev, max_above, max_rise, E_end / E0 - 1.0, L_drift, P_drift);
    if (rho == 1.0) {
      EXPECT_LT(max_dev, 1e-3);
    } else {
      // At most 5e-5 above the start (measured 2.3e-5, 0), and lower at the end.
      EXPECT_LT(max_above, 5e-5);
      EXPECT_LT(E_end, E0);
    }
  }
}
