// Runs the analysis a case names (equilibrium, eigen, fan_plot) on the model it names.
#pragma once

#include <functional>

#include "analysis/results.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

// Called after each completed point (for incremental output and progress).
using PointObserver = std::function<void(const SweepPoint& point, int index, int count)>;

// Throws InputError for a model the case describes badly, std::runtime_error when an
// analysis cannot proceed (the message says which point and why). Points completed before
// a failure have already been passed to `observer`.
Results run_case(const CaseSpec& spec, const PointObserver& observer);

}  // namespace colibri
