// Point analysis "equilibrium": the static equilibrium in the rotating hub frame at the
// operating point, by Newton with continuation from the warm start (analysis/equilibrium.hpp).
#pragma once

#include "analysis/point_analysis.hpp"

namespace colibri {

// The state of `warm` carries the operating point's controls and flight condition
// (operating_state); the speed and the load factor are continued to op.omega and 1.
PointOutcome equilibrium_point(const CaseSpec& spec, const RotorModel& rotor,
                               const OperatingPoint& op, const WarmStart& warm,
                               PointWorkspace& workspace);

}  // namespace colibri
