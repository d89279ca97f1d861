#include "analysis/floquet_point.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "analysis/linearized_revolution.hpp"
#include "analysis/liouville.hpp"
#include "analysis/monodromy_krylov.hpp"
#include "analysis/periodic_orbit.hpp"
#include "analysis/periodic_point.hpp"

namespace colibri {

namespace {

constexpr double kParasitic = 1e-6;  // multipliers below: the scheme's algorithmic roots
// A mode is resolved by the step when its period spans at least this many steps.
constexpr int kStepsPerPeriod = 8;

// A multiplier and its eigenvector on the fixed entries.
struct Candidate {
  std::complex<double> z;
  Eigen::VectorXcd v;
};

// One of each conjugate pair, above the parasitic floor, largest first.
void keep_physical(std::vector<Candidate>& candidates) {
  candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                  [](const Candidate& c) {
                                    return std::abs(c.z) < kParasitic || c.z.imag() < 0.0;
                                  }),
                   candidates.end());
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return std::abs(a.z) > std::abs(b.z);
  });
}

struct Resolution {
  const LinearizedRevolution& revolution;
  const std::vector<int>& kept;
  Eigen::VectorXd position_scale;  // of the first dof_count() entries of y
  int steps = 0;
  double omega = 0.0;
};

// The candidates' modes, largest multipliers first, until `wanted` resolved ones are found,
// in batches: each batch's eigenvectors propagated over the revolution (real and imaginary
// columns), the frequency resolved from the harmonic content of the periodic part
// p(t_s) = e^(-eta t_s) x(t_s) over the positions (each relative to its scale); a mode whose
// resolved frequency w has w h > 2 pi / kStepsPerPeriod is set apart (the step does not
// resolve it: its multiplier is the scheme's numerical damping, about rho_inf^N for
// w h >> 1, not the physics). False when a propagation is not finite.
bool resolve_modes(const Resolution& r, const std::vector<Candidate>& candidates, int wanted,
                   std::vector<Mode>& modes, FloquetRecord& record) {
  modes.clear();
  record.unresolved = 0;
  record.largest_unresolved = 0.0;
  const Eigen::Index n = r.position_scale.size();
  const auto m = static_cast<Eigen::Index>(r.kept.size());
  const int N = r.steps;
  const double period = 2.0 * M_PI / r.omega, h = period / N;
  const int harmonics = N / 2 - 1;
  const auto batch = static_cast<size_t>(wanted + 4);
  std::vector<Eigen::MatrixXd> history;
  Eigen::MatrixXd PhiV;
  Eigen::MatrixXcd p(n, N);
  Eigen::VectorXcd phase(N);
  for (size_t first = 0; first < candidates.size() && static_cast<int>(modes.size()) < wanted;
       first += batch) {
    const size_t count = std::min(batch, candidates.size() - first);
    Eigen::MatrixXd V = Eigen::MatrixXd::Zero(4 * n, 2 * static_cast<Eigen::Index>(count));
    for (size_t c = 0; c < count; ++c) {
      const Eigen::VectorXcd& v = candidates[first + c].v;
      for (Eigen::Index j = 0; j < m; ++j) {
        V(r.kept[static_cast<size_t>(j)], static_cast<Eigen::Index>(2 * c)) = v[j].real();
        V(r.kept[static_cast<size_t>(j)], static_cast<Eigen::Index>(2 * c + 1)) = v[j].imag();
      }
    }
    if (!r.revolution.apply(V, PhiV, &history)) return false;
    for (size_t c = 0; c < count && static_cast<int>(modes.size()) < wanted; ++c) {
      const std::complex<double> z = candidates[first + c].z;
      const std::complex<double> eta = std::log(z) / period;
      const auto re = static_cast<Eigen::Index>(2 * c), im = re + 1;
      for (int s = 0; s < N; ++s) {
        const Eigen::MatrixXd& X = history[static_cast<size_t>(s)];
        const std::complex<double> decay = std::exp(-eta * (period * s / N));
        for (Eigen::Index d = 0; d < n; ++d)
          p(d, s) = decay * std::complex<double>(X(d, re), X(d, im)) / r.position_scale[d];
      }
      int best_k = 0;
      double best = -1.0;
      for (int k = -harmonics; k <= harmonics; ++k) {
        for (int s = 0; s < N; ++s)
          phase[s] = std::exp(std::complex<double>(0.0, -k * r.omega * period * s / N));
        const double amplitude = (p * phase).norm();
        if (amplitude > best * (1.0 + 1e-9)) {
          best = amplitude;
          best_k = k;
        }
      }
      Mode mode;
      mode.real = eta.real();
      mode.imag = std::abs(eta.imag() + best_k * r.omega);
      if (mode.imag * h > 2.0 * M_PI / kStepsPerPeriod) {
        ++record.unresolved;
        record.largest_unresolved = std::max(record.largest_unresolved, std::abs(z));
        continue;
      }
      mode.frequency = std::hypot(mode.real, mode.imag);
      mode.damping_ratio = mode.frequency > 0.0 ? -mode.real / mode.frequency : 0.0;
      mode.label = "floquet";
      mode.vector = candidates[first + c].v.normalized();
      modes.push_back(std::move(mode));
    }
  }
  return true;
}

}  // namespace

