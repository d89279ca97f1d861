#include "solve/generalized_alpha.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "math/rotation.hpp"

namespace colibri {

namespace {

constexpr double kSlowContraction = 0.5;  // theta above which the matrix is rebuilt
constexpr int kGrowingRebuilds = 2;       // rebuilds allowed while the corrections grow
constexpr int kReuseIterations = 4;  // a step that needed more: rebuild the matrix for the next

void gather(const Model& model, const State& s, Eigen::VectorXd& v, Eigen::VectorXd& vdot) {
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    v.segment<3>(k) = s.nodes[i].v;
    v.segment<3>(k + 3) = s.nodes[i].w;
    vdot.segment<3>(k) = s.nodes[i].a;
    vdot.segment<3>(k + 3) = s.nodes[i].wd;
  }
  // First-order, algebraic and multiplier scalars: the Newton unknown is their value;
  // second-order coordinates: their acceleration, like the nodes.
  for (size_t i = 0; i < s.scalars.size(); ++i) {
    const int d = model.scalar_dof(static_cast<int>(i));
    v[d] = s.scalars[i].v;
    vdot[d] = model.dof_map().second_order(d) ? s.scalars[i].a : s.scalars[i].q;
  }
}

}  // namespace

GeneralizedAlpha::GeneralizedAlpha(const Model& model, const GeneralizedAlphaOptions& options)
    : model_(model), opt_(options), assembler_(model), J_(assembler_.pattern()) {
  const double rho = std::min(1.0, std::max(0.0, options.rho_inf));
  alpha_m_ = (2.0 * rho - 1.0) / (rho + 1.0);
  alpha_f_ = rho / (rho + 1.0);
  gamma_ = 0.5 + alpha_f_ - alpha_m_;
  beta_ = 0.25 * (gamma_ + 0.5) * (gamma_ + 0.5);
  length_scale_ = model.length_scale();
  const Eigen::Index n = model.dof_count();
  a_ = a_base_ = vdot_ = vdot_base_ = v_base_ = r_ = dv_ = Eigen::VectorXd::Zero(n);
  scratch_ = a_start_ = vdot_start_ = Eigen::VectorXd::Zero(n);
  dof_node_.assign(static_cast<size_t>(model.node_dof_count()), -1);
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k >= 0)
      for (int j = 0; j < 6; ++j) dof_node_[static_cast<size_t>(k + j)] = static_cast<int>(i);
  }
  step_tangent_.assign(model.nodes().size(), Mat3::Zero());
  scratch_r_.setZero(model.dof_count());
}

bool GeneralizedAlpha::initialize(State& state, const InputSchedule& inputs) {
  last_substeps_ = 0;
  inputs.set(state.time, state);
  for (auto& n : state.nodes) n.a = n.wd = Vec3::Zero();
  const DofMap& dofs = model_.dof_map();
  for (size_t i = 0; i < state.scalars.size(); ++i) {
    state.scalars[i].a = 0.0;
    if (!dofs.second_order(model_.scalar_dof(static_cast<int>(i)))) state.scalars[i].v = 0.0;
  }
  // Mass on the node columns, d r / d qdot on the scalar ones: solves for the node
  // accelerations and the scalar rates together (one linear solve). Algebraic scalar
  // states (quasi-steady momentum inflow: no rate in their equations) make that matrix
  // singular; they take d r / d q instead, and the solve becomes Newton on their values
  // (their rate starts at 0), repeated until they are consistent with the start.
  JacobianCoefficients c0{0.0, 0.0, 1.0, 0.0, 1.0};
  c0.acceleration_constraints = true;  // joints: G vdot = 0, their multipliers solved for
  assembler_.assemble(state, c0, r_, &J_);
  bool algebraic = false;
  if (!lu_.factorize(J_)) {
    if (model_.scalars().empty()) return false;  // singular mass: no consistent acceleration
    c0.state_value = 1.0;
    c0.state_rate = 0.0;
    algebraic = true;
  }
  factor_valid_ = false;
  for (int it = 0; it < (algebraic ? 30 : 1); ++it) {
    if (algebraic) {
      assembler_.assemble(state, c0, r_, &J_);
      if (!lu_.factorize(J_)) return false;
    }
    dv_ = -r_;
    lu_.solve(dv_);
    for (size_t i = 0; i < model_.nodes().size(); ++i) {
      const int k = model_.first_dof(static_cast<int>(i));
      if (k < 0) continue;
      state.nodes[i].a += dv_.segment<3>(k);
      state.nodes[i].wd += dv_.segment<3>(k + 3);
    }
    double change = 0.0;  // of the algebraic states, relative to their scales
    for (size_t i = 0; i < state.scalars.size(); ++i) {
      const DofKind kind = dofs.kind(model_.scalar_dof(static_cast<int>(i)));
      const double d = dv_[model_.scalar_dof(static_cast<int>(i))];
      if (kind == DofKind::second_order) {
        state.scalars[i].a += d;
      } else if (algebraic || kind == DofKind::algebraic || kind == DofKind::multiplier) {
        // Solved for its value (joint multipliers come with the accelerations).
        state.scalars[i].q += d;
        change = std::max(change, std::abs(d) / model_.scalars()[i].scale);
      } else {
        state.scalars[i].v += d;
      }
    }
    if (change <= 1e-12) break;
  }
  gather(model_, state, scratch_, vdot_base_);
  // a_0 = vdot_0. Arnold and Bruls (2007, sec. 4) correct a_0 by (alpha_m - alpha_f) h
  // times the jerk for full second order in the accelerations; tried here with the jerk of
  // an auxiliary h/100 step, it made the positions no more accurate (the order tests pass
  // either way) and, polluted by the stiff axial modes, raised the energy in the first step.
  a_base_ = vdot_base_;
  return true;
}

