#include "analysis/periodic_orbit.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "analysis/monodromy_krylov.hpp"
#include "model/input_schedule.hpp"
#include "rotor/operating_point.hpp"
#include "solve/generalized_alpha.hpp"

namespace colibri {

void SteadySchedule::set(double t, State& state) const {
  state.frame = hub_motion(op_.flight, op_.omega, op_.omega * t);
  state.flight = op_.flight;
  state.load_factor = 1.0;
  set_controls(rotor_, op_.controls, state);
}

namespace {

// y = (q, v, vdot, a) as a tangent-space vector relative to a base state: the q part is
// kept in the State (orientations do not add), v, vdot and a as plain vectors.
void gather_rates(const Model& model, const State& s, Eigen::Ref<Eigen::VectorXd> v) {
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    v.segment<3>(k) = s.nodes[i].v;
    v.segment<3>(k + 3) = s.nodes[i].w;
  }
  for (size_t i = 0; i < s.scalars.size(); ++i) v[model.scalar_dof(static_cast<int>(i))] = s.scalars[i].v;
}

void scatter_rates(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& v, State& s) {
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    s.nodes[i].v = v.segment<3>(k);
    s.nodes[i].w = v.segment<3>(k + 3);
  }
  for (size_t i = 0; i < s.scalars.size(); ++i) s.scalars[i].v = v[model.scalar_dof(static_cast<int>(i))];
}

}  // namespace

// The size every entry of y is measured against: lengths against the model size L
// (rotations against 1, scalars against their scale), rates against L / h and
// accelerations against L / h^2, h the time step: the changes of the positions that an error
// in them makes within one step, which is what the step's Newton resolves (its tolerance is
// on the positions), so that periodic.tolerance and periodic.step_tolerance compare.
Eigen::VectorXd entry_scales(const Model& model, double h) {
  const Eigen::Index n = model.dof_count();
  const double L = model.length_scale();
  Eigen::VectorXd q(n);
  for (Eigen::Index d = 0; d < model.node_dof_count(); ++d) q[d] = d % 6 < 3 ? L : 1.0;
  for (size_t i = 0; i < model.scalars().size(); ++i)
    q[model.scalar_dof(static_cast<int>(i))] = model.scalars()[i].scale;
  Eigen::VectorXd s(4 * n);
  s.segment(0, n) = q;
  s.segment(n, n) = q / h;
  s.segment(2 * n, n) = q / (h * h);
  s.segment(3 * n, n) = q / (h * h);
  // First-order and algebraic scalars: their "acceleration" entries hold their value.
  for (size_t i = 0; i < model.scalars().size(); ++i) {
    const int d = model.scalar_dof(static_cast<int>(i));
    if (model.dof_map().second_order(d)) continue;
    s[2 * n + d] = s[3 * n + d] = q[d];
  }
  return s;
}

std::vector<int> fixed_entries(const Model& model) {
  const int n = model.dof_count();
  std::vector<int> kept;
  for (int part = 0; part < 4; ++part)
    for (int d = 0; d < n; ++d) {
      const DofKind kind = model.dof_map().kind(d);
      if (part == 1 && (kind == DofKind::algebraic || kind == DofKind::multiplier)) continue;
      kept.push_back(part * n + d);
    }
  return kept;
}

namespace {

// The integrator of a revolution: the shooting's settings (the step's Newton runs to a
// tolerance far below a march's, since the map must be finer than its fixed point; with the
// reused iteration matrix it contracts linearly, so it may need more iterations than a
// march allows before the step is cut; the exact tangent of exp keeps its fresh matrices
// exact, without which forward-flight orbits of flapping elastic blades cut steps).
GeneralizedAlphaOptions revolution_options(const ShootingOptions& options) {
  GeneralizedAlphaOptions ga;
  ga.rho_inf = options.rho_inf;
  ga.tolerance = options.step_tolerance;
  ga.max_iterations = 40;
  ga.exact_rotation_tangent = true;
  return ga;
}

struct Revolution {
  bool ok = false;
  std::string message;
};

// The transition of the step just taken into the revolution: one capture, or the sub-steps'
// transitions of a step the integrator cut (their product is the step's). False when one is
// singular.
bool capture_step(GeneralizedAlpha& integrator, const State& end, const StepStatus& st,
                  LinearizedRevolution& revolution) {
  if (st.substeps > 1) {
    const int pieces = integrator.substep_transitions();
    if (pieces != st.substeps) return false;
    for (int i = 0; i < pieces; ++i)
      std::swap(revolution.next_transition(), integrator.substep_transition(i));
  } else if (!integrator.capture_last_step_transition(end, revolution.next_transition())) {
    return false;
  }
  revolution.end_step();
  return true;
}

}  // namespace

