#include "analysis/equilibrium_point.hpp"

#include "analysis/equilibrium.hpp"

namespace colibri {

PointOutcome equilibrium_point(const CaseSpec& spec, const RotorModel& rotor,
                               const OperatingPoint& op, const WarmStart& warm,
                               PointWorkspace& workspace) {
  PointOutcome out;
  out.state = warm.state;
  const ContinuationStatus status = continue_equilibrium(
      rotor, workspace.newton, out.state, warm.omega, op.omega, warm.load, 1.0, spec.equilibrium);
  out.point.omega = op.omega;
  out.point.equilibrium = record_equilibrium(rotor, out.state, op.omega, status);
  out.status = status.converged ? PointStatus::converged : PointStatus::not_converged;
  out.message = status.message;
  return out;
}

}  // namespace colibri
