#include "analysis/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "analysis/mode_tracking.hpp"
#include "analysis/sweep_ranks.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "solve/newton.hpp"
#include "spec/sweep_parameter.hpp"

namespace colibri {

double discretization_bound(const Mode& mode) {
  return kSpuriousSafety * std::abs(mode.spurious_real);
}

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
    if (m.real > kNeutralRealPart * size && m.real > discretization_bound(m) &&
        -m.damping_ratio > neutral_ratio && (!growing || m.real > growing->real))
      growing = &m;
  if (least_stable) *least_stable = growing ? growing : worst;
  return growing != nullptr;
}

namespace {

// Sweep chains: at most kMaxChains, each at least kMinChainLength points, or
// kMinOperatingPointChain along a parameter of the operating point. There a chain's start
// from rest costs about four continued points (hover_collective_sweep: 22 to 47 Newton
// iterations against 8), so chains of 3: 6 points make 2 chains (2 starts from rest, on up
// to 2 ranks), not 3. Along the rotor speed chains of 3 would move the near-zero real parts
// of the fan plots' undamped modes by a few 1e-9, beyond their recorded summaries (rounding:
// another path to the same equilibrium), so they stay at 2.
constexpr int kMaxChains = 16;
constexpr int kMinChainLength = 2;
constexpr int kMinOperatingPointChain = 3;

// What a sweep varies, and the point analysis at each value, on the model built for the case.
class Sweep {
 public:
  Sweep(const CaseSpec& spec, const AnalysisRow& analysis, const RotorModel& rotor,
        NewtonSolver& newton)
      : spec_(spec), analysis_(analysis), rotor_(rotor), newton_(newton) {
    if (analysis.sweep == SweepKeys::rotor_speed) {
      values_ = spec.sweep_omega;
    } else if (analysis.sweep == SweepKeys::none) {
      values_.push_back(spec.omega);
    } else {
      parameter_ = find_sweep_parameter(analysis.parameter.empty() ? spec.sweep_parameter
                                                                   : analysis.parameter);
      if (!parameter_) throw std::logic_error("unknown sweep parameter past the case reader");
      values_ = analysis.sweep == SweepKeys::collective ? spec.sweep_collective : spec.sweep_values;
    }
  }

  // Whether the sweep is along the rotor speed (or a parameter).
  bool along_speed() const { return parameter_ == nullptr; }
  // Whether a point continues from the previous point of its chain: along the rotor speed
  // and along a parameter of the operating point (one model); a parameter that changes the
  // model starts each point from rest on its own model.
  bool continues() const { return along_speed() || parameter_->operating_point; }
  const std::vector<double>& values() const { return values_; }
  int count() const { return static_cast<int>(values_.size()); }

  // The swept value of a computed point (SI).
  double value_of(const SweepPoint& point) const {
    return along_speed() ? point.omega : point.parameter;
  }

  // The point analysis at `value` (SI), continued from `warm` (the previous point's
  // equilibrium, when continues()), from rest when `warm` is null.
  PointOutcome point_at(double value, const WarmStart* warm) const {
    PointWorkspace workspace{newton_};
    if (along_speed()) {
      OperatingPoint op = rotor_.case_point;
      op.omega = value;
      PointOutcome out =
          warm ? analysis_.point(spec_, rotor_, op, *warm, workspace)
               : analysis_.point(spec_, rotor_, op, rest(rotor_, rotor_.case_point), workspace);
      if (!out.point.orbit.present) out.point.collective = spec_.rotor.collective;
      return out;
    }
    CaseSpec point_spec = spec_;
    parameter_->apply(point_spec, value);
    std::unique_ptr<RotorModel> own;
    std::unique_ptr<NewtonSolver> own_newton;
    if (!parameter_->operating_point) {
      own = build_rotor_model(point_spec);
      own_newton = std::make_unique<NewtonSolver>(own->model);
    }
    const RotorModel& model = own ? *own : rotor_;
    PointWorkspace own_workspace{own ? *own_newton : newton_};
    const OperatingPoint op = case_operating_point(point_spec);
    // Along the operating point: the controls or flight condition moved from the previous
    // point's to this one's (analysis/equilibrium.hpp), a few Newton iterations where the
    // start from rest takes tens; from rest when that fails (a fold the path cannot pass).
    // Both end at the same equilibrium, to the rounding floor of the final polish.
    PointOutcome out;
    if (warm && parameter_->operating_point)
      out = analysis_.point(point_spec, model, op, *warm, own_workspace);
    if (!warm || !parameter_->operating_point || out.status != PointStatus::converged)
      out = analysis_.point(point_spec, model, op, rest(model, op), own_workspace);
    if (!out.point.orbit.present) out.point.collective = point_spec.rotor.collective;
    out.point.parameter = value;
    return out;
  }

