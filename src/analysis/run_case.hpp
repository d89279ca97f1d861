// Runs the point analysis or sweep a case names (equilibrium, eigen, fan_plot,
// collective_sweep, parameter_sweep: analysis/analysis_registry.hpp) on the model it names.
// The time march has its own entry point (analysis/time_march.hpp).
#pragma once

#include "analysis/results.hpp"
#include "analysis/sweep.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

// run_sweep with the case's analysis row. Throws InputError for a model the case describes
// badly, std::runtime_error when an analysis cannot proceed (the message says which point
// and why) or when the case names the time march. Points completed before a failure have
// already been passed to `observer`.
Results run_case(const CaseSpec& spec, const PointObserver& observer);

}  // namespace colibri
