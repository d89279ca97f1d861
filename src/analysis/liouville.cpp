#include "analysis/liouville.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace colibri {

namespace {

const char* kind_name(DofKind kind) {
  switch (kind) {
    case DofKind::translation:
      return "a node translation";
    case DofKind::rotation:
      return "a node rotation";
    case DofKind::second_order:
      return "a second-order coordinate";
    case DofKind::first_order:
      return "a first-order state";
    case DofKind::algebraic:
      return "an algebraic state";
    case DofKind::multiplier:
      return "a Lagrange multiplier";
  }
  return "an unknown of unknown kind";
}

// The state a fraction x of the way from s0 to s1 (a step h apart): each scalar's q, v, a
// from the quintic Hermite interpolant of q (values, first and second derivatives at both
// ends). The inputs (frame, controls) are the caller's to set.
void interpolate(const State& s0, const State& s1, double x, double h, State& out) {
  out = s0;
  const double x2 = x * x, x3 = x2 * x, x4 = x3 * x, x5 = x4 * x;
  // The basis on [0, 1] for (q0, h v0, h^2 a0, h^2 a1, h v1, q1) and its two derivatives.
  const double H[6] = {1 - 10 * x3 + 15 * x4 - 6 * x5,    x - 6 * x3 + 8 * x4 - 3 * x5,
                       0.5 * (x2 - 3 * x3 + 3 * x4 - x5), 0.5 * (x3 - 2 * x4 + x5),
                       -4 * x3 + 7 * x4 - 3 * x5,         10 * x3 - 15 * x4 + 6 * x5};
  const double D[6] = {-30 * x2 + 60 * x3 - 30 * x4,     1 - 18 * x2 + 32 * x3 - 15 * x4,
                       x - 4.5 * x2 + 6 * x3 - 2.5 * x4, 1.5 * x2 - 4 * x3 + 2.5 * x4,
                       -12 * x2 + 28 * x3 - 15 * x4,     30 * x2 - 60 * x3 + 30 * x4};
  const double E[6] = {-60 * x + 180 * x2 - 120 * x3, -36 * x + 96 * x2 - 60 * x3,
                       1 - 9 * x + 18 * x2 - 10 * x3, 3 * x - 12 * x2 + 10 * x3,
                       -24 * x + 84 * x2 - 60 * x3,   60 * x - 180 * x2 + 120 * x3};
  for (size_t i = 0; i < s0.scalars.size(); ++i) {
    const ScalarState& a = s0.scalars[i];
    const ScalarState& b = s1.scalars[i];
    const double c[6] = {a.q, h * a.v, h * h * a.a, h * h * b.a, h * b.v, b.q};
    double q = 0.0, v = 0.0, acc = 0.0;
    for (int m = 0; m < 6; ++m) {
      q += H[m] * c[m];
      v += D[m] * c[m];
      acc += E[m] * c[m];
    }
    out.scalars[i] = {q, v / h, acc / (h * h)};
  }
}

}  // namespace

std::string LiouvilleTrace::refusal(const Model& model) {
  if (model.dof_count() == 0) return "the model has no unknowns";
  for (int d = 0; d < model.dof_count(); ++d) {
    const DofKind kind = model.dof_map().kind(d);
    if (kind == DofKind::second_order) continue;
    std::ostringstream os;
    os << "tr A = -tr(M^-1 C) covers second-order generalized coordinates only; dof " << d;
    if (d >= model.node_dof_count()) {
      const int i = d - model.node_dof_count();
      os << " (scalar '" << model.scalars()[static_cast<size_t>(i)].label << "')";
    }
    os << " is " << kind_name(kind);
    return os.str();
  }
  return {};
}

LiouvilleTrace::LiouvilleTrace(const Model& model) : model_(model), assembler_(model) {
  const std::string why = refusal(model);
  if (!why.empty()) throw std::invalid_argument("Liouville trace: " + why);
  stiffness_ = damping_ = mass_ = assembler_.pattern();
  residual_.resize(model.dof_count());
}

bool LiouvilleTrace::trace(const State& state, double& value) {
  assembler_.assemble(state, JacobianCoefficients(0.0, 1.0, 0.0), residual_, &damping_);
  assembler_.assemble(state, JacobianCoefficients(0.0, 0.0, 1.0), residual_, &mass_);
  dense_mass_ = Eigen::MatrixXd(mass_);
  dense_damping_ = Eigen::MatrixXd(damping_);
  lu_.compute(dense_mass_);
  if (!lu_.isInvertible()) return false;
  value = -lu_.solve(dense_damping_).trace();
  return true;
}

bool LiouvilleTrace::first_order_matrix(const State& state, Eigen::MatrixXd& A) {
  assembler_.assemble(state, JacobianCoefficients(1.0, 0.0, 0.0), residual_, &stiffness_);
  assembler_.assemble(state, JacobianCoefficients(0.0, 1.0, 0.0), residual_, &damping_);
  assembler_.assemble(state, JacobianCoefficients(0.0, 0.0, 1.0), residual_, &mass_);
  dense_mass_ = Eigen::MatrixXd(mass_);
  lu_.compute(dense_mass_);
  if (!lu_.isInvertible()) return false;
  const Eigen::Index n = model_.dof_count();
  dense_stiffness_ = Eigen::MatrixXd(stiffness_);
  dense_damping_ = Eigen::MatrixXd(damping_);
  A.setZero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -lu_.solve(dense_stiffness_);
  A.bottomRightCorner(n, n) = -lu_.solve(dense_damping_);
  return true;
}

bool LiouvilleTrace::integral(const std::vector<State>& revolution, double period,
                              const InputSchedule& inputs, int refine, double& value,
                              std::string& message) {
  if (revolution.size() < 2 || refine < 1) {
    message = "a revolution of at least 2 states (N + 1 samples) and refine >= 1 are needed";
    return false;
  }
  const size_t N = revolution.size() - 1;
  const double h = period / static_cast<double>(N);
  double sum = 0.0;
  for (size_t k = 0; k < N; ++k) {
    const State& s0 = revolution[k];
    const State& s1 = revolution[k + 1];
    for (int j = 0; j < refine; ++j) {
      const State* at = &s0;
      if (j > 0) {
        interpolate(s0, s1, static_cast<double>(j) / refine, h, between_);
        between_.time = (static_cast<double>(k) + static_cast<double>(j) / refine) * h;
        inputs.set(between_.time, between_);
        at = &between_;
      }
      double tr = 0.0;
      if (!trace(*at, tr)) {
        std::ostringstream os;
        os << "the mass matrix is singular at t = " << at->time << " s (sample " << k << " of " << N
           << ")";
        message = os.str();
        return false;
      }
      sum += tr;
    }
  }
  value = period * sum / static_cast<double>(N * static_cast<size_t>(refine));
  return true;
}

}  // namespace colibri
