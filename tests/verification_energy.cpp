// Energy of an unconstrained flexible beam tumbling in space (no hub rotation, no loads):
// with rho_inf = 1 (no numerical dissipation) the total energy stays within 0.1 % over 1000
// steps; with rho_inf < 1 it ends lower and rises above its start by at most 5e-5 E
// (measured 2.3e-5 at rho_inf 0.8, 0 at 0.5). Step to step it is not monotone (single
// steps gain up to 7.6e-5 E at dt = 0.01 s), for two reasons this file measures:
// - generalized-alpha makes an algorithmic energy decay, not the physical one: a small
//   twist vibration, a symmetric linear system, keeps its energy to 1e-15 at rho_inf 1 but
//   gains up to 2.7e-3 E0 in one step at rho_inf 0.8 (SmallTwistVibrationRisesWithTheScheme);
// - the finite-volume beam conserves no energy of the form add_energy measures in bending:
//   its bending stiffness is not symmetric even straight and linear (18 % antisymmetric for
//   one 10 m element, 4.5 % for one of eight; FiniteVolumeBendingStiffnessIsNotSymmetric),
//   so a small bending vibration gains 4.3e-3 E0 in one step at rho_inf 1, and in large
//   motion its loads do work around a closed loop of deformations
//   (FiniteVolumeBeamLoadsHaveNoPotential). No time scheme could make that energy monotone.
// Forcing the bound by a constraint on each step (a damping load whose multiplier makes
// E_{n+1} = E_n, after Kuhl and Ramm) was tried: monotone to 1e-12, but first order
// (observed 1.0 to 1.5) with 5 to 25 times the position error, so it is not in the code
// (docs/formulation.md, known limits). The tumbling is sensitive: Newton paths that differ at
// the solver's tolerance move the peaks (the factorization-reuse policy moved 0.8's from 0
// to 2.3e-5). Linear and angular momentum drift are reported.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "rotor/operating_point.hpp"
#include "beam_cases.hpp"
#include "math/rotation.hpp"
#include "solve/generalized_alpha.hpp"
#include "structure/finite_volume_beam.hpp"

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

