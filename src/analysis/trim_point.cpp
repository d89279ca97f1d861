#include "analysis/trim_point.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "analysis/periodic_point.hpp"

namespace colibri {

namespace {

constexpr double kMaxControlStep = 5.0 * M_PI / 180.0;  // per Newton step [rad]
const char* const kTargetNames[3] = {"the thrust target (trim.thrust or trim.ct)",
                                     "beta1c = 0 (longitudinal flapping)",
                                     "beta1s = 0 (lateral flapping)"};

Controls moved(const Controls& c, const Eigen::Vector3d& du) {
  Controls m = c;
  m.theta0 += du[0];
  m.theta1c += du[1];
  m.theta1s += du[2];
  return m;
}

// One orbit of the trim and its target errors.
struct Iterate {
  OperatingPoint op;
  PeriodicOrbit orbit;
  OrbitRecord record;
  Eigen::Vector3d errors = Eigen::Vector3d::Zero();
};

}  // namespace

PointOutcome trim_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op0,
                        const WarmStart& warm, PointWorkspace& workspace) {
  PointOutcome out;
  out.point.omega = op0.omega;
  out.point.collective = op0.controls.theta0;
  OrbitStart guess;
  if (!orbit_guess(spec, rotor, op0, warm, workspace, guess, out.point.equilibrium, out.message))
    return out;
  const ShootingOptions shooting = shooting_options(spec.periodic);
  const TrimSpec& trim = spec.trim;
  ShootingWorkspace factor;
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();  // d(errors)/d(controls)
  bool have_jacobian = false;
  int shooting_iterations = 0, revolutions = 0, transition_revolutions = 0, krylov_iterations = 0;

  // A Jacobian column's orbit needs no more than its difference resolves: its error over
  // the control step stays below 1e-3 of the derivative.
  ShootingOptions column_shooting = shooting;
  column_shooting.tolerance = std::max(shooting.tolerance, 1e-3 * trim.perturbation);
  column_shooting.settle_revolutions = 0;
  ShootingOptions iterate_shooting = shooting;
  iterate_shooting.settle_revolutions = 0;  // continued from a converged orbit
  // The orbit at `op` from `start`, its record and errors; false if it does not converge.
  auto solve = [&](const OperatingPoint& op, const OrbitStart& start, Iterate& it,
                   const ShootingOptions& options) {
    it.op = op;
    it.orbit = solve_periodic_orbit(rotor, op, start, options, factor);
    shooting_iterations += it.orbit.iterations;
    revolutions += it.orbit.revolutions;
    transition_revolutions += it.orbit.transition_revolutions;
    krylov_iterations += it.orbit.krylov_iterations;
    if (!it.orbit.converged) return false;
    it.record = orbit_record(rotor, op, it.orbit);
    it.errors = {(it.record.thrust - trim.thrust) / trim.thrust, it.record.flap1c, it.record.flap1s};
    return true;
  };
  auto finish = [&](const Iterate& it, bool trimmed, int iterations, double condition) {
    out.point.orbit = it.record;
    OrbitRecord& r = out.point.orbit;
    r.iterations = shooting_iterations;
    r.revolutions = revolutions;
    r.transition_revolutions = transition_revolutions;
    r.krylov_iterations = krylov_iterations;
    r.trimmed = trimmed;
    r.thrust_target = trim.thrust;
    r.trim_iterations = iterations;
    r.trim_residual = it.errors.lpNorm<Eigen::Infinity>();
    r.jacobian_condition = condition;
    out.point.collective = it.op.controls.theta0;
    out.state = it.orbit.start.state;
    out.accelerations = it.orbit.start.accelerations;
    out.algorithmic = it.orbit.start.algorithmic;
    if (trimmed) out.status = PointStatus::converged;
  };
  auto worst_target = [](const Eigen::Vector3d& e) {
    Eigen::Index k = 0;
    e.cwiseAbs().maxCoeff(&k);
    return k;
  };

  // In a sweep, the previous trim's controls start this one (its Jacobian does not: a
  // fresh difference Jacobian converged in fewer iterations than Broyden's update of the
  // previous point's, measured on cases/rigid_rotor_trim_sweep.yaml).
  OperatingPoint start_op = op0;
  const bool warm_orbit = guess.accelerations.size() > 0;
  if (warm_orbit) start_op.controls = warm.state.controls;
  Iterate current;
  if (!solve(start_op, guess, current, warm_orbit ? iterate_shooting : shooting)) {
    out.message = "periodic orbit at the starting controls: " + current.orbit.message;
    return out;
  }
  double condition = 0.0;
  for (int iteration = 0;; ++iteration) {
    if (current.errors.lpNorm<Eigen::Infinity>() <= trim.tolerance) {
      finish(current, true, iteration, condition);
      return out;
    }
    if (iteration == trim.max_iterations) break;
    const bool fresh_jacobian = !have_jacobian;
    if (!have_jacobian) {  // forward differences, each column an orbit from the current one
      for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d du = Eigen::Vector3d::Zero();
        du[j] = trim.perturbation;
        OperatingPoint op = current.op;
        op.controls = moved(op.controls, du);
        Iterate column;
        if (!solve(op, current.orbit.start, column, column_shooting)) {
          finish(current, false, iteration, condition);
          out.message = "trim Jacobian: periodic orbit with a perturbed control: " +
                        column.orbit.message;
          return out;
        }
        J.col(j) = (column.errors - current.errors) / trim.perturbation;
      }
      have_jacobian = true;
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(J);
    const Eigen::Vector3d sv = svd.singularValues();
    condition = sv[2] > 0.0 ? sv[0] / sv[2] : std::numeric_limits<double>::infinity();
    if (!(condition < 1e12)) {
      finish(current, false, iteration, condition);
      std::ostringstream os;
      os << "the trim Jacobian is singular (condition " << condition
         << "): the controls cannot move the targets independently (no flap freedom, no "
            "thrust change with collective); worst target "
         << kTargetNames[worst_target(current.errors)];
      out.message = os.str();
      return out;
    }
    Eigen::Vector3d du = -J.partialPivLu().solve(current.errors);
    const double largest = du.lpNorm<Eigen::Infinity>();
    if (largest > kMaxControlStep) du *= kMaxControlStep / largest;
    // The step, halved while it makes no progress (at most 3 times).
    Iterate next;
    bool progress = false;
    std::string orbit_failure;  // why the last orbit of a step did not converge
    for (int halving = 0; halving < 4 && !progress; ++halving, du *= 0.5) {
      OperatingPoint op = current.op;
      op.controls = moved(op.controls, du);
      if (!solve(op, current.orbit.start, next, iterate_shooting)) {
        orbit_failure = next.orbit.message;
        continue;
      }
      progress = next.errors.lpNorm<Eigen::Infinity>() < current.errors.lpNorm<Eigen::Infinity>();
      if (progress) {
        // Broyden's update of J with the step taken.
        const Eigen::Vector3d de = next.errors - current.errors;
        J += (de - J * du) * du.transpose() / du.squaredNorm();
      }
    }
    if (!progress) {
      if (!fresh_jacobian) {  // a stale Broyden Jacobian: rebuild it
        have_jacobian = false;
        continue;
      }
      finish(current, false, iteration, condition);
      std::ostringstream os;
      os << "no control step reduces the target errors (the rotor cannot reach them: a "
            "thrust beyond stall, or a flapping it cannot cancel); worst target "
         << kTargetNames[worst_target(current.errors)] << ", error "
         << current.errors[worst_target(current.errors)];
      if (!orbit_failure.empty()) os << "; the orbit of the last step tried: " << orbit_failure;
      out.message = os.str();
      return out;
    }
    current = std::move(next);
  }
  finish(current, false, trim.max_iterations, condition);
  std::ostringstream os;
  os << "trim did not converge in " << trim.max_iterations << " iterations (tolerance "
     << trim.tolerance << "); worst target " << kTargetNames[worst_target(current.errors)]
     << ", error " << current.errors[worst_target(current.errors)]
     << "; raise trim.max_iterations, or check that the target is reachable";
  out.message = os.str();
  return out;
}

}  // namespace colibri
