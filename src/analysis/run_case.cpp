#include "analysis/run_case.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/eigen_analysis.hpp"
#include "analysis/equilibrium.hpp"
#include "analysis/multiblade.hpp"
#include "rotor/rotor_model.hpp"

namespace colibri {

bool unstable(const std::vector<Mode>& modes, const Mode** least_stable) {
  const Mode* worst = nullptr;
  double size = 1.0;
  for (const Mode& m : modes) {
    size = std::max(size, m.frequency);
    if (!worst || m.real > worst->real) worst = &m;
  }
  if (least_stable) *least_stable = worst;
  return worst && worst->real > kNeutralRealPart * size;
}

namespace {

// The modes about an equilibrium, in the coordinates the case asks for (eigen.frame).
std::vector<Mode> stability_modes(const CaseSpec& spec, const RotorModel& rotor,
                                  NewtonSolver& newton, const State& state, double omega) {
  if (spec.eigen.frame == "multiblade")
    return multiblade_modes(rotor, newton.assembler(), state, omega, spec.eigen);
  return eigen_modes(rotor, state, linearize(newton.assembler(), state), spec.eigen);
}

// Bisection of each change of stability between neighbouring sweep points, each trial
// speed continued from the equilibrium on the stable/unstable side it refines.
void locate_boundaries(const CaseSpec& spec, const RotorModel& rotor, NewtonSolver& newton,
                       const std::vector<State>& states, Results& results) {
  const double tolerance = 1e-7;  // relative to the speed
  for (size_t p = 0; p + 1 < results.points.size(); ++p) {
    const bool a = unstable(results.points[p].modes), b = unstable(results.points[p + 1].modes);
    if (a == b) continue;
    double lo = results.points[p].omega, hi = results.points[p + 1].omega;
    State start = states[p];
    double start_omega = lo;
    std::string label;
    while (hi - lo > tolerance * std::max(1.0, hi)) {
      const double mid = 0.5 * (lo + hi);
      State trial = start;
      const ContinuationStatus st =
          continue_equilibrium(rotor, newton, trial, start_omega, mid, 1.0, 1.0, spec.equilibrium);
      if (!st.converged) break;  // keep the bracket found so far
      const std::vector<Mode> modes = stability_modes(spec, rotor, newton, trial, mid);
      const Mode* worst = nullptr;
      const bool u = unstable(modes, &worst);
      if (u && worst) label = worst->label;
      if (u == a) {
        lo = mid;
        start = trial;
        start_omega = mid;
      } else {
        hi = mid;
      }
    }
    StabilityBoundary boundary;
    boundary.omega = 0.5 * (lo + hi);
    boundary.becomes_unstable = !a;
    boundary.tolerance = hi - lo;
    const Mode* worst = nullptr;
    unstable(results.points[a ? p : p + 1].modes, &worst);
    boundary.label = label.empty() && worst ? worst->label : label;
    results.boundaries.push_back(boundary);
  }
}

}  // namespace

Results run_case(const CaseSpec& spec, const PointObserver& observer) {
  Results results;
  results.case_path = spec.path;
  results.case_text = spec.text;
  results.analysis = spec.analysis;
  results.frame = spec.eigen.frame;

  if (spec.analysis == "collective_sweep") {
    // Each collective is its own model (the blade root frames turn): each point starts from
    // rest and continues on Omega.
    const int count = static_cast<int>(spec.sweep_collective.size());
    for (int p = 0; p < count; ++p) {
      const auto start = std::chrono::steady_clock::now();
      CaseSpec point_spec = spec;
      point_spec.rotor.collective = spec.sweep_collective[static_cast<size_t>(p)];
      const std::unique_ptr<RotorModel> rotor = build_rotor_model(point_spec);
      NewtonSolver newton(rotor->model);
      State state = rotor->model.reference_state();
      SweepPoint point;
      point.omega = spec.omega;
      point.collective = point_spec.rotor.collective;
      const ContinuationStatus status =
          continue_equilibrium(*rotor, newton, state, 0.0, spec.omega, 0.0, 1.0, spec.equilibrium);
      point.equilibrium = record_equilibrium(*rotor, state, spec.omega, status);
      if (!status.converged) {
        std::ostringstream os;
        os << "equilibrium at collective " << point.collective * 180.0 / M_PI << " deg (point "
           << p + 1 << " of " << count << ") did not converge: " << status.message;
        throw std::runtime_error(os.str());
      }
      point.modes = stability_modes(point_spec, *rotor, newton, state, spec.omega);
      point.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      results.points.push_back(point);
      if (observer) observer(results.points.back(), p, count);
    }
    return results;
  }

  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  NewtonSolver newton(rotor->model);
  State state = rotor->model.reference_state();
  std::vector<State> states;  // each point's equilibrium (starts of the bisections)

  std::vector<double> omegas;
  if (spec.analysis == "fan_plot")
    omegas = spec.sweep_omega;
  else
    omegas.push_back(spec.omega);

  double omega_prev = 0.0;
  double load_prev = 0.0;
  const int count = static_cast<int>(omegas.size());
  for (int p = 0; p < count; ++p) {
    const auto start = std::chrono::steady_clock::now();
    SweepPoint point;
    point.omega = omegas[static_cast<size_t>(p)];
    point.collective = spec.rotor.collective;
    // Each point starts from the previous equilibrium (continuation along the sweep).
    const ContinuationStatus status = continue_equilibrium(
        *rotor, newton, state, omega_prev, point.omega, load_prev, 1.0, spec.equilibrium);
    point.equilibrium = record_equilibrium(*rotor, state, point.omega, status);
    if (!status.converged) {
      std::ostringstream os;
      os << "equilibrium at omega = " << point.omega << " rad/s (point " << p + 1 << " of " << count
         << ") did not converge: " << status.message;
      throw std::runtime_error(os.str());
    }
    omega_prev = point.omega;
    load_prev = 1.0;
    if (spec.analysis != "equilibrium") {
      point.modes = stability_modes(spec, *rotor, newton, state, point.omega);
    }
    point.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    results.points.push_back(point);
    states.push_back(state);
    if (observer) observer(results.points.back(), p, count);
  }
  if (spec.analysis == "fan_plot") locate_boundaries(spec, *rotor, newton, states, results);
  return results;
}

}  // namespace colibri
