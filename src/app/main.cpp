// colibri: the command-line program.
//   colibri run CASE [--output FILE.h5] [--summary FILE.json] [--quiet]
//   mpirun -np K colibri run CASE ...   (sweep points spread over K ranks)
//   colibri check CASE
//   colibri template
//   colibri schema [DOC]
// Exit status: 0 success, 1 an analysis failed (results so far are kept), 2 bad input.
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "analysis/solver_runtime.hpp"
#include "analysis/sweep_ranks.hpp"
#include "io/analysis_output.hpp"
#include "io/case_reader.hpp"
#include "io/case_schema.hpp"
#include "spec/input_error.hpp"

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

// Under mpirun, sweep points spread over the ranks (analysis/sweep_ranks.hpp); rank 0 alone
// writes the results file, the summary and the terminal output. The case's analysis row
// (analysis/analysis_registry.hpp) says what runs and what is written (io/analysis_output.hpp).
int run(const std::string& case_path, const std::string& output, const std::string& summary,
        bool quiet) {
  const colibri::CaseSpec spec = colibri::read_case(case_path);
  return colibri::run_analysis(spec, {output.empty() ? spec.output : output, summary, quiet});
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
      // MPI, PETSc and SLEPc start when an analysis needs them (analysis/solver_runtime.hpp):
      // under mpirun here, on every rank (Ranks::world); in a lone process at the first
      // eigenproblem, if any.
      g_rank = colibri::Ranks::world().rank;
      int status = 1;
      try {
        status = run(case_path, output, summary, quiet);
      } catch (...) {
        colibri::stop_solver_runtime();
        throw;
      }
      colibri::stop_solver_runtime();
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
