// The one sweep (DESIGN.md: sweeps): any point analysis (analysis/point_analysis.hpp) over
// a list of values of what the analysis varies (analysis/analysis_registry.hpp): the rotor
// speed (fan_plot; a single point at the case's omega for equilibrium and eigen), or a
// parameter of spec/sweep_parameter.cpp (parameter_sweep, and collective_sweep over
// rotor.collective_deg).
//
// - Chains: the points in chains of consecutive points, each chain started from rest, so
//   that every point is computed alike by one process or by K (the same numbers, to the last
//   bit); each MPI rank takes a block of whole chains (analysis/sweep_ranks.hpp).
// - Continuation: along the rotor speed and along a parameter of the operating point
//   (controls, flight condition: inputs of the one model built for the case), each point
//   starts from the previous point's equilibrium of its chain, the speed or the operating
//   point moved along the path from the previous point's to its own; a continued point that
//   fails is computed again from rest. Any other parameter builds the model for the point,
//   and the point starts from rest.
// - Bisection: every change of stability between two points is located by one bisection on
//   the swept value, each trial a point analysis (continued along the rotor speed from the
//   bracket's stable-side equilibrium; from rest along a parameter).
// - MAC tracking of the modes from point to point (analysis/mode_tracking.hpp).
#pragma once

#include <functional>

#include "analysis/analysis_registry.hpp"
#include "analysis/results.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

// Called after each completed point (for incremental output and progress).
using PointObserver = std::function<void(const SweepPoint& point, int index, int count)>;

// The results of `analysis` on `spec` before any point: the case, the analysis, the frame
// of the modes and the swept parameter.
Results sweep_results(const CaseSpec& spec, const AnalysisRow& analysis);

// Runs the sweep of a point analysis (analysis.point != nullptr). Throws InputError for a
// model the case describes badly, std::runtime_error when a point fails (the message says
// which point and why). Points completed before a failure have already been passed to
// `observer`.
Results run_sweep(const CaseSpec& spec, const AnalysisRow& analysis, const PointObserver& observer);

}  // namespace colibri