PointOutcome floquet_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                           const WarmStart& warm, PointWorkspace& workspace) {
  PointOutcome out = periodic_point(spec, rotor, op, warm, workspace);
  if (out.status != PointStatus::converged) return out;
  out.status = PointStatus::not_converged;
  const Model& model = rotor.model;
  const Eigen::Index n = model.dof_count();
  const std::vector<int> kept = fixed_entries(model);
  const auto m = static_cast<Eigen::Index>(kept.size());
  const ShootingOptions options = shooting_options(spec.periodic);
  const int N = options.steps_per_revolution;
  const double h = 2.0 * M_PI / op.omega / N;
  OrbitStart start;
  start.state = out.state;
  start.accelerations = out.accelerations;
  start.algorithmic = out.algorithmic;

  std::string message;
  LinearizedRevolution revolution;
  std::vector<State> states;
  if (!linearize_orbit(rotor, op, start, options, revolution, message, &states)) {
    out.message = "monodromy: " + message;
    return out;
  }
  const FloquetSpec& fs = spec.floquet;
  const bool krylov = fs.method == "krylov" || (fs.method == "auto" && m > kDenseShootingLimit);
  FloquetRecord& record = out.point.floquet;
  record.present = true;
  record.method = krylov ? "krylov" : "dense";
  const Eigen::VectorXd scales = entry_scales(model, h);
  const Resolution resolution{revolution, kept, scales.head(n), N, op.omega};
  const char* not_finite = "Floquet eigenvectors: the linearized revolution is not finite";

  std::vector<Candidate> candidates;
  if (!krylov) {
    Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(4 * n, m), PhiY;
    for (Eigen::Index j = 0; j < m; ++j) Y(kept[static_cast<size_t>(j)], j) = 1.0;
    if (!revolution.apply(Y, PhiY)) {
      out.message = "the monodromy of the orbit is not finite";
      return out;
    }
    // The eigenvalues of S^-1 Phi S (S the entry scales): unscaled, the entries of the
    // positions, rates and accelerations span many decades and clustered multipliers lose
    // digits; the eigenvectors are S w.
    const Eigen::VectorXd scale = scales(kept);
    const Eigen::MatrixXd A =
        scale.cwiseInverse().asDiagonal() * PhiY(kept, Eigen::all) * scale.asDiagonal();
    const Eigen::EigenSolver<Eigen::MatrixXd> es(A);
    if (es.info() != Eigen::Success) {
      out.message = "the eigenvalues of the monodromy did not converge";
      return out;
    }
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::VectorXcd v = scale.cast<std::complex<double>>().cwiseProduct(es.eigenvectors().col(i));
      candidates.push_back({es.eigenvalues()[i], v.normalized()});
    }
    // Liouville: all multipliers above the parasitic floor, both members of each pair.
    if (LiouvilleTrace::refusal(model).empty()) {
      LiouvilleTrace trace(model);
      double integral = 0.0, log_det = 0.0;
      if (trace.integral(states, 2.0 * M_PI / op.omega, SteadySchedule(rotor, op), 1, integral,
                         message)) {
        for (const Candidate& c : candidates)
          if (std::abs(c.z) >= kParasitic) log_det += std::log(std::abs(c.z));
        record.liouville = true;
        record.log_det = log_det;
        record.trace_integral = integral;
      }
    }
    keep_physical(candidates);
    if (!resolve_modes(resolution, candidates, fs.modes, out.point.modes, record)) {
      out.message = not_finite;
      return out;
    }
  } else {
    // Krylov-Schur for the largest multipliers (on the scaled monodromy S^-1 Phi S); more of
    // them while fewer than `modes` of those found are resolved by the step: the unresolved
    // high modes of elastic blades keep multipliers up to about 0.8 at 120 steps per
    // revolution and come first.
    const Eigen::VectorXd scale = scales(kept);
    int wanted = 2 * fs.modes + 10;
    for (;;) {
      std::vector<std::complex<double>> z;
      Eigen::MatrixXcd vectors;
      const KrylovReport k = dominant_multipliers(revolution, kept, scale, wanted, 1e-12, z,
                                                  vectors);
      record.applications += k.applications;
      if (!k.converged) {
        out.message = k.message;
        return out;
      }
      candidates.clear();
      for (size_t i = 0; i < z.size(); ++i)
        candidates.push_back({z[i], vectors.col(static_cast<Eigen::Index>(i))});
      const size_t found = candidates.size();
      keep_physical(candidates);
      if (!resolve_modes(resolution, candidates, fs.modes, out.point.modes, record)) {
        out.message = not_finite;
        return out;
      }
      // Done: enough modes, every multiplier found, or the smallest found is parasitic.
      const bool exhausted = static_cast<Eigen::Index>(found) >= m || candidates.size() < found / 2;
      if (static_cast<int>(out.point.modes.size()) >= fs.modes || exhausted) break;
      wanted = static_cast<int>(std::min<Eigen::Index>(m, 2 * wanted));
    }
  }
  record.multipliers = static_cast<int>(candidates.size());
  record.wanted = fs.modes;
  if (out.point.modes.empty() && record.unresolved > 0) {
    std::ostringstream os;
    os << "no mode of the orbit is resolved by the time step: all " << record.unresolved
       << " found have fewer than 8 steps per period (|z| up to " << record.largest_unresolved
       << "); raise periodic.steps_per_revolution (now " << N << ")";
    out.message = os.str();
    return out;
  }
  std::sort(out.point.modes.begin(), out.point.modes.end(),
            [](const Mode& a, const Mode& b) { return a.frequency < b.frequency; });
  out.status = PointStatus::converged;
  return out;
}

}  // namespace colibri
