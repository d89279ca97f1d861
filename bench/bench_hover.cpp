// Benchmark: hover of the 4-blade elastic rotor of the aerodynamics issue
// (cases/hover_elastic_rotor.yaml). Prints, with accuracy and cost together:
//  1. the Newton equilibrium (from rest, continuation on Omega): compute time, and the
//     thrust error against a converged model (40 elements, 4 stations per node volume)
//     for a range of elements and aerodynamic stations;
//  2. the time-march cost per step with aerodynamics and uniform inflow, 4 blades of 5 and
//     10 elements, dt = 0.01 s, from the equilibrium (the peer code: 6.1 and 10.3 ms).
// Run from the repository root: ./build/bench/bench_hover
#include <slepcsys.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "analysis/equilibrium.hpp"
#include "analysis/time_march.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"

using namespace colibri;

namespace {

struct HoverPoint {
  double thrust = 0.0, seconds = 0.0;
  bool converged = false;
};

HoverPoint hover(CaseSpec spec, int elements, int stations) {
  spec.rotor.blade.elements = elements;
  spec.aero.stations = stations;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rotor = build_rotor_model(spec);
  NewtonSolver newton(rotor->model);
  State state = operating_state(*rotor, rotor->case_point);
  const ContinuationStatus st =
      continue_equilibrium(*rotor, newton, state, 0.0, spec.omega, 0.0, 1.0, spec.equilibrium);
  HoverPoint p;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.converged = st.converged;
  p.thrust = record_equilibrium(*rotor, state, spec.omega, st).thrust;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  int pargc = 1;
  SlepcInitialize(&pargc, &argv, nullptr, nullptr);
  const CaseSpec spec = read_case("cases/hover_elastic_rotor.yaml");
  const HoverPoint ref = hover(spec, 40, 4);
  std::printf("hover equilibrium, 4 blades, 12 rad/s; reference thrust %.8g N (40 el, 4 st)\n",
              ref.thrust);
  std::printf("%8s %9s %14s %14s %10s\n", "elements", "stations", "thrust [N]", "error",
              "time [ms]");
  for (int e : {5, 10, 20})
    for (int s : {1, 2, 4}) {
      hover(spec, e, s);  // warm (first-touch, symbolic analysis)
      const HoverPoint p = hover(spec, e, s);
      std::printf("%8d %9d %14.8g %14.3e %10.2f%s\n", e, s, p.thrust, p.thrust / ref.thrust - 1.0,
                  1e3 * p.seconds, p.converged ? "" : "  NOT CONVERGED");
    }

  std::printf("\ntime march with aerodynamics (uniform inflow), dt = 0.01 s, 300 steps\n");
  std::printf("%8s %14s %16s %14s\n", "elements", "ms per step", "Newton per step", "thrust [N]");
  for (int e : {5, 10}) {
    CaseSpec m = read_case("cases/hover_elastic_rotor_march.yaml");
    m.rotor.blade.elements = e;
    m.march.start = "equilibrium";
    m.march.t_end = 3.0;
    m.march.output_every = 100;
    LoadSpec kick;  // a flap pulse on every tip, so that Newton has work to do
    kick.r = m.rotor.blade.length;
    kick.force = Vec3(0.0, 0.0, 500.0);
    kick.history.type = "pulse";
    kick.history.t_on = 0.01;
    kick.history.t_off = 0.06;
    m.loads.push_back(kick);
    const MarchSummary s = run_march(m, nullptr, nullptr);
    std::printf("%8d %14.3f %16.2f %14.8g%s\n", e, 1e3 * s.seconds / std::max(1, s.steps),
                static_cast<double>(s.newton_iterations) / std::max(1, s.steps), s.last.thrust,
                s.completed ? "" : "  STOPPED");
  }
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  std::printf("\npeak RSS %.1f MB\n", u.ru_maxrss / 1024.0);
  SlepcFinalize();
  return 0;
}
