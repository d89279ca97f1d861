// Benchmark: the periodic orbit and the wind-tunnel trim (issue 13) on the rigid rotor of
// cases/rigid_rotor_trim.yaml (3 blades, mu = 0.3). Prints, accuracy and cost together:
//  1. the orbit at the trimmed controls against steps per revolution: the error of the
//     mean thrust and of blade 1's flap harmonics against 1440 steps, wall time, shooting
//     iterations and revolutions;
//  2. shooting against the march to settlement (the same map, revolution after revolution,
//     until the same periodicity residual): revolutions and wall time to 1e-9;
//  3. the trim from the hover collective (a cold start) and the trim sweep of
//     cases/rigid_rotor_trim_sweep.yaml (mu = 0 .. 0.4, 9 points): wall time, iterations;
//  peak RSS at the end.
// Run from the repository root: ./build/bench/bench_periodic
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "analysis/analysis_registry.hpp"
#include "analysis/periodic_point.hpp"
#include "analysis/sweep.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "solve/newton.hpp"

using namespace colibri;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Orbit {
  OrbitRecord record;
  double seconds = 0.0;
  bool converged = false;
  double application_ms = 0.0;  // one vector through the stored step transitions
};

// The orbit at `op` from the axial-flight equilibrium, `steps` per revolution.
Orbit orbit(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op, int steps,
            bool newton, int max_iterations) {
  const auto t0 = std::chrono::steady_clock::now();
  NewtonSolver solver(rotor.model);
  PointWorkspace workspace{solver};
  const WarmStart rest(operating_state(rotor, op), 0.0, 0.0);
  OrbitStart guess;
  Equilibrium frozen;
  std::string message;
  Orbit out;
  if (!orbit_guess(spec, rotor, op, rest, workspace, guess, frozen, message)) return out;
  ShootingOptions o = shooting_options(spec.periodic);
  o.steps_per_revolution = steps;
  o.newton = newton;
  o.max_iterations = max_iterations;
  o.tolerance = 1e-9;
  ShootingWorkspace factor;
  const PeriodicOrbit p = solve_periodic_orbit(rotor, op, guess, o, factor);
  out.seconds = seconds_since(t0);
  if (newton && factor.revolution.complete()) {
    // The cost unit of GMRES and Krylov-Schur: one application of the stored transitions.
    const auto t1 = std::chrono::steady_clock::now();
    Eigen::MatrixXd y = Eigen::MatrixXd::Ones(factor.revolution.rows(), 1), py;
    const int applications = 20;
    for (int i = 0; i < applications; ++i) factor.revolution.apply(y, py);
    out.application_ms = 1e3 * seconds_since(t1) / applications;
  }
  out.converged = p.converged;
  if (p.converged) out.record = orbit_record(rotor, op, p);
  out.record.revolutions = p.revolutions;
  out.record.iterations = p.iterations;
  out.record.residual = p.residual;
  return out;
}

// Shooting against the march to settlement (the same map, revolution after revolution) on
// an elastic case at 120 steps per revolution, to the residual 1e-9.
void shooting_against_settling(const char* path) {
  const CaseSpec e = read_case(path);
  const auto elastic = build_rotor_model(e);
  const Orbit shoot = orbit(e, *elastic, elastic->case_point, 120, true, 20);
  const Orbit settle = orbit(e, *elastic, elastic->case_point, 120, false, 3000);
  std::printf("   shooting: %d revolutions (%d with transitions), %.2f s; march to settlement: "
              "%d revolutions, %.2f s (%s); %.1fx; one application of the stored step "
              "transitions %.2f ms\n",
              shoot.record.revolutions, shoot.record.transition_revolutions, shoot.seconds,
              settle.record.revolutions, settle.seconds,
              settle.converged ? "settled" : "NOT settled", settle.seconds / shoot.seconds,
              shoot.application_ms);
}

}  // namespace

