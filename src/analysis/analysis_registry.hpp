// The analyses a case may name, one row each (STYLE.md: a registry, not a switch forest).
// A row says which top-level case keys the analysis reads, which rotors it suits, how it is
// computed (a point analysis wrapped by the one sweep, analysis/sweep.hpp, or the time
// march) and which output it writes. This file pair is the only place that compares an
// analysis name; the reader (io/case_reader.cpp), the runner (analysis/run_case.cpp) and
// the command (app/main.cpp, through io/analysis_output.hpp) ask the row.
//
// Adding an analysis: its point analysis (one file pair, analysis/point_analysis.hpp), one
// row here, its schema section (io/case_schema.cpp).
#pragma once

#include <string>
#include <vector>

#include "analysis/point_analysis.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

// The points of a sweep: one point at the case's omega, the rotor speeds of sweep.omega
// (continued from point to point), the collectives of sweep.collective, or the values of
// sweep.parameter.
enum class SweepKeys { none, rotor_speed, collective, parameter };

// What the analysis writes: sweep points (io/results_writer.hpp, io/summary.hpp) or a time
// history (io/history_writer.hpp, the march summary).
enum class AnalysisOutput { points, history };

struct AnalysisRow {
  std::string name;
  // Case keys: `sweep` the sweep section it needs (none: refused); `history` the speed and
  // march sections of a time march (needed; refused by the others, which read omega).
  SweepKeys sweep = SweepKeys::none;
  bool history = false;
  // After reading: refuses a rotor the analysis does not suit (InputError at the key at
  // fault) and resolves what depends on the analysis (eigen.frame).
  void (*admissible)(CaseSpec& c) = nullptr;
  // The point analysis the sweep runs at every point (nullptr for the time march).
  PointAnalysis point = nullptr;
  // The sweep parameter (a row of spec/sweep_parameter.cpp) when the analysis fixes it
  // (collective_sweep: rotor.collective_deg); "" takes the case's sweep.parameter.
  std::string parameter;
  bool locate_boundaries = false;  // bisects every change of stability between points
  bool reports_parameter = false;  // summaries give each point's parameter value
  AnalysisOutput output = AnalysisOutput::points;
  // Case sections it reads besides the common ones: `periodic` (the shooting settings),
  // `trim` (the trim targets) and `floquet` (the modes wanted); refused by the others.
  bool periodic = false;
  bool trim = false;
  bool floquet = false;
};

const std::vector<AnalysisRow>& analyses();
const AnalysisRow* find_analysis(const std::string& name);  // nullptr if unknown
std::vector<std::string> analysis_names();
// The row of a validated case (std::logic_error on an unknown name: the reader refuses it).
const AnalysisRow& case_analysis(const CaseSpec& c);

}  // namespace colibri
