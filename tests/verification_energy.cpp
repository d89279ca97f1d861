// Energy of an unconstrained flexible beam tumbling in space (no hub rotation, no loads):
// with rho_inf = 1 (no numerical dissipation) the total energy stays within 0.1 % over 1000
// steps; with rho_inf < 1 it ends lower and rises above its start by at most 5e-5 E
// (measured 2.3e-5 at rho_inf 0.8, 0 at 0.5). Step to step it is not monotone, for two
// reasons this file measures:
// - generalized-alpha makes its algorithmic energy decay, not the physical one: even a
//   small (linear) vibration gains up to 2e-3 E0 in one step at omega h near 1
//   (SmallFreeVibrationRisesLinearly);
// - the finite-volume beam's internal loads are not the gradient of any potential off the
//   straight linear case: they do work around a closed loop of deformations
//   (FiniteVolumeBeamLoadsHaveNoPotential), and step-converged (dt 6.25e-4 s, rho_inf 1)
//   the tumbling beam's energy still wanders by 3.5e-5 E, so no time scheme could make it
//   an exact Lyapunov function.
// Here single steps gain up to 7.6e-5 E (dt = 0.01 s). Forcing the bound by a constraint on
// each step (a damping load whose multiplier makes E_{n+1} = E_n, after Kuhl and Ramm) was
// tried: monotone to 1e-12, but first order (observed 1.0 to 1.5) with 5 to 25 times the
// position error, so it is not in the code (docs/formulation.md, known limits). The tumbling
// is sensitive: Newton paths that differ at the solver's tolerance move these peaks (the
// factorization-reuse policy moved 0.8's from 0 to 2.3e-5). Linear and angular momentum
// drift are reported.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "beam_cases.hpp"
#include "math/rotation.hpp"
#include "solve/generalized_alpha.hpp"

using namespace colibri;

namespace {

EnergyBalance balance(const Model& model, const State& s) {
  EnergyBalance b;
  for (const auto& e : model.elements()) e->add_energy(s, b);
  return b;
}

test::UniformBeam tumbling_beam() {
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
  return beam;
}

// Tumbling about an oblique axis through the root, with a flap bending velocity on top.
State tumbling_start(const Model& model, double length) {
  State start = model.reference_state();
  const Vec3 spin(0.3, 0.5, 2.0);
  for (size_t i = 0; i < start.nodes.size(); ++i) {
    NodeState& n = start.nodes[i];
    const double s = n.x.x() / length;
    n.w = spin;
    n.v = spin.cross(n.x) + Vec3(0.0, 0.0, 2.0 * std::sin(M_PI * s));
  }
  return start;
}

TimeData still_frame() {
  TimeData data;
  data.frame = [](double) { return HubFrameMotion{}; };
  data.load_factor = [](double) { return 0.0; };
  return data;
}

}  // namespace

TEST(Energy, TumblingFreeBeam) {
  const test::UniformBeam beam = tumbling_beam();
  const CaseSpec spec = test::uniform_case(beam);
  const auto rotor = build_rotor_model(spec);
  const Model& model = rotor->model;
  const State start = tumbling_start(model, beam.length);
  const TimeData data = still_frame();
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
        rho, E0, max_dev, max_above, max_rise,
        E_end / E0 - 1.0, L_drift, P_drift);
    if (rho == 1.0) {
      EXPECT_LT(max_dev, 1e-3);
    } else {
      // At most 5e-5 above the start (measured 2.3e-5, 0), and lower at the end.
      EXPECT_LT(max_above, 5e-5);
      EXPECT_LT(E_end, E0);
    }
  }
}

