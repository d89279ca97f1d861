#include "analysis/equilibrium_point.hpp"

#include "analysis/equilibrium.hpp"

namespace colibri {

PointOutcome equilibrium_point(const CaseSpec& spec, const RotorModel& rotor,
                               const OperatingPoint& op, const WarmStart& warm,
                               PointWorkspace& workspace) {
  PointOutcome out;
  out.state = warm.state;
  // From the warm start's operating point (its speed, and the controls and flight condition
  // its state carries) to `op` at full load.
  ContinuationPath path;
  path.from = {warm.omega, warm.state.controls, warm.state.flight};
  path.to = op;
  path.load_from = warm.load;
  path.load_to = 1.0;
  const ContinuationStatus status =
      continue_equilibrium(rotor, workspace.newton, out.state, path, spec.equilibrium);
  out.point.omega = op.omega;
  out.point.equilibrium = record_equilibrium(rotor, out.state, op.omega, status);
  out.status = status.converged ? PointStatus::converged : PointStatus::not_converged;
  out.message = status.message;
  return out;
}

}  // namespace colibri
