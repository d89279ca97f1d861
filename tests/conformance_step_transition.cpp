// The generalized-alpha step transition (GeneralizedAlpha::last_step_transition, what
// Floquet analysis multiplies over a period):
// - against central differences of the step itself, on a rotating cantilever in a large
//   free vibration (rotations of the step away from zero, so the exponential map's tangent
//   matters: with the identity in its place the error is 1.7e-3), for rho_inf 0.8 and 1
//   (measured 6.0e-9, 5.4e-9), and on a blade on flap and lag hinges with a lag spring and
//   damper (joint multipliers: multiplier scalars; 6.1e-10), and on a hover with Pitt-Peters
//   inflow (first-order scalars; 1.1e-6);
// - about the equilibrium of the rotating cantilever at rho_inf = 1 (where the scheme is
//   the trapezoidal rule on the linearized first-order system), its eigenvalues contain the
//   Cayley transform (1 + s h/2)/(1 - s h/2) of every root s of the eigen analysis (the six
//   lowest, measured within 8e-11); applied to a few columns without forming it, it gives
//   the same products;
// - the same two checks with the beam's structural damping (a stiffness-proportional
//   viscous section law): the transition sees the damping as the eigen analysis does.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>

#include "beam_cases.hpp"
#include "hover_cases.hpp"
#include "time_response.hpp"
#include "math/rotation.hpp"
#include "solve/generalized_alpha.hpp"

using namespace colibri;

namespace {

// The integrator state y = (q, v, vdot, a) as the transition orders it; q is not stored
// (it lives on the manifold): differences of states are taken by state_difference.
Eigen::VectorXd velocity_part(const Model& model, const State& s) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.dof_count());
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    v.segment<3>(k) = s.nodes[i].v;
    v.segment<3>(k + 3) = s.nodes[i].w;
  }
  for (size_t i = 0; i < s.scalars.size(); ++i)
    v[model.scalar_dof(static_cast<int>(i))] = s.scalars[i].v;
  return v;
}

// y(b) - y(a) in the tangent space: positions, left rotation differences, scalar values,
// then the vectors.
Eigen::VectorXd state_difference(const Model& model, const State& a, const State& b,
                                 const GeneralizedAlpha& ia, const GeneralizedAlpha& ib) {
  const Eigen::Index n = model.dof_count();
  Eigen::VectorXd d(4 * n);
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    d.segment<3>(k) = b.nodes[i].x - a.nodes[i].x;
    d.segment<3>(k + 3) = difference(a.nodes[i].R, b.nodes[i].R);
  }
  for (size_t i = 0; i < a.scalars.size(); ++i)
    d[model.scalar_dof(static_cast<int>(i))] = b.scalars[i].q - a.scalars[i].q;
  d.segment(n, n) = velocity_part(model, b) - velocity_part(model, a);
  d.segment(2 * n, n) = ib.accelerations() - ia.accelerations();
  d.segment(3 * n, n) = ib.algorithmic_accelerations() - ia.algorithmic_accelerations();
  return d;
}

// y_n + e_j eps applied to (state, vdot, a).
void perturb(const Model& model, State& s, Eigen::VectorXd& vdot, Eigen::VectorXd& a,
             Eigen::Index j, double eps) {
  const Eigen::Index n = model.dof_count();
  const Eigen::Index block = j / n, d = j % n;
  if (block == 2) {
    vdot[d] += eps;
    return;
  }
  if (block == 3) {
    a[d] += eps;
    return;
  }
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0 || d < k || d >= k + 6) continue;
    Vec3 e = Vec3::Zero();
    e[(d - k) % 3] = eps;
    NodeState& node = s.nodes[i];
    if (block == 0) {
      if (d - k < 3) node.x += e;
      else node.R = retract(node.R, e);
    } else {
      if (d - k < 3) node.v += e;
      else node.w += e;
    }
    return;
  }
  for (size_t i = 0; i < s.scalars.size(); ++i)
    if (model.scalar_dof(static_cast<int>(i)) == d) (block == 0 ? s.scalars[i].q : s.scalars[i].v) += eps;
}

