// Runs the analysis a case names and writes its output: the command's `run` (app/main.cpp).
// The analysis row (analysis/analysis_registry.hpp) names its output; this file holds one
// writer per output (a table, not a switch): sweep points to the HDF5 results file
// (io/results_writer.hpp), the JSON and terminal summaries (io/summary.hpp); a time history
// to the HDF5 history file (io/history_writer.hpp) and the march summary.
#pragma once

#include <string>

#include "spec/case_spec.hpp"

namespace colibri {

struct RunOptions {
  std::string output;   // HDF5 file ("" = none)
  std::string summary;  // JSON summary file ("" = none)
  bool quiet = false;   // no progress lines on stderr
};

// Runs `spec` on this MPI rank (sweep points spread over the ranks; rank 0 alone writes the
// files and the terminal output) and returns the exit status: 0 success, 1 the analysis
// failed (results of completed points kept). Throws InputError for bad input.
int run_analysis(const CaseSpec& spec, RunOptions options);

}  // namespace colibri
