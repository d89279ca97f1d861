// The interface of a point analysis (DESIGN.md: operating point and analyses): one built
// model, one operating point, a warm start and the solver workspace in; one sweep point
// and a status out. A point that does not converge is a status, never an exception;
// exceptions stay for bad input (InputError) and internal bugs.
#pragma once

#include <string>
#include <utility>

#include "analysis/results.hpp"
#include "model/state.hpp"
#include "rotor/rotor_model.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

class NewtonSolver;

// Where a point starts: a state and the rotor speed and load factor it is in equilibrium
// at (a state at rest: speed and load 0, from operating_state); its controls and flight
// condition are the state's own (the previous point's in a sweep over the operating point).
struct WarmStart {
  WarmStart() = default;
  WarmStart(State s, double speed, double load_factor)
      : state(std::move(s)), omega(speed), load(load_factor) {}
  State state;
  double omega = 0.0;  // [rad/s]
  double load = 0.0;   // load factor, 0 .. 1
  // A periodic orbit's algorithmic state at azimuth 0 (vdot, a; empty otherwise): a periodic
  // point continues from it (analysis/periodic_orbit.hpp).
  Eigen::VectorXd accelerations, algorithmic;
};

// The state's solver scratch, allocated once per model (STYLE.md: model, state, workspace).
struct PointWorkspace {
  NewtonSolver& newton;
};

enum class PointStatus { converged, not_converged };

struct PointOutcome {
  PointStatus status = PointStatus::not_converged;
  SweepPoint point;     // omega and the equilibrium set; modes when the analysis has them
  State state;          // the equilibrium reached (the warm start of the next point)
  Eigen::VectorXd accelerations, algorithmic;  // periodic points: the orbit's vdot, a
  std::string message;  // why it did not converge
};

// `spec` carries the analysis settings (equilibrium, eigen); `op` the operating point the
// point is computed at (its speed op.omega). Continues from `warm` to `op` at full load.
using PointAnalysis = PointOutcome (*)(const CaseSpec& spec, const RotorModel& rotor,
                                       const OperatingPoint& op, const WarmStart& warm,
                                       PointWorkspace& workspace);

}  // namespace colibri