// A large free vibration of the 31.623 m rotating cantilever: tip flap velocity 10 m/s with
// some lag and twist (rotations of a step away from zero, where exp's tangent matters).
void set_free_vibration(State& state) {
  for (size_t i = 0; i < state.nodes.size(); ++i) {
    const double xi = state.nodes[i].x.x() / 31.623;
    state.nodes[i].v = Vec3(0.0, 3.0 * xi * xi, 10.0 * xi * xi);
    state.nodes[i].w = Vec3(0.2 * xi, -0.6 * xi, 0.2 * xi);
  }
}

// Central differences of one step of size h from (start, vdot, a) against the transition;
// returns the largest column error relative to the largest entry of the transition.
double transition_error(const Model& model, const FunctionSchedule& data, const State& start,
                        const Eigen::VectorXd& vdot, const Eigen::VectorXd& a, double h,
                        const GeneralizedAlphaOptions& opt, double eps) {
  GeneralizedAlpha integrator(model, opt);
  integrator.set_algorithmic_state(vdot, a);
  State end = start;
  const StepStatus status = integrator.step(end, h, data);
  EXPECT_TRUE(status.converged) << status.message;
  Eigen::MatrixXd Phi;
  EXPECT_TRUE(integrator.last_step_transition(end, Phi));
  const Eigen::Index n = model.dof_count(), m = 4 * n;
  Eigen::MatrixXd Phi_fd(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    State sp = start, sm = start;
    Eigen::VectorXd vp = vdot, vm = vdot, ap = a, am = a;
    perturb(model, sp, vp, ap, j, eps);
    perturb(model, sm, vm, am, j, -eps);
    GeneralizedAlpha ip(model, opt), im(model, opt);
    ip.set_algorithmic_state(vp, ap);
    im.set_algorithmic_state(vm, am);
    const StepStatus stp = ip.step(sp, h, data), stm = im.step(sm, h, data);
    EXPECT_TRUE(stp.converged && stm.converged);
    EXPECT_EQ(stp.substeps + stm.substeps, 2) << "column " << j << ": a step was cut";
    Phi_fd.col(j) = state_difference(model, sm, sp, im, ip) / (2.0 * eps);
  }
  // Each row block (q, v, vdot, a), node and scalar rows apart, relative to its own
  // largest entry (joint reactions are 1e7 N where positions move by metres).
  double worst = 0.0;
  const Eigen::Index nodes = model.node_dof_count();
  for (int b = 0; b < 4; ++b)
    for (int part = 0; part < 2; ++part) {
      const Eigen::Index first = b * n + (part == 0 ? 0 : nodes);
      const Eigen::Index rows = part == 0 ? nodes : n - nodes;
      if (rows == 0) continue;
      const double scale = std::max(Phi.middleRows(first, rows).lpNorm<Eigen::Infinity>(),
                                    Phi_fd.middleRows(first, rows).lpNorm<Eigen::Infinity>());
      if (scale == 0.0) continue;  // both zero: nothing to compare
      worst = std::max(
          worst, (Phi_fd - Phi).middleRows(first, rows).lpNorm<Eigen::Infinity>() / scale);
    }
  return worst;
}

// Marches 5 steps of h from `state` (so that vdot and a are the scheme's own), then checks
// the next step's transition by transition_error.
double marched_transition_error(const Model& model, const FunctionSchedule& data, State state,
                                const GeneralizedAlphaOptions& opt, double h, double eps) {
  GeneralizedAlpha integrator(model, opt);
  EXPECT_TRUE(integrator.initialize(state, data));
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(integrator.step(state, h, data).converged);
  return transition_error(model, data, state, integrator.accelerations(),
                          integrator.algorithmic_accelerations(), h, opt, eps);
}

}  // namespace