// Why the energy of the plain scheme rises in single steps even where nothing is nonlinear:
// generalized-alpha makes its algorithmic energy decay, not the physical one. A small free
// vibration about the straight unstressed beam (where the finite-volume beam is the gradient
// of its energy, FiniteVolumeBeam::add_energy) rises by the same fraction in one step at
// velocity amplitudes 1e-6 and 1e-2 m/s (measured 2.08e-3 E0 at rho_inf 0.8, 1.30e-3 at 0.5,
// dt = 0.01 s): the scheme's linear behaviour on the modes near omega h = 1 (a single
// oscillator at omega h = 1 and rho_inf 0.8 gains 1.7e-3 E0 in one step), while the energy
// falls over the run (to 0.71 E0 and 0.64 E0).
TEST(Energy, SmallFreeVibrationRisesLinearly) {
  const test::UniformBeam beam = tumbling_beam();
  const CaseSpec spec = test::uniform_case(beam);
  const auto rotor = build_rotor_model(spec);
  const Model& model = rotor->model;
  const TimeData data = still_frame();
  for (double rho : {0.8, 0.5}) {
    std::array<double, 2> rise{};
    for (size_t k = 0; k < 2; ++k) {
      const double amplitude = k == 0 ? 1e-6 : 1e-2;  // [m/s]
      State state = model.reference_state();
      for (auto& n : state.nodes) {
        const double s = n.x.x() / beam.length;
        n.v = amplitude *
              Vec3(std::cos(7.0 * s), std::sin(3.0 * s), std::sin(M_PI * s) + std::cos(11.0 * s));
        n.w = amplitude * Vec3(std::sin(5.0 * s), 0.3 * s, -0.2 * s) / beam.length;
      }
      GeneralizedAlphaOptions opt;
      opt.rho_inf = rho;
      opt.tolerance = 1e-12;
      GeneralizedAlpha integrator(model, opt);
      ASSERT_TRUE(integrator.initialize(state, data));
      const EnergyBalance e0 = balance(model, state);
      const double E0 = e0.kinetic + e0.strain;
      double previous = E0, max_rise = -1.0;
      for (int n = 0; n < 1000; ++n) {
        ASSERT_TRUE(integrator.step(state, 0.01, data).converged);
        const EnergyBalance e = balance(model, state);
        const double E = e.kinetic + e.strain;
        max_rise = std::max(max_rise, (E - previous) / E0);
        previous = E;
      }
      rise[k] = max_rise;
      std::printf("amplitude %.0e m/s, rho_inf %.1f: largest rise in one step %.3e E0, final "
                  "%.3f E0\n", amplitude, rho, max_rise, previous / E0);
      EXPECT_LT(previous, 0.8 * E0);  // it decays over the run
    }
    // Linear: the same fraction at both amplitudes (within 1 %), and it is there.
    EXPECT_NEAR(rise[1] / rise[0], 1.0, 1e-2);
    EXPECT_GT(rise[0], 1e-4);
  }
}

namespace {

// Work of the element's internal loads (minus its static residual) around a closed loop in
// configuration space: a rectangle in two deformation amplitudes (a, b) from a bent base
// shape, in `steps` pieces per edge, trapezoidal in the loads, the increments taken as
// exact differences (dx, log(R_{k+1} R_k^T)). For loads that are a gradient the result
// falls as steps^-2; returns it with the work of the first edge (a scale).
struct LoopWork {
  double loop, edge;
};
template <class Loads>
LoopWork loop_work(const State& base, int steps, const Loads& loads) {
  const double A = 0.3, B = 0.2;  // deformation amplitudes
  auto configuration = [&](double a, double b) {
    State s = base;
    for (size_t i = 0; i < s.nodes.size(); ++i) {
      const double xi = static_cast<double>(i) / static_cast<double>(s.nodes.size() - 1);
      NodeState& n = s.nodes[i];
      // a: flap bending with twist; b: lag bending with stretch.
      n.x += Vec3(0.05 * b * xi, 0.4 * b * xi * xi, 0.5 * a * xi * xi);
      n.R = retract(n.R, Vec3(0.3 * a * xi, -a * xi, 0.8 * b * xi));
    }
    return s;
  };
  const std::array<std::array<double, 2>, 5> corners = {
      {{0.0, 0.0}, {A, 0.0}, {A, B}, {0.0, B}, {0.0, 0.0}}};
  double loop = 0.0, edge = 0.0;
  for (size_t c = 0; c < 4; ++c) {
    State previous = configuration(corners[c][0], corners[c][1]);
    Eigen::VectorXd f_prev = loads(previous);
    double w = 0.0;
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      const State s = configuration(corners[c][0] + t * (corners[c + 1][0] - corners[c][0]),
                                    corners[c][1] + t * (corners[c + 1][1] - corners[c][1]));
      const Eigen::VectorXd f = loads(s);
      for (size_t i = 0; i < s.nodes.size(); ++i) {
        Vec6 dq;
        dq << s.nodes[i].x - previous.nodes[i].x, difference(previous.nodes[i].R, s.nodes[i].R);
        w += 0.5 * (f + f_prev).segment<6>(static_cast<Eigen::Index>(6 * i)).dot(dq);
      }
      previous = s;
      f_prev = f;
    }
    loop += w;
    if (c == 0) edge = std::abs(w);
  }
  return {loop, edge};
}

}  // namespace