bool factor_periodicity_jacobian(const LinearizedRevolution& revolution,
                                 const std::vector<int>& kept, const Eigen::VectorXd& scale,
                                 ShootingWorkspace& workspace) {
  const Eigen::Index k = static_cast<Eigen::Index>(kept.size());
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(revolution.rows(), k), P;
  for (Eigen::Index j = 0; j < k; ++j) E(kept[static_cast<size_t>(j)], j) = 1.0;
  workspace.valid = false;
  if (!revolution.apply(E, P)) return false;
  // Factored in the scaled entries (S^-1 (Phi - I) S, S the entry sizes): unscaled, the
  // stiff modes' entries span many decades and the condition estimate means nothing.
  Eigen::MatrixXd A = scale.cwiseInverse().asDiagonal() * P(kept, Eigen::all) * scale.asDiagonal();
  A.diagonal().array() -= 1.0;
  workspace.lu.compute(A);
  workspace.rcond = workspace.lu.rcond();
  workspace.valid = workspace.rcond > 1e-14;
  return true;
}

PeriodicOrbit solve_periodic_orbit(const RotorModel& rotor, const OperatingPoint& op,
                                   const OrbitStart& guess, const ShootingOptions& options,
                                   ShootingWorkspace& workspace) {
  const Model& model = rotor.model;
  const Eigen::Index n = model.dof_count();
  const int N = options.steps_per_revolution;
  const double period = 2.0 * M_PI / op.omega, h = period / N;
  PeriodicOrbit orbit;
  const SteadySchedule inputs(rotor, op);
  GeneralizedAlpha integrator(model, revolution_options(options));

  // The start y_0: the state (q, v) and the algorithmic accelerations (vdot, a).
  State start = guess.state;
  start.time = 0.0;
  Eigen::VectorXd vdot, a;
  if (guess.accelerations.size() == n && guess.algorithmic.size() == n) {
    inputs.set(0.0, start);
    vdot = guess.accelerations;
    a = guess.algorithmic;
  } else {
    if (!integrator.initialize(start, inputs)) {
      orbit.message = "the mass matrix is singular: no consistent initial accelerations";
      return orbit;
    }
    vdot = a = integrator.accelerations();
  }

  const std::vector<int> kept = fixed_entries(model);
  const Eigen::VectorXd scale = entry_scales(model, h)(kept);
  const bool krylov = options.jacobian == ShootingJacobian::krylov ||
                      (options.jacobian == ShootingJacobian::automatic &&
                       static_cast<int>(kept.size()) > kDenseShootingLimit);
  orbit.krylov = krylov;
  if (krylov) workspace.valid = workspace.revolution.complete();
  State state = start;

  // One revolution from (start, vdot, a); with `transitions` the product of the step
  // transitions in P; every state in `states` when given.
  auto revolution = [&](bool transitions, std::vector<State>* states) {
    Revolution rev;
    state = start;
    state.time = 0.0;
    integrator.set_algorithmic_state(vdot, a);
    if (transitions) workspace.revolution.reset(N);
    integrator.set_capture_substeps(transitions);
    if (states) {  // sized once: copies into existing states allocate nothing
      states->resize(static_cast<size_t>(N) + 1, state);
      (*states)[0] = state;
    }
    for (int k = 1; k <= N; ++k) {
      const double step = k == N ? period - state.time : h;
      const StepStatus st = integrator.step(state, step, inputs);
      orbit.step_iterations += st.iterations;
      if (!st.converged) {
        rev.message = st.message;
        return rev;
      }
      if (transitions) {
        if (!capture_step(integrator, state, st, workspace.revolution)) {
          std::ostringstream os;
          os << "the transition of the step at azimuth " << 360.0 * k / N
             << " deg is singular (dF/du of the step, or of one of its sub-steps)";
          rev.message = os.str();
          return rev;
        }
      }
      if (states) (*states)[static_cast<size_t>(k)] = state;
    }
    ++orbit.revolutions;
    if (transitions) ++orbit.transition_revolutions;
    rev.ok = true;
    return rev;
  };

  // Settling: plain revolutions, each continuing from the last (the transient decays).
  for (int r = 0; r < options.settle_revolutions; ++r) {
    const Revolution rev = revolution(false, nullptr);
    if (!rev.ok) {
      orbit.message = "settling revolution " + std::to_string(r + 1) + ": " + rev.message;
      return orbit;
    }
    start = state;
    start.time = 0.0;
    vdot = integrator.accelerations();
    a = integrator.algorithmic_accelerations();
  }

  // Newton with a backtracking line search. `base` is the last accepted iterate (its
  // residual decreased), `step` the Newton step from it, taken times `lambda`.
  Eigen::VectorXd R(4 * n), step(4 * n), dq(n), v0(n), v1(n);
  State base = start;
  Eigen::VectorXd base_vdot = vdot, base_a = a;
  double base_residual = std::numeric_limits<double>::infinity(), lambda = 1.0;
  bool have_base = false, step_fresh = false, rebuilding = false;
  bool fresh = options.newton && !workspace.valid;  // integrate the transitions
  std::string failure;
  auto take_step = [&](double scale_of_step) {
    start = base;
    vdot = base_vdot;
    a = base_a;
    const Eigen::VectorXd dy = scale_of_step * step;
    gather_rates(model, start, v0);
    model.retract(start, dy.segment(0, n));
    scatter_rates(model, v0 + dy.segment(n, n), start);
    vdot += dy.segment(2 * n, n);
    a += dy.segment(3 * n, n);
  };
  for (int it = 0; it < options.max_iterations; ++it) {
    const Revolution rev = revolution(fresh, &orbit.states);
    ++orbit.iterations;
    double residual = std::numeric_limits<double>::infinity();
    Eigen::VectorXd Rk;
    if (rev.ok) {
      // The periodicity residual R = y_N - y_0 in the tangent space at y_0.
      model.difference(start, state, dq);
      gather_rates(model, start, v0);
      gather_rates(model, state, v1);
      R.segment(0, n) = dq;
      R.segment(n, n) = v1 - v0;
      R.segment(2 * n, n) = integrator.accelerations() - vdot;
      R.segment(3 * n, n) = integrator.algorithmic_accelerations() - a;
      Rk = R(kept);
      residual = Rk.cwiseQuotient(scale).lpNorm<Eigen::Infinity>();
      if (!std::isfinite(residual)) {
        if (!have_base) {
          orbit.message = "the periodicity residual of the first revolution is not finite (a "
                          "NaN in the state: check the case's loads and properties)";
          return orbit;
        }
        residual = std::numeric_limits<double>::infinity();
      }
    }
    if (rev.ok && residual <= options.tolerance) {
      orbit.residual = residual;
      orbit.converged = true;
      orbit.start.state = start;
      orbit.start.accelerations = vdot;
      orbit.start.algorithmic = a;
      return orbit;
    }
    if (!options.newton) {  // march on: the end of this revolution starts the next
      if (!rev.ok) {
        orbit.message = "revolution " + std::to_string(it + 1) + ": " + rev.message;
        return orbit;
      }
      orbit.residual = residual;
      start = state;
      start.time = 0.0;
      vdot = integrator.accelerations();
      a = integrator.algorithmic_accelerations();
      continue;
    }
    if (have_base && !rebuilding && !(residual < base_residual)) {
      // No decrease: a step from a reused Jacobian goes back and rebuilds it at the base;
      // a step from a fresh one is halved.
      if (!step_fresh) {
        take_step(0.0);
        fresh = rebuilding = true;
        continue;
      }
      lambda *= 0.5;
      if (lambda < 1.0 / 64.0) {
        failure = "no Newton step decreases the periodicity residual (" +
                  std::to_string(base_residual) + "; the last revolution: " +
                  (rev.ok ? std::string("a larger residual") : rev.message) + ")";
        break;
      }
      take_step(lambda);
      fresh = false;
      continue;
    }
    if (!rev.ok) {
      orbit.message = "shooting iteration " + std::to_string(it + 1) + ": " + rev.message;
      return orbit;
    }
    // Accepted. A reused Jacobian that contracted slowly is rebuilt at the next iterate.
    const bool slow = have_base && !fresh && residual > 0.25 * base_residual;
    base = start;
    base_vdot = vdot;
    base_a = a;
    base_residual = orbit.residual = residual;
    have_base = true;
    rebuilding = false;
    if (krylov && !fresh && !workspace.revolution.complete()) {
      // The stored transitions are of a revolution that failed: linearize at this iterate.
      take_step(0.0);
      fresh = rebuilding = true;
      continue;
    }
    if (fresh && !krylov) {
      if (!factor_periodicity_jacobian(workspace.revolution, kept, scale, workspace)) {
        orbit.message = "the monodromy of the revolution is not finite";
        return orbit;
      }
      if (!workspace.valid) {
        std::ostringstream os;
        os << "Phi - I is singular (reciprocal condition " << workspace.rcond
           << "): a multiplier at 1, a neutral motion the orbit does not fix (a free hinge "
              "without stiffness or aerodynamic damping, an unconstrained hub)";
        orbit.message = os.str();
        return orbit;
      }
    }
    if (fresh && krylov) workspace.valid = true;
    step_fresh = fresh;
    step.setZero();
    if (krylov) {
      Eigen::VectorXd x;
      const KrylovReport k = solve_monodromy_system(workspace.revolution, kept, scale,
                                                    Rk.cwiseQuotient(scale), x,
                                                    options.krylov_tolerance);
      orbit.krylov_iterations += k.iterations;
      if (!k.converged) {
        orbit.message = k.message;
        return orbit;
      }
      step(kept) = -scale.cwiseProduct(x);
    } else {
      step(kept) = -scale.cwiseProduct(workspace.lu.solve(Rk.cwiseQuotient(scale)));
    }
    lambda = 1.0;
    take_step(1.0);
    fresh = slow;
  }
  if (!failure.empty()) {
    orbit.message = failure;
    return orbit;
  }
  std::ostringstream os;
  os << "the periodicity residual is " << orbit.residual << " after " << options.max_iterations
     << " shooting iterations (tolerance " << options.tolerance
     << "); raise periodic.max_iterations or periodic.settle_revolutions";
  orbit.message = os.str();
  return orbit;
}