  // Where a point is, for messages: "omega = 12 rad/s" or "rotor.hub.damping = 300" (in the
  // case's unit; `fixed`: six decimals).
  std::string where(double value, bool fixed) const {
    const double shown = along_speed() ? value : value / parameter_->to_si;
    std::ostringstream os;
    os << (along_speed() ? std::string("omega") : parameter_->name) << " = ";
    if (fixed)
      os << std::to_string(shown);
    else
      os << shown;
    if (along_speed()) os << " rad/s";
    return os.str();
  }

  // Why point p (of count) did not converge.
  std::string not_converged(double value, int p, const std::string& message) const {
    std::ostringstream os;
    os << (analysis_.periodic ? "the periodic point at " : "equilibrium at ") << where(value, false);
    if (along_speed()) os << " (point " << p + 1 << " of " << count() << ")";
    os << " did not converge: " << message;
    return os.str();
  }

  // One bisection for every change of stability between the points p and p + 1, for
  // p = begin .. end - 1 (this rank's), `states[p - begin]` the equilibrium of point p along
  // the rotor speed (empty for a parameter). A trial that does not converge keeps the
  // bracket found so far.
  std::vector<StabilityBoundary> locate_boundaries(int begin, int end,
                                                   const std::vector<State>& states,
                                                   const std::vector<SweepPoint>& points) const {
    const double neutral = spec_.eigen.neutral_damping_ratio;
    std::vector<StabilityBoundary> boundaries;
    for (int p = begin; p < end && p + 1 < static_cast<int>(points.size()); ++p) {
      const SweepPoint& a = points[static_cast<size_t>(p)];
      const SweepPoint& b = points[static_cast<size_t>(p) + 1];
      const bool ua = unstable(a.modes, nullptr, neutral), ub = unstable(b.modes, nullptr, neutral);
      if (ua == ub) continue;
      double lo = value_of(a), hi = value_of(b);
      WarmStart start;
      if (along_speed()) start = {states[static_cast<size_t>(p - begin)], lo, 1.0};
      // Closed to 1e-7 relative: of the current upper speed along the rotor speed, of the
      // first bracket for a parameter (as the summaries in tests/data/summaries were made).
      const double first_scale = std::max({1.0, std::abs(lo), std::abs(hi)});
      auto open = [&] {
        return std::abs(hi - lo) > 1e-7 * (along_speed() ? std::max(1.0, hi) : first_scale);
      };
      std::string label;
      while (open()) {
        const double mid = 0.5 * (lo + hi);
        const PointOutcome trial = point_at(mid, along_speed() ? &start : nullptr);
        if (trial.status != PointStatus::converged) break;
        const Mode* worst = nullptr;
        const bool u = unstable(trial.point.modes, &worst, neutral);
        if (u && worst) label = worst->label;
        if (u == ua) {
          lo = mid;
          if (along_speed()) start = {trial.state, mid, 1.0};
        } else {
          hi = mid;
        }
      }
      StabilityBoundary boundary;
      if (along_speed()) {
        boundary.omega = 0.5 * (lo + hi);
      } else {
        boundary.omega = spec_.omega;
        boundary.parameter = 0.5 * (lo + hi);
      }
      boundary.becomes_unstable = !ua;
      boundary.tolerance = std::abs(hi - lo);
      const Mode* worst = nullptr;
      unstable((ua ? a : b).modes, &worst, neutral);
      boundary.label = label.empty() && worst ? worst->label : label;
      boundaries.push_back(boundary);
    }
    return boundaries;
  }

 private:
  static WarmStart rest(const RotorModel& model, const OperatingPoint& op) {
    return {operating_state(model, op), 0.0, 0.0};
  }