FunctionSchedule still_frame() {
  FunctionSchedule data;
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
  const FunctionSchedule data = still_frame();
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

namespace {

// A small free vibration of the tumbling test's beam at rest: velocity amplitude [m/s],
// bending (flap and lag with shear, stretch, twist) or only twist (the first free-free
// torsion mode's shape, about 70 rad/s: omega h = 0.7). Returns the largest rise of the
// energy in one of 1000 steps of 0.01 s and the final energy, relative to E0.
std::array<double, 2> small_vibration(const Model& model, double length, double rho,
                                      double amplitude, bool bending) {
  State state = model.reference_state();
  for (auto& n : state.nodes) {
    const double s = n.x.x() / length;
    if (bending) {
      n.v = amplitude *
            Vec3(std::cos(7.0 * s), std::sin(3.0 * s), std::sin(M_PI * s) + std::cos(11.0 * s));
      n.w = amplitude * Vec3(std::sin(5.0 * s), 0.3 * s, -0.2 * s) / length;
    } else {
      n.w = amplitude * Vec3(std::cos(M_PI * s), 0.0, 0.0) / length;
    }
  }
  const FunctionSchedule data = still_frame();
  GeneralizedAlphaOptions opt;
  opt.rho_inf = rho;
  opt.tolerance = 1e-12;
  GeneralizedAlpha integrator(model, opt);
  EXPECT_TRUE(integrator.initialize(state, data));
  const EnergyBalance e0 = balance(model, state);
  const double E0 = e0.kinetic + e0.strain;
  double previous = E0, max_rise = -1.0;
  for (int n = 0; n < 1000; ++n) {
    EXPECT_TRUE(integrator.step(state, 0.01, data).converged);
    const EnergyBalance e = balance(model, state);
    const double E = e.kinetic + e.strain;
    max_rise = std::max(max_rise, (E - previous) / E0);
    previous = E;
  }
  return {max_rise, previous / E0};
}

}  // namespace

// Generalized-alpha's own part. In stretch and twist the straight finite-volume beam is
// the gradient of its energy form (FiniteVolumeBeam::add_energy), a symmetric linear
// system: at rho_inf = 1 (the trapezoidal rule, which conserves such a system's energy)
// a twist vibration keeps its energy to rounding (measured 8e-16 per step), while at
// rho_inf 0.8 and 0.5 single steps gain up to 2.71e-3 E0 and 1.26e-3 E0, the same fraction
// at amplitudes 1e-3 and 1e-1 m/s: generalized-alpha makes an algorithmic energy decay, not
// the physical one (a single oscillator at omega h = 1 and rho_inf 0.8 gains up to 5.2e-3
// of its energy in one step, depending on its phase). The energy still falls over the run
// (to 0.74 E0 and 1.2e-3 E0).
TEST(Energy, SmallTwistVibrationRisesWithTheScheme) {
  const test::UniformBeam beam = tumbling_beam();
  const auto rotor = build_rotor_model(test::uniform_case(beam));
  for (double rho : {1.0, 0.8, 0.5}) {
    const std::array<double, 2> small = small_vibration(rotor->model, beam.length, rho, 1e-3, false);
    const std::array<double, 2> large = small_vibration(rotor->model, beam.length, rho, 1e-1, false);
    std::printf("twist, rho_inf %.1f: largest rise in one step %.3e E0 (amplitude 1e-3 m/s), "
                "%.3e E0 (1e-1 m/s); final %.4f, %.4f E0\n",
                rho, small[0], large[0], small[1], large[1]);
    if (rho == 1.0) {
      EXPECT_LT(small[0], 1e-12);
      EXPECT_NEAR(small[1], 1.0, 1e-10);
    } else {
      EXPECT_GT(small[0], 1e-4);
      EXPECT_NEAR(large[0] / small[0], 1.0, 1e-2);  // linear: the scheme, not the beam
      EXPECT_LT(small[1], 0.99);
    }
  }
}

// The finite-volume beam's own part, already in the linear regime. In bending the straight
// beam's stiffness is not symmetric (the shear force's arm in the moment balance of each
// node's volume): the antisymmetric part is 18 % of the stiffness of one 10 m element,
// 4.5 % of an element of the 8-element beam (falling with the element length). Its own
// dynamics then do not conserve the energy add_energy measures: a small bending vibration
// at rho_inf = 1, where the trapezoidal rule would keep a symmetric system's energy
// exactly, gains up to 4.27e-3 E0 in one step, the same at 1e-6 and 1e-2 m/s.
TEST(Energy, FiniteVolumeBendingStiffnessIsNotSymmetric) {
  test::UniformBeam beam = tumbling_beam();
  for (int elements : {1, 8}) {
    beam.elements = elements;
    const auto rotor = build_rotor_model(test::uniform_case(beam));
    const Element* element = nullptr;
    for (const auto& e : rotor->model.elements())
      if (e->node_count() == 3) element = e.get();
    ASSERT_NE(element, nullptr);
    const State s = operating_state(*rotor, rotor->case_point);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(18);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(18, 18);
    Eigen::Ref<Eigen::MatrixXd> K_ref(K);
    element->add(s, r, &K_ref, JacobianCoefficients{1.0, 0.0, 0.0});
    // Stretch (x) and twist (phi_x) rows and columns: symmetric; the rest: not.
    Eigen::MatrixXd K_axial(6, 6);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) K_axial(i, j) = K(3 * i, 3 * j);
    const double axial = (K_axial - K_axial.transpose()).norm() / K_axial.norm();
    const double all = (K - K.transpose()).norm() / K.norm();
    std::printf("%d element(s): antisymmetric part of the element stiffness %.3e (stretch and "
                "twist %.1e)\n", elements, all, axial);
    EXPECT_LT(axial, 1e-12);
    EXPECT_GT(all, elements == 1 ? 0.1 : 0.02);
  }
  beam.elements = 8;
  const auto rotor = build_rotor_model(test::uniform_case(beam));
  const std::array<double, 2> small = small_vibration(rotor->model, beam.length, 1.0, 1e-6, true);
  const std::array<double, 2> large = small_vibration(rotor->model, beam.length, 1.0, 1e-2, true);
  std::printf("bending, rho_inf 1: largest rise in one step %.3e E0 (1e-6 m/s), %.3e E0 "
              "(1e-2 m/s)\n", small[0], large[0]);
  EXPECT_GT(small[0], 1e-3);
  EXPECT_NEAR(large[0] / small[0], 1.0, 3e-2);
}

