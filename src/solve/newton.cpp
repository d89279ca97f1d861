#include "solve/newton.hpp"

#include <cmath>
#include <sstream>

namespace colibri {

NewtonSolver::NewtonSolver(const Model& model)
    : model_(model), assembler_(model), K_(assembler_.pattern()) {
  r_.resize(model.dof_count());
  dq_.resize(model.dof_count());
  r_trial_.resize(model.dof_count());
}

NewtonStatus NewtonSolver::solve(State& state, const NewtonOptions& options, double force_scale,
                                 double length_scale) {
  NewtonStatus status;
  const JacobianCoefficients statics{1.0, 0.0, 0.0};
  assembler_.assemble(state, statics, r_, &K_);
  double norm = r_.norm();
  State trial = state;
  for (int it = 0; it <= options.max_iterations; ++it) {
    status.iterations = it;
    status.residual = norm;
    if (!std::isfinite(norm)) {
      status.message = "residual is not finite (NaN or inf) at iteration " + std::to_string(it);
      return status;
    }
    if (norm <= options.tolerance * force_scale) {
      status.converged = true;
      return status;
    }
    if (it == options.max_iterations) break;
    if (!lu_.factorize(K_)) {
      status.message = "tangent stiffness is " + lu_.message() +
                       " (a mechanism, a free node or a buckled state)";
      return status;
    }
    dq_ = -r_;
    lu_.solve(dq_);
    const double step = dq_.lpNorm<Eigen::Infinity>();
    // Backtracking: accept the first trial that reduces |r|.
    double alpha = 1.0;
    double trial_norm = 0.0;
    int back = 0;
    for (; back <= options.max_backtracks; ++back) {
      trial.nodes = state.nodes;
      model_.retract(trial, alpha * dq_);
      assembler_.assemble(trial, statics, r_trial_, &K_);
      trial_norm = r_trial_.norm();
      if (std::isfinite(trial_norm) && trial_norm < norm) break;
      alpha *= 0.5;
    }
    if (back > options.max_backtracks) {
      std::ostringstream os;
      os << "line search failed at iteration " << it << " (|r| = " << norm << ")";
      status.message = os.str();
      return status;
    }
    state.nodes.swap(trial.nodes);
    r_.swap(r_trial_);
    norm = trial_norm;
    if (alpha == 1.0 && step <= options.tolerance * length_scale) {
      status.converged = true;
      status.iterations = it + 1;
      status.residual = norm;
      return status;
    }
  }
  std::ostringstream os;
  os << "no convergence in " << options.max_iterations << " iterations (|r| = " << norm
     << ", tolerance " << options.tolerance * force_scale << ")";
  status.message = os.str();
  return status;
}

}  // namespace colibri