int main() {
  const CaseSpec spec = read_case("cases/rigid_rotor_trim.yaml");
  const auto rotor = build_rotor_model(spec);
  // The trimmed controls of the case (as its summary reports them).
  OperatingPoint op = rotor->case_point;
  op.controls = {6.19593047 * M_PI / 180, 1.34497007 * M_PI / 180, -3.72690750 * M_PI / 180};

  const Orbit ref = orbit(spec, *rotor, op, 1440, true, 20);
  std::printf("1. periodic orbit, rigid rotor at mu = 0.3, trimmed controls; reference 1440 "
              "steps per revolution: thrust %.9g N, beta0 %.9f, beta1c %.3e, beta1s %.3e rad\n",
              ref.record.thrust, ref.record.flap0, ref.record.flap1c, ref.record.flap1s);
  std::printf("%6s %12s %12s %12s %10s %6s %6s\n", "steps", "thrust err", "beta0 err",
              "beta1 err", "wall [ms]", "iter", "revs");
  for (int steps : {45, 90, 180, 360, 720}) {
    orbit(spec, *rotor, op, steps, true, 20);  // warm (first touch)
    const Orbit o = orbit(spec, *rotor, op, steps, true, 20);
    const double b1 = std::hypot(o.record.flap1c - ref.record.flap1c,
                                 o.record.flap1s - ref.record.flap1s);
    std::printf("%6d %12.3e %12.3e %12.3e %10.2f %6d %6d\n", steps,
                std::abs(o.record.thrust / ref.record.thrust - 1.0),
                std::abs(o.record.flap0 - ref.record.flap0), b1, 1e3 * o.seconds,
                o.record.iterations, o.record.revolutions);
  }

  std::printf("\n2. to a periodicity residual of 1e-9 from the same first guess, 180 steps per "
              "revolution:\n");
  const Orbit shoot = orbit(spec, *rotor, op, 180, true, 20);
  const Orbit settle = orbit(spec, *rotor, op, 180, false, 2000);
  std::printf("   shooting: %d revolutions, %.2f ms; march to settlement: %d revolutions, "
              "%.2f ms (%s); %.0fx\n",
              shoot.record.revolutions, 1e3 * shoot.seconds, settle.record.revolutions,
              1e3 * settle.seconds, settle.converged ? "settled" : "NOT settled",
              settle.seconds / shoot.seconds);

  std::printf("\n3. trims (whole analyses, model built once each):\n");
  for (const char* path : {"cases/rigid_rotor_trim.yaml", "cases/rigid_rotor_trim_sweep.yaml"}) {
    const CaseSpec c = read_case(path);
    const auto t0 = std::chrono::steady_clock::now();
    const Results r = run_sweep(c, case_analysis(c), nullptr);
    const double s = seconds_since(t0);
    int iterations = 0, revolutions = 0;
    for (const SweepPoint& p : r.points) {
      iterations += p.orbit.trim_iterations;
      revolutions += p.orbit.revolutions;
    }
    std::printf("   %-36s %zu point%s, %.3f s, %d trim iterations, %d revolutions\n", path,
                r.points.size(), r.points.size() == 1 ? " " : "s", s, iterations, revolutions);
  }
  std::printf("\n4. elastic articulated rotor under cyclic (cases/articulated_rotor_cyclic_periodic"
              ".yaml), 120 steps per revolution, to a periodicity residual of 1e-9:\n");
  shooting_against_settling("cases/articulated_rotor_cyclic_periodic.yaml");
  std::printf("\n5. 4-blade elastic hingeless rotor in forward flight, mu = 0.2, no trim "
              "(cases/forward_flight_periodic.yaml, 10 elements per blade, 481 dofs), 120 steps "
              "per revolution, to a periodicity residual of 1e-9:\n");
  shooting_against_settling("cases/forward_flight_periodic.yaml");
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("\npeak RSS %.1f MB\n", usage.ru_maxrss / 1024.0);
  return 0;
}