TEST(StepTransition, MatchesCentralDifferencesOfTheStep) {
  const double omega = 6.0;
  test::UniformBeam beam = test::wright_beam(3);
  beam.EA = beam.GA = 1e9;  // EA L^2 / EI = 1e4: Newton converges to 1e-13 at rho_inf 1 too
  test::Solved s = test::solve(test::uniform_case(beam), omega, 0);
  ASSERT_TRUE(s.status.converged);
  const Model& model = s.rotor->model;
  const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
  for (double rho : {0.8, 1.0}) {
    // A large free vibration: tip flap velocity 10 m/s with some lag and twist; marched a
    // few steps so that vdot and a are the scheme's own.
    State state = s.state;
    set_free_vibration(state);
    GeneralizedAlphaOptions opt;
    opt.rho_inf = rho;
    opt.tolerance = 1e-13;
    opt.max_iterations = 60;  // to that tolerance with the matrix reused, without cutting
    const double error = marched_transition_error(model, data, state, opt, 0.01, 1e-6);
    std::printf("rho_inf %.1f: transition against central differences %.3e\n", rho, error);
    EXPECT_LT(error, 1e-6);
  }
}

namespace {

// One rho_inf = 1 step of the generalized-alpha scheme about the equilibrium of `spec` at
// omega = 6 rad/s (h = 1/40 of the first mode's period): its transition's eigenvalues are the
// Cayley transforms (1 + h s/2)/(1 - h s/2) of the eigen analysis's roots s (the trapezoidal
// rule's), each within 1e-9; `damped` asks each mode to be damped (zeta > 1e-3). The
// transition is also applied to a few columns without forming it: the same numbers.
void expect_transition_eigenvalues_are_cayley(const CaseSpec& spec, bool damped) {
  const double omega = 6.0;
  test::Solved s = test::solve(spec, omega, 6);
  ASSERT_TRUE(s.status.converged);
  ASSERT_GE(s.modes.size(), 6u);
  const Model& model = s.rotor->model;
  const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  opt.tolerance = 1e-14;
  GeneralizedAlpha integrator(model, opt);
  State state = s.state;
  ASSERT_TRUE(integrator.initialize(state, data));
  const double h = 2.0 * M_PI / s.modes[0].frequency / 40.0;
  Eigen::MatrixXd Phi;
  EXPECT_FALSE(integrator.last_step_transition(state, Phi));  // no step taken yet
  ASSERT_TRUE(integrator.step(state, h, data).converged);
  ASSERT_TRUE(integrator.last_step_transition(state, Phi));
  const Eigen::MatrixXd Y = Eigen::MatrixXd::Random(Phi.cols(), 7);
  Eigen::MatrixXd PhiY;
  ASSERT_TRUE(integrator.apply_last_step_transition(state, Y, PhiY));
  EXPECT_LT((PhiY - Phi * Y).norm(), 1e-10 * (Phi * Y).norm());  // rounding: measured 6e-12
  // Eigenvalues of the transition scaled to like units (v by h, vdot and a by h^2): its
  // blocks differ by up to 1e7, and unscaled the dense eigensolver loses accuracy.
  const Eigen::Index m = Phi.rows() / 4;
  Eigen::VectorXd units(4 * m);
  units << Eigen::VectorXd::Ones(m), Eigen::VectorXd::Constant(m, h),
      Eigen::VectorXd::Constant(2 * m, h * h);
  const Eigen::MatrixXd scaled = units.asDiagonal() * Phi * units.cwiseInverse().asDiagonal();
  const Eigen::VectorXcd mu = Eigen::EigenSolver<Eigen::MatrixXd>(scaled, false).eigenvalues();
  for (const Mode& mode : s.modes) {
    if (damped) {
      EXPECT_GT(mode.damping_ratio, 1e-3) << mode.label;  // damped, not neutral
    }
    const std::complex<double> root(mode.real, mode.imag);
    const std::complex<double> cayley = (1.0 + 0.5 * h * root) / (1.0 - 0.5 * h * root);
    double nearest = 1e300;
    for (Eigen::Index i = 0; i < mu.size(); ++i)
      nearest = std::min(nearest, std::abs(mu[i] - cayley));
    std::printf("%-8s s = %.6f %+.6fi (zeta %.4f): |mu - cayley| = %.3e\n", mode.label.c_str(),
                mode.real, mode.imag, mode.damping_ratio, nearest);
    EXPECT_LT(nearest, 1e-9);
  }
}

}  // namespace

TEST(StepTransition, EigenvaluesAboutEquilibriumAreCayleyOfTheRoots) {
  expect_transition_eigenvalues_are_cayley(test::uniform_case(test::wright_beam(4)), false);
}

