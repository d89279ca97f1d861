#include "analysis/eigen_point.hpp"

#include "analysis/eigen_analysis.hpp"
#include "analysis/equilibrium_point.hpp"
#include "analysis/multiblade.hpp"
#include "solve/newton.hpp"

namespace colibri {

PointOutcome eigen_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                         const WarmStart& warm, PointWorkspace& workspace) {
  PointOutcome out = equilibrium_point(spec, rotor, op, warm, workspace);
  if (out.status != PointStatus::converged) return out;
  NewtonSolver& newton = workspace.newton;
  if (spec.eigen.frame == "multiblade")
    out.point.modes = multiblade_modes(rotor, newton.assembler(), out.state, op.omega, spec.eigen);
  else
    out.point.modes =
        eigen_modes(rotor, out.state, linearize(newton.assembler(), out.state), spec.eigen);
  return out;
}

}  // namespace colibri
