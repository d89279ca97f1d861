#include "analysis/run_case.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "analysis/eigen_analysis.hpp"
#include "analysis/equilibrium.hpp"
#include "analysis/mode_tracking.hpp"
#include "analysis/multiblade.hpp"
#include "analysis/sweep_ranks.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "spec/sweep_parameter.hpp"

namespace colibri {

bool unstable(const std::vector<Mode>& modes, const Mode** least_stable, double neutral_ratio) {
  const Mode* worst = nullptr;
  double size = 1.0;
  for (const Mode& m : modes) {
    size = std::max(size, m.frequency);
    if (!worst || m.real > worst->real) worst = &m;
  }
  // The least stable mode: the fastest-growing one of those that count as growing, or the
  // largest real part.
  const Mode* growing = nullptr;
  for (const Mode& m : modes)
    if (m.real > kNeutralRealPart * size && -m.damping_ratio > neutral_ratio &&
        (!growing || m.real > growing->real))
      growing = &m;
  if (least_stable) *least_stable = growing ? growing : worst;
  return growing != nullptr;
}

namespace {

// Sweep chains (see run_case): at most kMaxChains, each at least kMinChainLength points.
constexpr int kMaxChains = 16;
constexpr int kMinChainLength = 2;

// A sweep point whose equilibrium did not converge (the message says where and why).
struct PointFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The modes about an equilibrium, in the coordinates the case asks for (eigen.frame).
std::vector<Mode> stability_modes(const CaseSpec& spec, const RotorModel& rotor,
                                  NewtonSolver& newton, const State& state, double omega) {
  if (spec.eigen.frame == "multiblade")
    return multiblade_modes(rotor, newton.assembler(), state, omega, spec.eigen);
  return eigen_modes(rotor, state, linearize(newton.assembler(), state), spec.eigen);
}

// Bisection of each change of stability between sweep points p and p + 1 for the points
// p = first .. first + states.size() - 1 this rank computed (states[p - first] is point p's
// equilibrium), each trial speed continued from the equilibrium on the side it refines.
std::vector<StabilityBoundary> locate_boundaries(const CaseSpec& spec, const RotorModel& rotor,
                                                 NewtonSolver& newton,
                                                 const std::vector<State>& states, int first,
                                                 const std::vector<SweepPoint>& points) {
  const double tolerance = 1e-7;  // relative to the speed
  std::vector<StabilityBoundary> boundaries;
  for (size_t local = 0; local < states.size(); ++local) {
    const size_t p = static_cast<size_t>(first) + local;
    if (p + 1 >= points.size()) break;
    const double neutral = spec.eigen.neutral_damping_ratio;
    const bool a = unstable(points[p].modes, nullptr, neutral),
               b = unstable(points[p + 1].modes, nullptr, neutral);
    if (a == b) continue;
    double lo = points[p].omega, hi = points[p + 1].omega;
    State start = states[local];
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
      const bool u = unstable(modes, &worst, neutral);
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
    unstable(points[a ? p : p + 1].modes, &worst, neutral);
    boundary.label = label.empty() && worst ? worst->label : label;
    boundaries.push_back(boundary);
  }
  return boundaries;
}

// The case value of a parameter sweep's SI value (degrees for the collective).
double display_value(const CaseSpec& spec, double si) {
  if (spec.analysis == "collective_sweep") return si * 180.0 / M_PI;
  const SweepParameter* p = find_sweep_parameter(spec.sweep_parameter);
  return p ? si / p->to_si : si;
}

// The parameter a collective or parameter sweep varies.
const SweepParameter& swept_parameter(const CaseSpec& spec) {
  return *find_sweep_parameter(spec.analysis == "collective_sweep" ? "rotor.collective_deg"
                                                                   : spec.sweep_parameter);
}

// One point of a collective or parameter sweep: the value applied, the equilibrium at
// spec.omega continued from rest, the modes about it. A parameter of the operating point
// (controls, flight condition) is an input of the shared model `rotor`; any other changes
// the model, which is then built for the point. Throws PointFailure when the equilibrium
// does not converge.
SweepPoint independent_point(const CaseSpec& spec, double value, const RotorModel& rotor,
                             NewtonSolver& newton, std::ostringstream& where) {
  const SweepParameter& parameter = swept_parameter(spec);
  CaseSpec point_spec = spec;
  parameter.apply(point_spec, value);
  std::unique_ptr<RotorModel> own;
  std::unique_ptr<NewtonSolver> own_newton;
  if (!parameter.operating_point) {
    own = build_rotor_model(point_spec);
    own_newton = std::make_unique<NewtonSolver>(own->model);
  }
  const RotorModel& model = own ? *own : rotor;
  NewtonSolver& solver = own ? *own_newton : newton;
  State s = operating_state(model, case_operating_point(point_spec));
  SweepPoint point;
  point.omega = spec.omega;
  point.collective = point_spec.rotor.collective;
  point.parameter = value;
  const ContinuationStatus status =
      continue_equilibrium(model, solver, s, 0.0, spec.omega, 0.0, 1.0, spec.equilibrium);
  point.equilibrium = record_equilibrium(model, s, spec.omega, status);
  where << "equilibrium at " << parameter.name << " = " << display_value(spec, value);
  if (!status.converged) {
    where << " did not converge: " << status.message;
    throw PointFailure(where.str());
  }
  point.modes = stability_modes(point_spec, model, solver, s, spec.omega);
  return point;
}

// Bisection of each change of stability of a parameter sweep between its points p and
// p + 1, for the p this rank computed; each trial is an independent point.
std::vector<StabilityBoundary> locate_parameter_boundaries(const CaseSpec& spec,
                                                           const RotorModel& rotor,
                                                           NewtonSolver& newton, int begin,
                                                           int end,
                                                           const std::vector<SweepPoint>& points) {
  std::vector<StabilityBoundary> boundaries;
  for (int p = begin; p < end && p + 1 < static_cast<int>(points.size()); ++p) {
    const SweepPoint& a = points[static_cast<size_t>(p)];
    const SweepPoint& b = points[static_cast<size_t>(p) + 1];
    const double neutral = spec.eigen.neutral_damping_ratio;
    const bool ua = unstable(a.modes, nullptr, neutral), ub = unstable(b.modes, nullptr, neutral);
    if (ua == ub) continue;
    double lo = a.parameter, hi = b.parameter;
    const double tolerance = 1e-7 * std::max({1.0, std::abs(lo), std::abs(hi)});
    std::string label;
    while (std::abs(hi - lo) > tolerance) {
      const double mid = 0.5 * (lo + hi);
      std::ostringstream where;
      SweepPoint trial;
      try {
        trial = independent_point(spec, mid, rotor, newton, where);
      } catch (const PointFailure&) {
        break;  // keep the bracket found so far
      }
      const Mode* worst = nullptr;
      const bool u = unstable(trial.modes, &worst, neutral);
      if (u && worst) label = worst->label;
      (u == ua ? lo : hi) = mid;
    }
    StabilityBoundary boundary;
    boundary.omega = spec.omega;
    boundary.parameter = 0.5 * (lo + hi);
    boundary.becomes_unstable = !ua;
    boundary.tolerance = std::abs(hi - lo);
    const Mode* worst = nullptr;
    unstable((ua ? a : b).modes, &worst, neutral);
    boundary.label = label.empty() && worst ? worst->label : label;
    boundaries.push_back(boundary);
  }
  return boundaries;
}

}  // namespace

Results run_case(const CaseSpec& spec, const PointObserver& observer) {
  Results results;
  results.case_path = spec.path;
  results.case_text = spec.text;
  results.analysis = spec.analysis;
  results.frame = spec.eigen.frame;
  results.neutral_damping_ratio = spec.eigen.neutral_damping_ratio;
  // Collective and parameter sweeps: every point its own model at spec.omega (the value
  // changes the model), started from rest. Fan plots: one model, continued along Omega.
  const bool collective_sweep = spec.analysis == "collective_sweep";
  const bool independent = collective_sweep || spec.analysis == "parameter_sweep";
  const std::vector<double>& values = collective_sweep ? spec.sweep_collective : spec.sweep_values;
  results.parameter = collective_sweep ? "rotor.collective_deg" : spec.sweep_parameter;
  std::vector<double> omegas;
  if (spec.analysis == "fan_plot")
    omegas = spec.sweep_omega;
  else if (!independent)
    omegas.push_back(spec.omega);
  const int count = independent ? static_cast<int>(values.size()) : static_cast<int>(omegas.size());

  // The sweep in chains of consecutive points, the same for any number of processes: a fan
  // plot continues each point from the previous one of its chain, each chain from rest, so
  // that every point is computed alike by one process or by K (the same numbers, to the
  // last bit). Each rank takes a block of whole chains.
  const Ranks ranks = Ranks::world();
  const int chain = std::max(kMinChainLength, (count + kMaxChains - 1) / kMaxChains);
  const int chains = (count + chain - 1) / chain;
  int first_chain = 0, end_chain = chains;
  ranks.block(chains, first_chain, end_chain);
  const int begin = std::min(count, first_chain * chain);
  const int end = std::min(count, end_chain * chain);

  // One model for the case: a sweep over the operating point (speed, controls, flight
  // condition) sets it as inputs; a parameter sweep over a model property builds each
  // point's own model besides (independent_point). Built before the first point, so that
  // bad input in what it reads (an airfoil table) is an input error, not a failed point.
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  const auto newton = std::make_unique<NewtonSolver>(rotor->model);
  State state = operating_state(*rotor, rotor->case_point);
  std::vector<State> states;  // each point's equilibrium (starts of the bisections)
  RankSweep mine;
  int next_track = 0;
  double omega_prev = 0.0, load_prev = 0.0;
  for (int p = begin; p < end; ++p) {
    if ((p - begin) % chain == 0 && !independent) {  // a chain starts from rest
      state = operating_state(*rotor, rotor->case_point);
      omega_prev = 0.0;
      load_prev = 0.0;
    }
    try {
      const auto start = std::chrono::steady_clock::now();
      SweepPoint point;
      std::ostringstream where;
      if (independent) {
        const double value = values[static_cast<size_t>(p)];
        point = independent_point(spec, value, *rotor, *newton, where);
      } else {
        point.omega = omegas[static_cast<size_t>(p)];
        point.collective = spec.rotor.collective;
        const ContinuationStatus status = continue_equilibrium(
            *rotor, *newton, state, omega_prev, point.omega, load_prev, 1.0, spec.equilibrium);
        point.equilibrium = record_equilibrium(*rotor, state, point.omega, status);
        where << "equilibrium at omega = " << point.omega << " rad/s";
        if (!status.converged) {
          where << " (point " << p + 1 << " of " << count << ") did not converge: " << status.message;
          throw PointFailure(where.str());
        }
        omega_prev = point.omega;
        load_prev = 1.0;
        if (spec.analysis != "equilibrium")
          point.modes = stability_modes(spec, *rotor, *newton, state, point.omega);
        states.push_back(state);
      }
      point.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // Rank 0 tracks its points as they come (its block starts the sweep), so that they
      // can be written at once; the others' points are tracked after the gather.
      if (ranks.rank == 0)
        assign_tracks(mine.points.empty() ? nullptr : &mine.points.back(), point, next_track);
      mine.points.push_back(point);
      mine.indices.push_back(p);
      if (ranks.rank == 0 && observer) observer(mine.points.back(), p, count);
    } catch (const PointFailure& e) {
      mine.failed_point = p;
      mine.error = e.what();
      break;
    } catch (const std::exception& e) {
      std::ostringstream os;
      os << "point " << p + 1 << " of " << count << " ("
         << (independent ? results.parameter + " = " + std::to_string(display_value(
                                                                spec, values[static_cast<size_t>(p)]))
                         : "omega = " + std::to_string(omegas[static_cast<size_t>(p)]) + " rad/s")
         << ") failed: " << e.what();
      mine.failed_point = p;
      mine.error = os.str();
      break;
    }
  }

  // Every rank's points in sweep order, up to the first failure; the points after rank 0's
  // block tracked in order (the same on every rank).
  const RankSweep all = gather_sweep(ranks, mine);
  std::string observer_error;
  int end_of_first = 0, ignored = 0;
  Ranks{0, ranks.size}.block(chains, ignored, end_of_first);
  end_of_first = std::min(count, end_of_first * chain);
  next_track = 0;
  for (const SweepPoint& point : all.points)
    for (const Mode& m : point.modes) next_track = std::max(next_track, m.track + 1);
  for (size_t i = 0; i < all.points.size(); ++i) {
    const int p = all.indices[i];
    if (all.failed_point >= 0 && p >= all.failed_point) break;
    results.points.push_back(all.points[i]);
    if (p >= end_of_first)
      assign_tracks(results.points.size() > 1 ? &results.points[results.points.size() - 2] : nullptr,
                    results.points.back(), next_track);
    // Rank 0 writes the other ranks' points; a failure there is reported after the
    // collective calls that the other ranks still make.
    if (ranks.rank == 0 && observer && (p < begin || p >= end) && observer_error.empty()) {
      try {
        observer(results.points.back(), p, count);
      } catch (const std::exception& e) {
        observer_error = e.what();
      }
    }
  }
  if (all.failed_point >= 0) throw std::runtime_error(all.error);

  if (spec.analysis == "fan_plot" || spec.analysis == "parameter_sweep") {
    std::vector<StabilityBoundary> boundaries;
    std::string error;
    try {
      boundaries = spec.analysis == "fan_plot"
                       ? locate_boundaries(spec, *rotor, *newton, states, begin, results.points)
                       : locate_parameter_boundaries(spec, *rotor, *newton, begin, end,
                                                     results.points);
    } catch (const std::exception& e) {
      error = std::string("locating the stability boundaries: ") + e.what();
    }
    results.boundaries = gather_boundaries(ranks, boundaries, error);
    if (!error.empty()) throw std::runtime_error(error);
  }
  if (!observer_error.empty()) throw std::runtime_error(observer_error);
  return results;
}

}  // namespace colibri
