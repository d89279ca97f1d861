// Static equilibrium in the rotating hub frame, by Newton with continuation: the operating
// point (rotor speed, controls, flight condition) and the load factor move linearly from a
// start to a target in steps; a step whose Newton fails is halved and retried, so the path
// is followed as far as it exists.
#pragma once

#include <string>

#include "analysis/results.hpp"
#include "rotor/rotor_model.hpp"
#include "solve/newton.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

struct ContinuationStatus {
  bool converged = false;
  int steps = 0;       // accepted continuation steps
  int iterations = 0;  // Newton iterations, all steps
  double residual = 0.0;
  std::string message;  // when it failed: where and why, and what to change
};

// Where a continuation starts and ends: the operating point and the load factor at each
// end; every one of them moves linearly along the path.
struct ContinuationPath {
  OperatingPoint from, to;
  double load_from = 0.0, load_to = 1.0;
};

// Moves `state`, in equilibrium at path.from (its controls and flight condition those of
// path.from), to path.to. When the controls move, the first step's predictor turns each blade
// rigidly about its pitch axis by the change of pitch (turn_blades, rotor/operating_point.hpp).
ContinuationStatus continue_equilibrium(const RotorModel& rotor, NewtonSolver& newton, State& state,
                                        const ContinuationPath& path,
                                        const EquilibriumSpec& options);

// Moves `state` from (omega_from, load_from) to (omega_to, load_to) at the state's controls
// and flight condition.
ContinuationStatus continue_equilibrium(const RotorModel& rotor, NewtonSolver& newton, State& state,
                                        double omega_from, double omega_to, double load_from,
                                        double load_to, const EquilibriumSpec& options);

// Copies the node positions and orientations of `state` into the results record.
Equilibrium record_equilibrium(const RotorModel& rotor, const State& state, double omega,
                               const ContinuationStatus& status);

}  // namespace colibri
