// colibri: the command-line program.
//   colibri run CASE [--output FILE.h5] [--summary FILE.json] [--quiet]
//   mpirun -np K colibri run CASE ...   (sweep points spread over K ranks)
//   colibri check CASE
//   colibri template
//   colibri schema [DOC]
// Exit status: 0 success, 1 an analysis failed (results so far are kept), 2 bad input.
#include <mpi.h>
#include <slepcsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "analysis/run_case.hpp"
#include "analysis/sweep_ranks.hpp"
#include "analysis/time_march.hpp"
#include "io/case_reader.hpp"
#include "io/case_schema.hpp"
#include "io/history_writer.hpp"
#include "io/results_writer.hpp"
#include "io/summary.hpp"
#include "spec/input_error.hpp"
#include "spec/sweep_parameter.hpp"

namespace {

int g_rank = 0;  // MPI rank once PETSc is up (error messages from rank 0 only)

const char* kUsage =
    "usage: colibri run CASE [--output FILE.h5] [--summary FILE.json] [--quiet]\n"
    "       colibri check CASE      validate a case file without running it\n"
    "       colibri template        print every case key with its default, unit and meaning\n"
    "       colibri schema [DOC]    print the case key tables, or DOC (docs/case_schema.md)\n"
    "                               with its key tables regenerated\n"
    "       colibri --help | --version\n"
    "Exit status: 0 ok, 1 analysis failed (results so far are kept), 2 bad input.\n";

int usage_error(const std::string& what) {
  std::cerr << "error: " << what << "\n" << kUsage;
  return 2;
}

// A time march: records go to the HDF5 history file as they come (flushed every
// march.flush_every records); a progress line every half second.
int run_march(const colibri::CaseSpec& spec, const std::string& output, const std::string& summary,
              bool quiet) {
  std::unique_ptr<colibri::HistoryWriter> writer;
  auto wall0 = std::chrono::steady_clock::now();
  auto last_print = wall0;
  auto on_start = [&](const std::vector<std::vector<int>>& blade_nodes,
                      const std::vector<std::string>& coordinate_labels) {
    if (!output.empty())
      writer = std::make_unique<colibri::HistoryWriter>(output, spec.path, spec.text, blade_nodes,
                                                        spec.march.flush_every, coordinate_labels);
  };
  long iterations = 0;
  auto observer = [&](const colibri::TimeRecord& r, int step, int total) {
    if (writer) writer->append(r);
    iterations += r.newton_iterations;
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
  const colibri::MarchSummary result = colibri::run_march(spec, on_start, observer);
  if (writer) writer->close();
  std::cout << colibri::march_summary_table(spec, result);
  if (!summary.empty()) {
    std::ofstream out(summary);
    out << colibri::march_summary_json(spec, result);
    if (!out) throw std::runtime_error("cannot write the summary file '" + summary + "'");
  }
  if (!result.completed) {
    std::cerr << "error: the time march stopped at t = " << result.time << " s: " << result.message
              << "\n";
    if (writer) std::cerr << "the records up to then are in " << output << "\n";
    return 1;
  }
  return 0;
}

// Under mpirun, sweep points spread over the ranks (analysis/sweep_ranks.hpp); rank 0 alone
// writes the results file, the summary and the terminal output.
int run(const std::string& case_path, std::string output, const std::string& summary, bool quiet) {
  const colibri::Ranks ranks = colibri::Ranks::world();
  const bool root = ranks.rank == 0;
  const colibri::CaseSpec spec = colibri::read_case(case_path);
  if (output.empty()) output = spec.output;
  if (spec.analysis == "march") {
    // A time march is one history: rank 0 runs it, the others have nothing to do.
    if (!root) return 0;
    if (ranks.size > 1 && !quiet)
      std::fprintf(stderr, "note: a time march runs on one process; ranks 1..%d idle\n",
                   ranks.size - 1);
    return run_march(spec, output, summary, quiet);
  }
  if (!root) {
    output.clear();
    quiet = true;
  }
  if (root && ranks.size > 1 && !quiet)
    std::fprintf(stderr, "sweep points spread over %d MPI ranks\n", ranks.size);
  std::unique_ptr<colibri::ResultsWriter> writer;
  if (!output.empty()) {
    try {
      writer = std::make_unique<colibri::ResultsWriter>(output, spec.path, spec.text,
                                                        spec.analysis, spec.eigen.frame);
    } catch (const std::exception& e) {
      // The other ranks would wait for rank 0 in the sweep's gather: stop them all.
      if (ranks.size > 1) {
        std::cerr << "error: " << e.what() << "\n";
        MPI_Abort(PETSC_COMM_WORLD, 1);
      }
      throw;
    }
  }
  colibri::Results partial;
  partial.case_path = spec.path;
  partial.case_text = spec.text;
  partial.analysis = spec.analysis;
  partial.frame = spec.eigen.frame;
  partial.neutral_damping_ratio = spec.eigen.neutral_damping_ratio;
  partial.parameter =
      spec.analysis == "collective_sweep" ? std::string("rotor.collective_deg") : spec.sweep_parameter;
  auto observer = [&](const colibri::SweepPoint& point, int index, int count) {
    if (writer) writer->write_point(point);
    partial.points.push_back(point);
    if (quiet) return;
    std::string where;
    if (spec.analysis == "parameter_sweep") {
      const colibri::SweepParameter* p = colibri::find_sweep_parameter(spec.sweep_parameter);
      char buf[160];
      std::snprintf(buf, sizeof buf, "  %s %.6g %s", spec.sweep_parameter.c_str(),
                    point.parameter / p->to_si, p->unit.c_str());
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
    partial.boundaries = colibri::run_case(spec, observer).boundaries;
    if (!quiet)
      std::fprintf(stderr, "%s: %zu point%s, %zu stability boundar%s, %.3f s on %d rank%s\n",
                   spec.analysis.c_str(), partial.points.size(),
                   partial.points.size() == 1 ? "" : "s", partial.boundaries.size(),
                   partial.boundaries.size() == 1 ? "y" : "ies",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
                   ranks.size, ranks.size == 1 ? "" : "s");
    if (writer) writer->write_boundaries(partial.boundaries);
  } catch (const colibri::InputError&) {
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
  std::cout << colibri::summary_table(partial);
  if (!summary.empty()) colibri::write_summary_json(partial, summary);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("no command given");
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  if (command == "--version") {
    std::cout << "colibri " << COLIBRI_VERSION << "\n";
    return 0;
  }
  try {
    if (command == "template") {
      std::cout << colibri::case_template();
      return 0;
    }
    if (command == "schema") {
      if (argc > 3) return usage_error("schema takes at most one file");
      if (argc == 2) {
        std::cout << colibri::schema_tables();
        return 0;
      }
      std::ifstream in(argv[2]);
      if (!in) return usage_error(std::string("cannot open '") + argv[2] + "'");
      std::ostringstream doc;
      doc << in.rdbuf();
      std::cout << colibri::regenerate_schema_doc(doc.str());
      return 0;
    }
    if (command == "check") {
      if (argc != 3) return usage_error("check takes exactly one case file");
      colibri::read_case(argv[2]);
      std::cout << "ok: " << argv[2] << "\n";
      return 0;
    }
    if (command == "run") {
      std::string case_path, output, summary;
      bool quiet = false;
      for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--output" || a == "-o") && i + 1 < argc)
          output = argv[++i];
        else if (a == "--summary" && i + 1 < argc)
          summary = argv[++i];
        else if (a == "--quiet" || a == "-q")
          quiet = true;
        else if (!a.empty() && a[0] == '-')
          return usage_error("unknown option '" + a + "'");
        else if (case_path.empty())
          case_path = a;
        else
          return usage_error("more than one case file given");
      }
      if (case_path.empty()) return usage_error("run needs a case file");
      // PETSc/SLEPc only for analyses; no PETSc options are read from the command line.
      // A lone process skips Open MPI's singleton server start-up (about 0.2 s).
      setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
      int pargc = 1;
      char** pargv = argv;
      SlepcInitialize(&pargc, &pargv, nullptr, nullptr);
      g_rank = colibri::Ranks::world().rank;
      int status = 1;
      try {
        status = run(case_path, output, summary, quiet);
      } catch (...) {
        SlepcFinalize();
        throw;
      }
      SlepcFinalize();
      return status;
    }
    return usage_error("unknown command '" + command + "'");
  } catch (const colibri::InputError& e) {
    // Every rank reads the case and fails alike: one message.
    if (g_rank == 0) std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    if (g_rank == 0) std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