void GeneralizedAlpha::update_kinematics(State& state, double h) {
  a_ = (alpha_f_ * vdot_base_ + (1.0 - alpha_f_) * vdot_ - alpha_m_ * a_base_) / (1.0 - alpha_m_);
  for (size_t i = 0; i < model_.nodes().size(); ++i) {
    const int k = model_.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    const NodeState& b = base_.nodes[i];
    NodeState& n = state.nodes[i];
    const Vec6 vb = v_base_.segment<6>(k);
    const Vec6 ab = a_base_.segment<6>(k);
    const Vec6 an = a_.segment<6>(k);
    const Vec6 dq = vb + h * (0.5 - beta_) * ab + h * beta_ * an;
    const Vec6 v = vb + h * (1.0 - gamma_) * ab + h * gamma_ * an;
    n.x = b.x + h * dq.head<3>();
    n.R = retract(b.R, h * dq.tail<3>());
    n.v = v.head<3>();
    n.w = v.tail<3>();
    n.a = vdot_.segment<3>(k);
    n.wd = vdot_.segment<3>(k + 3);
  }
  // Scalar states by the trapezoidal rule, q_{n+1} = q_n + h (v_n + v_{n+1}) / 2 (second
  // order, A-stable; inflow dynamics carry their own damping, so no numerical dissipation
  // is added to them), with q_{n+1} the Newton unknown: then an algebraic state (whose
  // equation has no rate, the quasi-steady momentum inflow) is simply solved for, and its
  // meaningless rate never feeds the predictor (q_n).
  for (size_t i = 0; i < state.scalars.size(); ++i) {
    const int d = model_.scalar_dof(static_cast<int>(i));
    const ScalarState& b = base_.scalars[i];
    if (model_.dof_map().second_order(d)) {  // Newmark, as the node positions
      const double dq = v_base_[d] + h * (0.5 - beta_) * a_base_[d] + h * beta_ * a_[d];
      state.scalars[i].q = b.q + h * dq;
      state.scalars[i].v = v_base_[d] + h * (1.0 - gamma_) * a_base_[d] + h * gamma_ * a_[d];
      state.scalars[i].a = vdot_[d];
      continue;
    }
    state.scalars[i].q = vdot_[d];
    state.scalars[i].v = 2.0 * (vdot_[d] - b.q) / h - b.v;
  }
}

