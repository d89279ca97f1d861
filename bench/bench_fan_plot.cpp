// Benchmark: the 13-point fan plot of cases/fan_plot_uniform_beam.yaml at 4..64 elements.
// Prints, per refinement, the largest relative error of flap 1-3 against Wright et al.
// (1982) over lambda = 0..12, the wall time of the sweep, the compute time per point
// (equilibrium + eigen) and the peak resident memory. Run from the repository root:
//   ./build/bench/bench_fan_plot
#include <slepcsys.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/run_case.hpp"
#include "io/case_reader.hpp"
#include "io/reference_table.hpp"

using namespace colibri;

int main(int argc, char** argv) {
  SlepcInitialize(&argc, &argv, nullptr, nullptr);
  std::vector<std::vector<double>> table;
  try {
    table = read_reference_table("tests/data/rotating_beam_uniform_flap_wright1982.csv");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s (run from the repository root)\n", e.what());
    return 2;
  }
  if (table.size() != 13) {
    std::fprintf(stderr, "run from the repository root (tests/data/ not found)\n");
    return 2;
  }
  std::printf("%8s %14s %12s %16s %14s %12s\n", "elements", "max flap err", "sweep [s]",
              "per point [ms]", "max pt [ms]", "peak RSS MB");
  for (int n : {4, 8, 16, 32, 64}) {
    CaseSpec spec = read_case("cases/fan_plot_uniform_beam.yaml");
    spec.rotor.blade.elements = n;
    spec.output.clear();
    const auto t0 = std::chrono::steady_clock::now();
    const Results r = run_case(spec, nullptr);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double err = 0.0, total = 0.0, worst = 0.0;
    for (size_t p = 0; p < r.points.size(); ++p) {
      total += r.points[p].seconds;
      worst = std::max(worst, r.points[p].seconds);
      for (int k = 1; k <= 3; ++k) {
        const double f = table[p][static_cast<size_t>(k)];
        double best = 1e300;
        for (const Mode& m : r.points[p].modes)
          best = std::min(best, std::abs(m.frequency / f - 1.0));
        err = std::max(err, best);
      }
    }
    rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    std::printf("%8d %13.4f%% %12.3f %16.2f %14.2f %12.1f\n", n, 100.0 * err, wall,
                1e3 * total / r.points.size(), 1e3 * worst, ru.ru_maxrss / 1024.0);
  }
  SlepcFinalize();
  return 0;
}