// The finite-volume beam has no potential at all once it bends: its internal loads do work
// around a closed loop of deformations. A single 10 m element bent and twisted by up to
// 0.3 rad, loops of 100, 200, 400 pieces per edge: the loop work is -3616.738 J at every
// refinement, 3.2e-3 of an edge's work (1.125e6 J), while the gradient of its own
// strain-energy form (finite differences, the control) gives 2.9e-3, 7.2e-4, 1.8e-4 J,
// falling as pieces^-2. That is why no time scheme can make the finite-volume energy
// monotone in large motion.
TEST(Energy, FiniteVolumeBeamLoadsHaveNoPotential) {
  test::UniformBeam beam = tumbling_beam();
  beam.elements = 1;
  const CaseSpec spec = test::uniform_case(beam);
  const auto rotor = build_rotor_model(spec);
  const Model& model = rotor->model;
  ASSERT_EQ(model.nodes().size(), 3u);
  const Element* element = nullptr;
  for (const auto& e : model.elements())
    if (e->node_count() == 3) element = e.get();
  ASSERT_NE(element, nullptr);
  const State base = model.reference_state();
  auto internal = [&](const State& s) {  // internal loads on the nodes: minus the residual
    Eigen::VectorXd r = Eigen::VectorXd::Zero(18);
    element->add(s, r, nullptr, JacobianCoefficients{1.0, 0.0, 0.0});
    return Eigen::VectorXd(-r);
  };
  auto strain_energy = [&](const State& s) {
    EnergyBalance b;
    element->add_energy(s, b);
    return b.strain;
  };
  auto minus_gradient = [&](const State& s) {  // -dU/dq by central differences
    Eigen::VectorXd g(18);
    const double d = 1e-6;
    for (int j = 0; j < 18; ++j) {
      State p = s, m = s;
      NodeState &np = p.nodes[static_cast<size_t>(j / 6)], &nm = m.nodes[static_cast<size_t>(j / 6)];
      Vec3 e = Vec3::Zero();
      e[j % 3] = d;
      if (j % 6 < 3) {
        np.x += e;
        nm.x -= e;
      } else {
        np.R = retract(np.R, e);
        nm.R = retract(nm.R, -e);
      }
      g[j] = -(strain_energy(p) - strain_energy(m)) / (2.0 * d);
    }
    return g;
  };
  std::array<LoopWork, 3> fv{}, control{};
  for (int k = 0; k < 3; ++k) {
    const int steps = 100 << k;
    fv[static_cast<size_t>(k)] = loop_work(base, steps, internal);
    control[static_cast<size_t>(k)] = loop_work(base, steps, minus_gradient);
    std::printf("%d pieces per edge: finite-volume loop work %.6e J (edge %.3e J), gradient "
                "of the energy form %.3e J\n",
                steps, fv[static_cast<size_t>(k)].loop, fv[static_cast<size_t>(k)].edge,
                control[static_cast<size_t>(k)].loop);
  }
  // Converged and far from zero: more than 1e-4 of an edge's work, stable to 1 %.
  EXPECT_GT(std::abs(fv[2].loop), 1e-4 * fv[2].edge);
  EXPECT_NEAR(fv[2].loop / fv[1].loop, 1.0, 1e-2);
  // The control is at the path-integration error, and falls about 4x per halving.
  EXPECT_LT(std::abs(control[2].loop), 1e-3 * std::abs(fv[2].loop));
  EXPECT_GT(std::abs(control[1].loop / control[2].loop), 3.0);
}