void shift_state(const Model& model, State& state, const Eigen::VectorXd& dq,
                 const Eigen::VectorXd& dv) {
  Eigen::VectorXd v(model.dof_count());
  gather_rates(model, state, v);
  model.retract(state, dq);
  scatter_rates(model, v + dv, state);
}

void shift_start(const Model& model, OrbitStart& start, const Eigen::VectorXd& dy) {
  const Eigen::Index n = model.dof_count();
  shift_state(model, start.state, dy.segment(0, n), dy.segment(n, n));
  start.accelerations += dy.segment(2 * n, n);
  start.algorithmic += dy.segment(3 * n, n);
}

bool linearize_orbit(const RotorModel& rotor, const OperatingPoint& op, const OrbitStart& start,
                     const ShootingOptions& options, LinearizedRevolution& revolution,
                     std::string& message, std::vector<State>* states,
                     const InputPerturbations* perturbations) {
  const Model& model = rotor.model;
  const Eigen::Index n = model.dof_count();
  const int N = options.steps_per_revolution;
  const double period = 2.0 * M_PI / op.omega, h = period / N;
  if (start.accelerations.size() != n || start.algorithmic.size() != n) {
    message = "linearize_orbit: a start with its accelerations";
    return false;
  }
  const SteadySchedule inputs(rotor, op);
  GeneralizedAlpha integrator(model, revolution_options(options));
  State state = start.state;
  state.time = 0.0;
  inputs.set(0.0, state);
  integrator.set_algorithmic_state(start.accelerations, start.algorithmic);
  integrator.set_capture_substeps(true);
  std::vector<SteadySchedule> perturbed;
  std::vector<const InputSchedule*> schedules;
  if (perturbations) {
    perturbed.reserve(perturbations->points.size());
    for (const OperatingPoint& p : perturbations->points) perturbed.emplace_back(rotor, p);
    for (const SteadySchedule& p : perturbed) schedules.push_back(&p);
    integrator.set_input_perturbations(&schedules, perturbations->step);
  }
  revolution.reset(N);
  if (states) states->assign(1, state);
  for (int k = 1; k <= N; ++k) {
    const double step = k == N ? period - state.time : h;
    const StepStatus st = integrator.step(state, step, inputs);
    if (!st.converged || !capture_step(integrator, state, st, revolution)) {
      std::ostringstream os;
      os << "the step at azimuth " << 360.0 * k / N << " deg "
         << (st.converged ? "has a singular transition"
                          : "did not converge: " + st.message)
         << "; raise periodic.steps_per_revolution (now " << N << ")";
      message = os.str();
      return false;
    }
    if (states) states->push_back(state);
  }
  return true;
}

bool propagate_along_orbit(const RotorModel& rotor, const OperatingPoint& op,
                           const OrbitStart& start, const ShootingOptions& options,
                           const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
                           std::vector<Eigen::MatrixXd>* history, std::string& message) {
  if (Y.rows() != 4 * rotor.model.dof_count()) {
    message = "propagate_along_orbit: 4 dof_count() rows";
    return false;
  }
  LinearizedRevolution revolution;
  if (!linearize_orbit(rotor, op, start, options, revolution, message)) return false;
  if (!revolution.apply(Y, PhiY, history)) {
    message = "the linearized revolution is not finite";
    return false;
  }
  return true;
}

}  // namespace colibri