void GeneralizedAlpha::add_rotation_tangent(const State& state, double h, double c_q,
                                            double constraint_scale) {
  // psi_i = h dq_phi of each node in this step; T(psi) - I is about |psi| / 2.
  double largest = 0.0;
  for (size_t i = 0; i < model_.nodes().size(); ++i) {
    const int d = model_.first_dof(static_cast<int>(i));
    if (d < 0) continue;
    const Vec3 psi = h * (v_base_.segment<3>(d + 3) + h * (0.5 - beta_) * a_base_.segment<3>(d + 3) +
                          h * beta_ * a_.segment<3>(d + 3));
    step_tangent_[i] = tangent_so3(psi) - Mat3::Identity();
    largest = std::max(largest, psi.norm());
  }
  // Below this the correction changes the matrix by less than 5e-9 relative: skipped.
  if (largest < 1e-8) return;
  if (Ks_.nonZeros() == 0) Ks_ = assembler_.pattern();
  assembler_.assemble(state, JacobianCoefficients{1.0, 0.0, 0.0}, scratch_r_, &Ks_, constraint_scale);
  // Rotation column j of node i gains c_q sum_b K(:, b) (T - I)(b, j): the three rotation
  // columns of a node share their rows in the pattern (as in the step transition).
  const int* outer = J_.outerIndexPtr();
  const double* Kv = Ks_.valuePtr();
  double* Jv = J_.valuePtr();
  for (size_t i = 0; i < model_.nodes().size(); ++i) {
    const int first = model_.first_dof(static_cast<int>(i));
    if (first < 0) continue;
    const Mat3& D = step_tangent_[i];
    for (int a = 0; a < 3; ++a) {
      const int begin = outer[first + 3 + a], rows = outer[first + 4 + a] - begin;
      for (int b = 0; b < 3; ++b) {
        const double w = c_q * D(b, a);
        const int source = outer[first + 3 + b];
        for (int e = 0; e < rows; ++e) Jv[begin + e] += w * Kv[source + e];
      }
    }
  }
}

bool GeneralizedAlpha::attempt(State& state, double h, const InputSchedule& inputs, StepStatus& status) {
  base_.time = state.time;
  base_.nodes = state.nodes;  // same size after the first step: no allocation
  base_.scalars = state.scalars;
  gather(model_, base_, v_base_, scratch_);
  const double t = base_.time + h;
  state.time = t;
  inputs.set(t, state);
  // Predictor: the last accelerations. (Extrapolating them from two steps was tried: with
  // lightly damped axial modes rattling at a few steps per period it predicts worse.)
  vdot_ = vdot_base_;
  update_kinematics(state, h);

  const double scale = (1.0 - alpha_f_) / (1.0 - alpha_m_);
  // First-order states by the trapezoidal rule: d qdot / d q = 2 / h.
  const JacobianCoefficients c{h * h * beta_ * scale, h * gamma_ * scale, 1.0, 1.0, 2.0 / h};
  // Constraint rows divided by h^2 beta': the iteration matrix becomes
  // [M + h^2 beta' K, G^T; G, 0], whose conditioning does not degrade as h shrinks.
  const double constraint_scale = 1.0 / c.stiffness;
  const double dq_per_dvdot = h * h * beta_ * scale;  // position change per unit dvdot
  double previous = std::numeric_limits<double>::infinity();
  int factored_at = -1;  // iteration of this attempt whose state the matrix was built at
  int growing = 0;       // corrections that grew under a matrix of this attempt
  // A matrix from earlier steps that made the last step take many iterations (the
  // Jacobian moves fast: flapping blades under cyclic pitch) is rebuilt at once, not after
  // another slow start.
  if (last_iterations_ > kReuseIterations) factor_valid_ = false;
  for (int it = 0; it < opt_.max_iterations; ++it) {
    const bool need_factor = !factor_valid_ || factor_h_ != h;
    assembler_.assemble(state, c, r_, need_factor ? &J_ : nullptr, constraint_scale);
    if (!std::isfinite(r_.norm())) return false;
    if (need_factor) {
      if (opt_.exact_rotation_tangent) add_rotation_tangent(state, h, c.stiffness, constraint_scale);
      if (!lu_.factorize(J_)) {
        status.message = "iteration matrix is " + lu_.message();
        return false;
      }
      factor_valid_ = true;
      factor_h_ = h;
      factored_at = it;
      ++status.factorizations;
    }
    dv_ = -r_;
    lu_.solve(dv_);
    vdot_ += dv_;
    update_kinematics(state, h);
    ++status.iterations;
    // Change of the positions; scalar states count relative to their scale, times L.
    double change = dq_per_dvdot * dv_.head(model_.node_dof_count()).lpNorm<Eigen::Infinity>();
    for (size_t i = 0; i < model_.scalars().size(); ++i) {
      const int d = model_.scalar_dof(static_cast<int>(i));
      change = std::max(change, std::abs(dv_[d]) *
                                    (model_.dof_map().second_order(d) ? dq_per_dvdot : 1.0) *
                                    length_scale_ / model_.scalars()[i].scale);
    }
    // Stopping test on the error, not the last correction: with a reused (inexact) matrix
    // Newton contracts linearly at theta = change / previous, and the error left is about
    // change theta / (1 - theta) (Hairer and Wanner, Solving ODEs II, sec. IV.8). On the
    // first iteration theta is unknown: only a correction far below the tolerance ends it.
    const double theta = change / previous;
    const double tol = opt_.tolerance * length_scale_;
    // A correction at the rounding level of the positions always ends it (theta is noise there).
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * length_scale_;
    if (change <= rounding ||
        (it == 0 ? change <= 1e-2 * tol
                 : (theta < 1.0 && change * std::min(1.0, theta / (1.0 - theta)) <= tol))) {
      last_iterations_ = it + 1;
      return true;
    }
    // Slow (theta > kSlowContraction): rebuild the matrix at the current iterate. A
    // correction from a matrix just rebuilt is not compared with the chord corrections
    // before it (a Newton step may be longer than a slow chord step). Corrections that grow
    // under a matrix built in this attempt get kGrowingRebuilds rebuilds, then the caller
    // cuts the step.
    if (theta > kSlowContraction && factored_at != it) {
      if (factored_at >= 0 && theta >= 1.0 && ++growing > kGrowingRebuilds) return false;
      factor_valid_ = false;
    }
    previous = change;
  }
  return false;
}

