#include "analysis/floquet_point.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "analysis/periodic_point.hpp"

namespace colibri {

namespace {

constexpr double kParasitic = 1e-6;  // multipliers below: the scheme's algorithmic roots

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
  OrbitStart start;
  start.state = out.state;
  start.accelerations = out.accelerations;
  start.algorithmic = out.algorithmic;

  // The monodromy on the fixed entries.
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(4 * n, m), PhiY;
  for (Eigen::Index j = 0; j < m; ++j) Y(kept[static_cast<size_t>(j)], j) = 1.0;
  std::string message;
  LinearizedRevolution revolution;
  if (!linearize_orbit(rotor, op, start, options, revolution, message)) {
    out.message = "monodromy: " + message;
    return out;
  }
  if (!revolution.apply(Y, PhiY)) {
    out.message = "the monodromy of the orbit is not finite";
    return out;
  }
  const Eigen::MatrixXd M = PhiY(kept, Eigen::all);
  const Eigen::EigenSolver<Eigen::MatrixXd> es(M);
  if (es.info() != Eigen::Success) {
    out.message = "the eigenvalues of the monodromy did not converge";
    return out;
  }
  const double period = 2.0 * M_PI / op.omega;
  const int N = options.steps_per_revolution;

  // The multipliers kept (one of each conjugate pair), their eigenvectors propagated over
  // the revolution as real and imaginary columns.
  std::vector<Eigen::Index> chosen;
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::complex<double> z = es.eigenvalues()[i];
    if (std::abs(z) < kParasitic || z.imag() < 0.0) continue;
    chosen.push_back(i);
  }
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(4 * n, 2 * static_cast<Eigen::Index>(chosen.size()));
  for (size_t c = 0; c < chosen.size(); ++c) {
    const Eigen::VectorXcd v = es.eigenvectors().col(chosen[c]);
    for (Eigen::Index j = 0; j < m; ++j) {
      V(kept[static_cast<size_t>(j)], static_cast<Eigen::Index>(2 * c)) = v[j].real();
      V(kept[static_cast<size_t>(j)], static_cast<Eigen::Index>(2 * c + 1)) = v[j].imag();
    }
  }
  std::vector<Eigen::MatrixXd> history;
  if (!chosen.empty() && !revolution.apply(V, PhiY, &history)) {
    out.message = "Floquet eigenvectors: the linearized revolution is not finite";
    return out;
  }
  const int harmonics = N / 2 - 1;
  for (size_t c = 0; c < chosen.size(); ++c) {
    const std::complex<double> z = es.eigenvalues()[chosen[c]];
    const std::complex<double> eta = std::log(z) / period;
    // The periodic part p(t_s) = e^(-eta t_s) x(t_s) over the positions (the first n
    // entries), formed once; then the amplitude of each harmonic k of it.
    Eigen::MatrixXcd p(n, N);
    for (int s = 0; s < N; ++s) {
      const Eigen::MatrixXd& X = history[static_cast<size_t>(s)];
      const std::complex<double> decay = std::exp(-eta * (period * s / N));
      p.col(s) = decay * (X.col(static_cast<Eigen::Index>(2 * c)).head(n).cast<std::complex<double>>() +
                          std::complex<double>(0.0, 1.0) *
                              X.col(static_cast<Eigen::Index>(2 * c + 1)).head(n).cast<std::complex<double>>());
    }
    Eigen::VectorXcd phase(N);
    int best_k = 0;
    double best = -1.0;
    for (int k = -harmonics; k <= harmonics; ++k) {
      for (int s = 0; s < N; ++s)
        phase[s] = std::exp(std::complex<double>(0.0, -k * op.omega * period * s / N));
      const double amplitude = (p * phase).norm();
      if (amplitude > best * (1.0 + 1e-9)) {
        best = amplitude;
        best_k = k;
      }
    }
    Mode mode;
    mode.real = eta.real();
    mode.imag = std::abs(eta.imag() + best_k * op.omega);
    mode.frequency = std::hypot(mode.real, mode.imag);
    mode.damping_ratio = mode.frequency > 0.0 ? -mode.real / mode.frequency : 0.0;
    mode.label = "floquet";
    mode.vector = es.eigenvectors().col(chosen[c]).normalized();
    out.point.modes.push_back(std::move(mode));
  }
  std::sort(out.point.modes.begin(), out.point.modes.end(),
            [](const Mode& a, const Mode& b) { return a.frequency < b.frequency; });
  out.status = PointStatus::converged;
  return out;
}

}  // namespace colibri
