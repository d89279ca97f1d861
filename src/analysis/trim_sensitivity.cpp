#include "analysis/trim_sensitivity.hpp"

#include <cmath>
#include <sstream>

#include "analysis/monodromy_krylov.hpp"

namespace colibri {

namespace {

// The step of the residual's forward difference in the parameters [rad]: its truncation
// error is about 1e-6 of the derivative, its rounding 1e-10 of the residual's terms.
constexpr double kInputStep = 1e-6;

}  // namespace

OrbitSensitivity orbit_sensitivity(const RotorModel& rotor, const Eigen::VectorXd& u,
                                   const TrimPointOf& point, const TrimErrorsOf& errors,
                                   const PeriodicOrbit& orbit, const ShootingOptions& options,
                                   double delta, ShootingWorkspace& workspace) {
  OrbitSensitivity out;
  const Model& model = rotor.model;
  const Eigen::Index n = model.dof_count(), m = u.size();
  const OperatingPoint op = point(u);
  InputPerturbations inputs;
  inputs.step = kInputStep;
  for (Eigen::Index j = 0; j < m; ++j) {
    Eigen::VectorXd v = u;
    v[j] += kInputStep;
    inputs.points.push_back(point(v));
  }
  std::vector<State> states;
  workspace.valid = false;
  if (!linearize_orbit(rotor, op, orbit.start, options, workspace.revolution, out.message,
                       &states, &inputs))
    return out;
  const LinearizedRevolution& revolution = workspace.revolution;

  // dF/du from a fixed start, then dy_0/du on the orbit's fixed entries.
  Eigen::MatrixXd S;
  if (!revolution.apply_with_inputs(Eigen::MatrixXd::Zero(4 * n, m), S)) {
    out.message = "the revolution's response to the unknowns is not finite";
    return out;
  }
  const std::vector<int> kept = fixed_entries(model);
  const auto k = static_cast<Eigen::Index>(kept.size());
  const double h = 2.0 * M_PI / op.omega / options.steps_per_revolution;
  const Eigen::VectorXd scale = entry_scales(model, h)(kept);
  const bool krylov = options.jacobian == ShootingJacobian::krylov ||
                      (options.jacobian == ShootingJacobian::automatic && k > kDenseShootingLimit);
  out.start = Eigen::MatrixXd::Zero(4 * n, m);
  if (krylov) {
    for (Eigen::Index j = 0; j < m; ++j) {
      Eigen::VectorXd x;
      const Eigen::VectorXd b = -S.col(j)(kept).cwiseQuotient(scale);
      const KrylovReport r =
          solve_monodromy_system(revolution, kept, scale, b, x, options.krylov_tolerance);
      out.krylov_iterations += r.iterations;
      if (!r.converged) {
        out.message = "the orbit's response to the unknowns: " + r.message;
        return out;
      }
      out.start.col(j)(kept) = scale.cwiseProduct(x);
    }
    workspace.valid = true;
  } else {
    if (!factor_periodicity_jacobian(revolution, kept, scale, workspace)) {
      out.message = "the monodromy of the revolution is not finite";
      return out;
    }
    if (!workspace.valid) {
      std::ostringstream os;
      os << "Phi - I is singular (reciprocal condition " << workspace.rcond
         << "): the orbit does not move with the unknowns in a unique way";
      out.message = os.str();
      return out;
    }
    for (Eigen::Index j = 0; j < m; ++j)
      out.start.col(j)(kept) =
          scale.cwiseProduct(workspace.lu.solve(-S.col(j)(kept).cwiseQuotient(scale)));
  }

  // The motion of the orbit's states, and the errors' derivative along it.
  std::vector<Eigen::MatrixXd> history;
  Eigen::MatrixXd end;
  if (!revolution.apply_with_inputs(out.start, end, &history) ||
      history.size() != states.size()) {
    out.message = "the orbit's motion with the unknowns is not finite";
    return out;
  }
  PeriodicOrbit moved = orbit;
  out.jacobian.resize(0, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    Eigen::VectorXd e[2];
    for (int side = 0; side < 2; ++side) {
      const double d = side == 0 ? delta : -delta;
      Eigen::VectorXd v = u;
      v[j] += d;
      const OperatingPoint p = point(v);
      const SteadySchedule schedule(rotor, p);
      moved.states = states;
      for (size_t s = 0; s < states.size(); ++s) {
        const Eigen::VectorXd x = d * history[s].col(j);
        shift_state(model, moved.states[s], x.segment(0, n), x.segment(n, n));
        schedule.set(moved.states[s].time, moved.states[s]);
      }
      e[side] = errors(p, moved);
    }
    if (j == 0) out.jacobian.resize(e[0].size(), m);
    out.jacobian.col(j) = (e[0] - e[1]) / (2.0 * delta);
  }
  if (!out.jacobian.allFinite()) {
    out.message = "the trim Jacobian from the orbit's sensitivity is not finite";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace colibri