StepStatus GeneralizedAlpha::step(State& state, double h, const InputSchedule& inputs) {
  StepStatus status;
  last_substeps_ = 0;  // no transition until this step is accepted
  start_.time = state.time;
  start_.nodes = state.nodes;
  start_.scalars = state.scalars;
  a_start_ = a_base_;
  vdot_start_ = vdot_base_;
  const double t_end = state.time + h;
  substep_count_ = 0;
  for (int cut = 0; cut <= opt_.max_halvings; ++cut) {
    const int pieces = 1 << cut;
    const double hs = h / pieces;
    bool ok = true;
    bool captured = true;  // every sub-step's transition so far (capture_substeps_)
    for (int p = 0; p < pieces && ok; ++p) {
      const double target = p == pieces - 1 ? t_end - state.time : hs;
      ok = attempt(state, target, inputs, status);
      if (ok && pieces > 1 && capture_substeps_ && captured) {
        if (substep_pool_.size() < static_cast<size_t>(pieces))
          substep_pool_.resize(static_cast<size_t>(pieces));
        captured = capture_transition(state, target, a_base_, substep_pool_[static_cast<size_t>(p)]);
      }
      if (ok) {
        a_base_ = a_;
        vdot_base_ = vdot_;
      }
    }
    substep_count_ = ok && pieces > 1 && capture_substeps_ && captured ? pieces : 0;
    if (ok) {
      status.converged = true;
      status.substeps = pieces;
      last_h_ = h;
      last_substeps_ = pieces;
      return status;
    }
    state.time = start_.time;
    state.nodes = start_.nodes;
    state.scalars = start_.scalars;
    a_base_ = a_start_;
    vdot_base_ = vdot_start_;
    factor_valid_ = false;
  }
  // Name the node where the last attempt left the largest residual: where to look.
  Eigen::Index worst = 0;
  r_.cwiseAbs().maxCoeff(&worst);
  std::string where;
  for (size_t i = 0; i < model_.nodes().size(); ++i) {
    const int k = model_.first_dof(static_cast<int>(i));
    if (k >= 0 && worst >= k && worst < k + 6) {
      where =
          model_.nodes()[i].label.empty() ? "node " + std::to_string(i) : model_.nodes()[i].label;
      where += worst - k < 3 ? " (force equation)" : " (moment equation)";
    }
  }
  if (worst >= model_.node_dof_count())
    where = model_.scalars()[static_cast<size_t>(worst - model_.node_dof_count())].label;
  std::ostringstream os;
  os << "Newton did not converge at t = " << t_end << " s even with the step cut to h/"
     << (1 << opt_.max_halvings) << "; largest residual " << r_.cwiseAbs().maxCoeff() << " at "
     << where << (status.message.empty() ? "" : "; " + status.message)
     << ". Reduce the time step (march.dt; periodic.steps_per_revolution of a periodic "
        "orbit), or check the loads and stiffness near that node";
  status.message = os.str();
  return status;
}

}  // namespace colibri
