#include "io/analysis_output.hpp"

#include <mpi.h>
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

#include "analysis/analysis_registry.hpp"
#include "analysis/sweep.hpp"
#include "analysis/sweep_ranks.hpp"
#include "analysis/time_march.hpp"
#include "io/history_writer.hpp"
#include "io/results_writer.hpp"
#include "io/summary.hpp"
#include "spec/input_error.hpp"
#include "spec/sweep_parameter.hpp"

namespace colibri {

namespace {

// A time march: records go to the HDF5 history file as they come (flushed every
// march.flush_every records); a progress line every half second. A time march is one
// history: rank 0 runs it, the others have nothing to do.
int run_history(const CaseSpec& spec, const AnalysisRow&, RunOptions options) {
  const Ranks ranks = Ranks::world();
  if (ranks.rank != 0) return 0;
  const bool quiet = options.quiet;
  if (ranks.size > 1 && !quiet)
    std::fprintf(stderr, "note: a time march runs on one process; ranks 1..%d idle\n",
                 ranks.size - 1);
  std::unique_ptr<HistoryWriter> writer;
  auto wall0 = std::chrono::steady_clock::now();
  auto last_print = wall0;
  auto on_start = [&](const std::vector<std::vector<int>>& blade_nodes,
                      const std::vector<std::string>& coordinate_labels) {
    if (!options.output.empty())
      writer = std::make_unique<HistoryWriter>(options.output, spec.path, spec.text, blade_nodes,
                                               spec.march.flush_every, coordinate_labels);
  };
  auto observer = [&](const TimeRecord& r, int step, int total) {
    if (writer) writer->append(r);
    if (quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (step != total && std::chrono::duration<double>(now - last_print).count() < 0.5) return;
    last_print = now;
    const double elapsed = std::chrono::duration<double>(now - wall0).count();
    const double left = step > 0 ? elapsed * (total - step) / step : 0.0;
    std::fprintf(stderr,
                 "t %.4g s  step %d/%d  rev %.2f  Omega %.4g rad/s  tip flap %.4g m  "
                 "Newton %d  ETA %.1f s\n",
                 r.time, step, total, r.azimuth / (2.0 * M_PI), r.omega,
                 r.tip_deflection.rows() ? r.tip_deflection(0, 2) : 0.0, r.newton_iterations, left);
  };
  const MarchSummary result = run_march(spec, on_start, observer);
  if (writer) writer->close();
  std::cout << march_summary_table(spec, result);
  if (!options.summary.empty()) {
    std::ofstream out(options.summary);
    out << march_summary_json(spec, result);
    if (!out) throw std::runtime_error("cannot write the summary file '" + options.summary + "'");
  }
  if (!result.completed) {
    std::cerr << "error: the time march stopped at t = " << result.time << " s: " << result.message
              << "\n";
    if (writer) std::cerr << "the records up to then are in " << options.output << "\n";
    return 1;
  }
  return 0;
}

// A sweep of a point analysis: every point written to the HDF5 results file as it comes
// (flushed after each), a progress line per point, the summaries at the end. Under mpirun
// rank 0 alone writes (analysis/sweep_ranks.hpp).
int run_points(const CaseSpec& spec, const AnalysisRow& analysis, RunOptions options) {
  const Ranks ranks = Ranks::world();
  const bool root = ranks.rank == 0;
  if (!root) {
    options.output.clear();
    options.quiet = true;
  }
  const bool quiet = options.quiet;
  const std::string& output = options.output;
  if (root && ranks.size > 1 && !quiet)
    std::fprintf(stderr, "sweep points spread over %d MPI ranks\n", ranks.size);
  std::unique_ptr<ResultsWriter> writer;
  if (!output.empty()) {
    try {
      writer = std::make_unique<ResultsWriter>(output, spec.path, spec.text, spec.analysis,
                                               spec.eigen.frame);
    } catch (const std::exception& e) {
      // The other ranks would wait for rank 0 in the sweep's gather: stop them all.
      if (ranks.size > 1) {
        std::cerr << "error: " << e.what() << "\n";
        MPI_Abort(PETSC_COMM_WORLD, 1);
      }
      throw;
    }
  }
  Results partial = sweep_results(spec, analysis);
  const SweepParameter* parameter =
      analysis.reports_parameter ? find_sweep_parameter(partial.parameter) : nullptr;
  auto observer = [&](const SweepPoint& point, int index, int count) {
    if (writer) writer->write_point(point);
    partial.points.push_back(point);
    if (quiet) return;
    std::string where;
    if (parameter) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "  %s %.6g %s", parameter->name.c_str(),
                    point.parameter / parameter->to_si, parameter->unit.c_str());
      where = buf;
    }
    std::fprintf(stderr,
                 "point %d/%d  omega %.4g rad/s  collective %.4g deg%s  %d Newton iterations  "
                 "%zu modes  %.3f s\n",
                 index + 1, count, point.omega, point.collective * 180.0 / M_PI, where.c_str(),
                 point.equilibrium.newton_iterations, point.modes.size(), point.seconds);
  };
  int status = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    partial.boundaries = run_sweep(spec, analysis, observer).boundaries;
    if (!quiet)
      std::fprintf(stderr, "%s: %zu point%s, %zu stability boundar%s, %.3f s on %d rank%s\n",
                   spec.analysis.c_str(), partial.points.size(),
                   partial.points.size() == 1 ? "" : "s", partial.boundaries.size(),
                   partial.boundaries.size() == 1 ? "y" : "ies",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
                   ranks.size, ranks.size == 1 ? "" : "s");
    if (writer) writer->write_boundaries(partial.boundaries);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    if (!root) return 1;
    std::cerr << "error: " << e.what() << "\n";
    if (writer)
      std::cerr << "results of the " << partial.points.size() << " completed points are in "
                << output << "\n";
    status = 1;
  }
  if (writer) writer->close();
  if (!root) return status;
  std::cout << summary_table(partial);
  if (!options.summary.empty()) write_summary_json(partial, options.summary);
  return status;
}

// One writer per output of the analysis rows.
struct OutputRow {
  AnalysisOutput output;
  int (*run)(const CaseSpec&, const AnalysisRow&, RunOptions);
};

const OutputRow kOutputs[] = {
    {AnalysisOutput::points, run_points},
    {AnalysisOutput::history, run_history},
};

}  // namespace

int run_analysis(const CaseSpec& spec, RunOptions options) {
  const AnalysisRow& analysis = case_analysis(spec);
  for (const OutputRow& row : kOutputs)
    if (row.output == analysis.output) return row.run(spec, analysis, std::move(options));
  throw std::logic_error("analysis " + analysis.name + " has no output writer");
}

}  // namespace colibri
