// Point analysis "eigen": the equilibrium at the operating point (equilibrium_point), then
// the modes about it, in the coordinates the case asks for (eigen.frame: the rotating hub
// frame, analysis/eigen_analysis.hpp, or multiblade coordinates, analysis/multiblade.hpp).
#pragma once

#include "analysis/point_analysis.hpp"

namespace colibri {

PointOutcome eigen_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                         const WarmStart& warm, PointWorkspace& workspace);

}  // namespace colibri