// With joints: a blade on flap and lag hinges (revolute joints: their multipliers are
// multiplier scalars, the Newton unknown their value) with a lag spring and damper.
TEST(StepTransition, MatchesCentralDifferencesWithHinges) {
  const double omega = 6.0;
  test::UniformBeam beam = test::wright_beam(2);
  beam.EA = beam.GA = 1e9;
  CaseSpec spec = test::uniform_case(beam);
  HingeSpec flap, lag;
  flap.type = "flap";
  lag.type = "lag";
  lag.spring = 1e6;
  lag.damper = 2e5;
  spec.rotor.blade.hinges = {flap, lag};
  test::Solved s = test::solve(spec, omega, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Model& model = s.rotor->model;
  ASSERT_GT(model.scalars().size(), 0u);
  const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
  State state = s.state;
  for (size_t i = 0; i < state.nodes.size(); ++i) {
    const double xi = state.nodes[i].x.x() / 31.623;
    state.nodes[i].v = Vec3(0.0, 2.0 * xi, 5.0 * xi);
    state.nodes[i].w = Vec3(0.0, -5.0 / 31.623, 2.0 / 31.623);
  }
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 0.8;
  // Tighter tolerances stall at the rounding of the 1e7 N reactions (and the step is cut).
  opt.tolerance = 1e-11;
  opt.max_iterations = 60;
  const double error = marched_transition_error(model, data, state, opt, 0.01, 1e-5);
  std::printf("hinged blade (%zu joint multipliers), rho_inf 0.8: transition against central "
              "differences %.3e\n", model.scalars().size(), error);
  EXPECT_LT(error, 1e-6);
}

// With first-order scalars: a hovering rotor (stiff blades) with strip aerodynamics and
// Pitt-Peters inflow (three inflow states, integrated by the trapezoidal rule inside the
// step), the aerodynamic loads on. Measured 1.1e-6 at eps 1e-5 (5.4e-7 at 1e-4, 1.4e-6 at
// 1e-6: the floor of the differences on the stiff blade, whose Newton tolerance is 5e-12 m).
TEST(StepTransition, MatchesCentralDifferencesWithInflowStates) {
  test::HoverRotor h;
  h.blades = 2;
  h.elements = 2;
  h.stations = 2;
  h.collective = 0.1;
  h.inflow = "pitt_peters";
  const CaseSpec spec = test::hover_case(h);
  test::Solved s = test::solve(spec, h.omega, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Model& model = s.rotor->model;
  ASSERT_EQ(model.scalars().size(), 3u);
  FunctionSchedule data = test::constant_speed(*s.rotor, h.omega);
  data.load_factor = [](double) { return 1.0; };  // the aerodynamic loads on
  State state = s.state;
  for (size_t i = 0; i < state.nodes.size(); ++i) {
    const double xi = state.nodes[i].x.norm() / h.radius;
    state.nodes[i].v = state.nodes[i].R * Vec3(0.0, 0.5 * xi, 2.0 * xi);
  }
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 0.8;
  opt.tolerance = 1e-12;
  opt.max_iterations = 60;
  const double error = marched_transition_error(model, data, state, opt, 0.002, 1e-5);
  std::printf("hover with Pitt-Peters inflow, rho_inf 0.8: transition against central "
              "differences %.3e\n", error);
  EXPECT_LT(error, 5e-6);
}

// With structural damping (the beam's viscous section loads, issue 18 item 5): what Floquet
// multiplies over a period sees the damping as the eigen analysis does.
// - The transition of a step in the large free vibration above, with zeta = 5 % at the
//   first flap frequency, against central differences of the step (the q-dependence of the
//   viscous loads enters here through K at the end of the step);
// - about the equilibrium at rho_inf = 1, the transition's eigenvalues contain the Cayley
//   transform of the damped roots of the eigen analysis.
TEST(StepTransition, MatchesCentralDifferencesWithStructuralDamping) {
  const double omega = 6.0;
  test::UniformBeam beam = test::wright_beam(3);
  beam.EA = beam.GA = 1e9;
  CaseSpec spec = test::uniform_case(beam);
  spec.rotor.blade.damping_ratio = 0.05;
  spec.rotor.blade.damping_frequency = 3.5;
  test::Solved s = test::solve(spec, omega, 0);
  ASSERT_TRUE(s.status.converged);
  const Model& model = s.rotor->model;
  const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
  State state = s.state;
  set_free_vibration(state);
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 0.8;
  opt.tolerance = 1e-13;
  opt.max_iterations = 60;
  const double error = marched_transition_error(model, data, state, opt, 0.01, 1e-6);
  std::printf("structural damping: transition against central differences %.3e\n", error);
  EXPECT_LT(error, 1e-6);
}

TEST(StepTransition, EigenvaluesWithStructuralDampingAreCayleyOfTheDampedRoots) {
  CaseSpec spec = test::uniform_case(test::wright_beam(4));
  spec.rotor.blade.damping_ratio = 0.02;
  spec.rotor.blade.damping_frequency = 7.0;
  expect_transition_eigenvalues_are_cayley(spec, true);
}

// A step the integrator had to cut (with sub-step capture on, as the shooting and Floquet
// revolutions run it): the product of its sub-steps' transitions is the transition of the
// two half steps taken one by one and captured as whole steps (each of those is checked
// against central differences above). The cut is forced by allowing the step's Newton too
// few iterations for the whole step but enough for each half (found by a search below).
TEST(StepTransition, CutStepIsTheProductOfItsSubSteps) {
  const double omega = 6.0;
  test::UniformBeam beam = test::wright_beam(3);
  beam.EA = beam.GA = 1e9;
  test::Solved s = test::solve(test::uniform_case(beam), omega, 0);
  ASSERT_TRUE(s.status.converged);
  const Model& model = s.rotor->model;
  const FunctionSchedule data = test::constant_speed(*s.rotor, omega);
  State start = s.state;
  set_free_vibration(start);
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 0.8;
  opt.tolerance = 1e-13;
  opt.max_iterations = 60;
  GeneralizedAlpha marcher(model, opt);
  ASSERT_TRUE(marcher.initialize(start, data));
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(marcher.step(start, 0.01, data).converged);
  const Eigen::VectorXd vdot = marcher.accelerations(), a = marcher.algorithmic_accelerations();
  const double h = 0.04;
  const Eigen::Index m = 4 * model.dof_count();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m, m);
  bool found = false;
  for (int iterations = 2; iterations <= 30 && !found; ++iterations) {
    GeneralizedAlphaOptions o = opt;
    o.max_iterations = iterations;
    GeneralizedAlpha cut(model, o);
    cut.set_capture_substeps(true);
    cut.set_algorithmic_state(vdot, a);
    State end = start;
    const StepStatus st = cut.step(end, h, data);
    if (!st.converged || st.substeps != 2) continue;
    found = true;
    ASSERT_EQ(cut.substep_transitions(), 2);
    Eigen::MatrixXd Phi1, Phi_cut;
    TransitionScratch scratch;
    ASSERT_TRUE(cut.substep_transition(0).apply(I, Phi1, scratch));
    ASSERT_TRUE(cut.substep_transition(1).apply(Phi1, Phi_cut, scratch));
    Eigen::MatrixXd Phi_whole;
    EXPECT_FALSE(cut.last_step_transition(end, Phi_whole));  // a cut step has no single one
    // The same two halves as whole steps.
    GeneralizedAlpha halves(model, o);
    halves.set_algorithmic_state(vdot, a);
    State mid = start;
    ASSERT_TRUE(halves.step(mid, 0.5 * h, data).converged);
    Eigen::MatrixXd A1, A2;
    ASSERT_TRUE(halves.last_step_transition(mid, A1));
    ASSERT_TRUE(halves.step(mid, 0.5 * h, data).converged);
    ASSERT_TRUE(halves.last_step_transition(mid, A2));
    const Eigen::MatrixXd Phi_halves = A2 * A1;
    const double error = (Phi_cut - Phi_halves).lpNorm<Eigen::Infinity>() /
                         Phi_halves.lpNorm<Eigen::Infinity>();
    std::printf("cut step (max_iterations %d): product of the sub-steps against the two "
                "half steps %.3e\n", iterations, error);
    EXPECT_LT(error, 1e-9);
  }
  EXPECT_TRUE(found) << "no Newton iteration limit cut the step in two";
}
