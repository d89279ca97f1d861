// Benchmark: time-march cost of four cantilever blades with 10 elements each at 12 rad/s,
// 360 steps per revolution (issue 3): the 10 m blade of m = 10 kg/m, EI_flap = 1e5,
// EI_lag = 4e5, GJ = 1e5 N m^2, EA = 1e9 N, started from the hover equilibrium with a tip
// flap impulse on blade 1. Prints the cost per step and per revolution, Newton iterations
// and factorizations per step, and peak memory. Run: ./build/bench/bench_march [revolutions]
#include <slepcsys.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "analysis/time_march.hpp"
#include "structure/section_law.hpp"

using namespace colibri;

int main(int argc, char** argv) {
  const double revolutions = argc > 1 ? std::atof(argv[1]) : 5.0;
  int pargc = 1;
  SlepcInitialize(&pargc, &argv, nullptr, nullptr);
  CaseSpec spec;
  spec.path = "<bench_march>";
  spec.analysis = "march";
  spec.rotor.blades = 4;
  spec.rotor.blade.length = 10.0;
  spec.rotor.blade.elements = 10;
  SectionSpec s;
  s.stiffness = stiffness_from_engineering(1e9, 3e8, 3e8, 1e5, 1e5, 4e5, 0, 0, 0, 0);
  s.mass = 10.0;
  s.inertia = Vec3(0.02, 0.01, 0.01).asDiagonal();
  spec.rotor.blade.sections.push_back(s);
  LoadSpec kick;  // a 0.05 s flap pulse at the tip of every blade
  kick.r = 10.0;
  kick.force = Vec3(0.0, 0.0, 2e3);
  kick.history.type = "pulse";
  kick.history.t_on = 0.0;
  kick.history.t_off = 0.05;
  spec.loads.push_back(kick);
  spec.speed.omega = 12.0;
  const double period = 2.0 * M_PI / 12.0;
  spec.march.dt = period / 360.0;
  spec.march.t_end = revolutions * period;
  spec.march.output_every = 1000000;
  long steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const MarchSummary r =
      run_march(spec, nullptr, [&](const TimeRecord&, int n, int) { steps = n; });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  std::printf("4 blades x 10 elements, 12 rad/s, 360 steps/rev, %.1f revolutions (%d steps): %s\n",
              revolutions, r.steps, r.completed ? "completed" : r.message.c_str());
  std::printf("  compute %.3f s (march incl. set-up and equilibrium), wall %.3f s\n", r.seconds,
              wall);
  std::printf("  %.4f ms per step, %.1f ms per revolution\n", 1e3 * r.seconds / r.steps,
              1e3 * r.seconds / revolutions);
  std::printf("  %.2f Newton iterations and %.3f factorizations per step; peak RSS %.1f MB\n",
              static_cast<double>(r.newton_iterations) / r.steps,
              static_cast<double>(r.factorizations) / r.steps, ru.ru_maxrss / 1024.0);
  std::printf("  final tip flap of blade 1: %.6e m; %d cut steps\n", r.last.tip_deflection(0, 2),
              r.cut_steps);
  SlepcFinalize();
  return r.completed ? 0 : 1;
}
