// Benchmark: the start of MPI, PETSc and SLEPc in a lone process (analysis/solver_runtime.hpp).
// Prints the wall and CPU time of the start and of the stop, and the CPU time spent before
// main (loading the libraries the program links). One start per process: run it several
// times and take the minimum.
//   ./build/bench/bench_startup            start_solver_runtime(), with its singleton settings
//   ./build/bench/bench_startup --before   SlepcInitialize with OMPI_MCA_ess_singleton_isolated
//                                          alone (what colibri run did before)
#include <slepcsys.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "analysis/solver_runtime.hpp"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const bool before = argc > 1 && std::strcmp(argv[1], "--before") == 0;
  const double cpu_loading = cpu_seconds();
  auto t0 = std::chrono::steady_clock::now();
  double c0 = cpu_seconds();
  if (before) {
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    SlepcInitializeNoArguments();
  } else {
    colibri::start_solver_runtime();
  }
  const double start_wall = since(t0), start_cpu = cpu_seconds() - c0;
  t0 = std::chrono::steady_clock::now();
  c0 = cpu_seconds();
  if (before)
    SlepcFinalize();
  else
    colibri::stop_solver_runtime();
  std::printf(
      "%s: start %.4f s wall (%.4f s CPU), stop %.4f s wall (%.4f s CPU), "
      "library loading %.4f s CPU\n",
      before ? "before" : "solver_runtime", start_wall, start_cpu, since(t0), cpu_seconds() - c0,
      cpu_loading);
  return 0;
}