  const CaseSpec& spec_;
  const AnalysisRow& analysis_;
  const RotorModel& rotor_;
  NewtonSolver& newton_;
  const SweepParameter* parameter_ = nullptr;  // nullptr: the rotor speed
  std::vector<double> values_;                 // SI
};

}  // namespace

Results sweep_results(const CaseSpec& spec, const AnalysisRow& analysis) {
  Results results;
  results.case_path = spec.path;
  results.case_text = spec.text;
  results.analysis = spec.analysis;
  results.frame = spec.eigen.frame;
  results.neutral_damping_ratio = spec.eigen.neutral_damping_ratio;
  results.parameter = analysis.parameter.empty() ? spec.sweep_parameter : analysis.parameter;
  results.reports_parameter = analysis.reports_parameter;
  return results;
}

Results run_sweep(const CaseSpec& spec, const AnalysisRow& analysis,
                  const PointObserver& observer) {
  Results results = sweep_results(spec, analysis);
  // One model for the case: the operating point (speed, controls, flight condition) is its
  // input; a parameter that changes the model builds each point's own besides (Sweep::point_at).
  // Built before the first point, so that bad input in what it reads (an airfoil table) is an
  // input error, not a failed point.
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  const auto newton = std::make_unique<NewtonSolver>(rotor->model);
  const Sweep sweep(spec, analysis, *rotor, *newton);
  const int count = sweep.count();

  // The sweep in chains of consecutive points, the same for any number of processes; each
  // rank takes a block of whole chains.
  const Ranks ranks = Ranks::world();
  const int min_chain =
      sweep.continues() && !sweep.along_speed() ? kMinOperatingPointChain : kMinChainLength;
  const int chain = std::max(min_chain, (count + kMaxChains - 1) / kMaxChains);
  const int chains = (count + chain - 1) / chain;
  int first_chain = 0, end_chain = chains;
  ranks.block(chains, first_chain, end_chain);
  const int begin = std::min(count, first_chain * chain);
  const int end = std::min(count, end_chain * chain);

  std::vector<State> states;  // each point's equilibrium along the rotor speed (bisection starts)
  WarmStart warm;
  bool warm_started = false;
  RankSweep mine;
  int next_track = 0;
  for (int p = begin; p < end; ++p) {
    if ((p - begin) % chain == 0) warm_started = false;  // a chain starts from rest
    const double value = sweep.values()[static_cast<size_t>(p)];
    try {
      const auto start = std::chrono::steady_clock::now();
      PointOutcome out = sweep.point_at(value, warm_started ? &warm : nullptr);
      if (out.status != PointStatus::converged) {
        mine.failed_point = p;
        mine.error = sweep.not_converged(value, p, out.message);
        // A trim that failed keeps its best iterate (orbit.trimmed false): written too.
        if (out.point.orbit.present) {
          out.point.seconds =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          mine.points.push_back(std::move(out.point));
          mine.indices.push_back(p);
          mine.failed_point = p + 1;
          if (ranks.rank == 0 && observer) observer(mine.points.back(), p, count);
        }
        break;
      }
      if (sweep.continues()) {
        warm = {out.state, out.point.omega, 1.0};
        // A periodic point's orbit starts the next one.
        warm.accelerations = std::move(out.accelerations);
        warm.algorithmic = std::move(out.algorithmic);
        warm_started = true;
      }
      if (sweep.along_speed()) states.push_back(std::move(out.state));
      SweepPoint& point = out.point;
      point.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // Rank 0 tracks its points as they come (its block starts the sweep), so that they
      // can be written at once; the others' points are tracked after the gather.
      if (ranks.rank == 0)
        assign_tracks(mine.points.empty() ? nullptr : &mine.points.back(), point, next_track);
      mine.points.push_back(std::move(point));
      mine.indices.push_back(p);
      if (ranks.rank == 0 && observer) observer(mine.points.back(), p, count);
    } catch (const std::exception& e) {
      std::ostringstream os;
      os << "point " << p + 1 << " of " << count << " (" << sweep.where(value, true)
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
      assign_tracks(
          results.points.size() > 1 ? &results.points[results.points.size() - 2] : nullptr,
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

  if (analysis.locate_boundaries) {
    std::vector<StabilityBoundary> boundaries;
    std::string error;
    try {
      boundaries = sweep.locate_boundaries(begin, end, states, results.points);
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