namespace {

// The element's nodes on a curve of flap curvature a with twist 0.6 a and lag curvature b
// [1/m], unstretched and unsheared: R(s) = exp(s k), k = (0.6 a, -a, b) in H, x' = R e_x.
State curved_configuration(const State& base, double a, double b) {
  const Vec3 k(0.6 * a, -a, b);
  State s = base;
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const double arc = base.nodes[i].x.x() - base.nodes.front().x.x();
    // x(arc) = integral of exp(sigma k) e_x, by Simpson's rule on 400 intervals.
    Vec3 x = Vec3::Zero();
    const int m = 400;
    for (int j = 0; j <= m; ++j) {
      const double w = (j == 0 || j == m) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
      x += w * (exp_so3(arc * j / m * k) * Vec3::UnitX());
    }
    s.nodes[i].x = base.nodes.front().x + x * arc / (3.0 * m);
    s.nodes[i].R = retract(base.nodes[i].R, arc * k);
  }
  return s;
}

// Work of loads on the element's nodes around a closed loop in configuration space: a
// rectangle in the two curvature amplitudes (a, b) of curved_configuration, in `steps`
// pieces per edge, trapezoidal in the loads, the increments taken as exact differences
// (dx, log(R_{k+1} R_k^T)). For loads that are a gradient the result falls as steps^-2; returns it with the work of
// the first edge (a scale).
struct LoopWork {
  double loop, edge;
};
template <class Loads>
LoopWork loop_work(const State& base, int steps, const Loads& loads) {
  const double A = 0.03, B = 0.02;  // curvature amplitudes [1/m]
  auto configuration = [&](double a, double b) { return curved_configuration(base, a, b); };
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

// The finite-volume beam has no potential at all in bending: its internal loads do work
// around a closed loop of deformations. A single 10 m element bent and twisted by up to
// 0.3 rad (curvatures to 0.03 1/m, no stretch or shear but the interpolation's), loops of
// 100, 200, 400 pieces per edge: the loop work is 5.2081, 5.2093, 5.2096 J, 13 % of an
// edge's work (40.18 J), while the gradient of its own strain-energy form (finite
// differences, the control) gives -1.6e-3, -4.1e-4, -1.0e-4 J, falling as pieces^-2.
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
  for (int i = 0; i < 3; ++i) ASSERT_EQ(element->node(i), i);  // local node i is node i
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
  {
    // What the loop deforms: strains at the far corner (nu: stretch and shear, kappa).
    const auto* fvb = dynamic_cast<const FiniteVolumeBeam*>(element);
    ASSERT_NE(fvb, nullptr);
    const State corner = curved_configuration(base, 0.03, 0.02);
    for (int g = 0; g < 2; ++g) {
      const Vec6 e = fvb->evaluate(corner, g).strain;
      std::printf("corner, point %d: nu (%.2e, %.2e, %.2e), kappa (%.2e, %.2e, %.2e) 1/m\n", g,
                  e[0], e[1], e[2], e[3], e[4], e[5]);
    }
  }
  // Converged and far from zero: more than 5 % of an edge's work, stable to 1e-3.
  EXPECT_GT(std::abs(fv[2].loop), 0.05 * fv[2].edge);
  EXPECT_NEAR(fv[2].loop / fv[1].loop, 1.0, 1e-3);
  // The control is at the path-integration error, and falls about 4x per halving.
  EXPECT_LT(std::abs(control[2].loop), 1e-3 * std::abs(fv[2].loop));
  EXPECT_GT(std::abs(control[1].loop / control[2].loop), 3.0);
}
