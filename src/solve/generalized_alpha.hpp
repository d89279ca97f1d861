// Lie-group generalized-alpha time integrator (Arnold and Bruls, Multibody Syst. Dyn. 18,
// 2007; Chung and Hulbert, J. Appl. Mech. 60, 1993), written on the left (hub-frame)
// perturbation of the node orientations used everywhere in colibri:
//   x_{n+1} = x_n + h dx_n,   R_{n+1} = exp(h dphi_n) R_n,
//   (dx, dphi)_n = v_n + h (1/2 - beta) a_n + h beta a_{n+1},
//   v_{n+1} = v_n + h (1 - gamma) a_n + h gamma a_{n+1},
//   (1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) vdot_{n+1} + alpha_f vdot_n,
// with the equations of motion r(q_{n+1}, v_{n+1}, vdot_{n+1}, t_{n+1}) = 0 solved by Newton
// for vdot_{n+1}. Second order, A-stable (unconditionally stable for linear problems), with
// the spectral radius at infinity rho_inf in [0, 1] setting the high-frequency dissipation:
//   alpha_m = (2 rho - 1)/(rho + 1), alpha_f = rho/(rho + 1), gamma = 1/2 + alpha_f - alpha_m,
//   beta = (gamma + 1/2)^2 / 4.
// The iteration matrix is the elements' Jacobian with c_a = 1, c_v = h gamma', c_q = h^2 beta'
// (gamma' = gamma (1 - alpha_f)/(1 - alpha_m), beta' = beta (1 - alpha_f)/(1 - alpha_m)),
// the tangent of exp taken as the identity there, or (exact_rotation_tangent) the node
// rotation columns of the stiffness part times T(h dq_phi): flapping at 2 rad/s turns a
// node by 0.02 rad in a step, and the identity is then 1 % off in the columns of the stiff
// bending couplings (measured against finite differences), a linear Newton rate. The
// factorization is reused across iterations and steps while Newton converges
// fast, and rebuilt when it slows; a step whose Newton fails is retried in halves.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/assembly.hpp"
#include "model/input_schedule.hpp"
#include "solve/sparse_lu.hpp"
#include "solve/step_transition.hpp"

namespace colibri {

struct GeneralizedAlphaOptions {
  double rho_inf = 0.8;      // spectral radius at infinite frequency, 0..1
  double tolerance = 1e-10;  // Newton: on the increment of the positions, relative to L
  int max_iterations = 12;   // per attempt
  int max_halvings = 6;      // step cutting before giving up
  // The exponential map's tangent in the iteration matrix (else the identity): one more
  // assembly per factorization. Measured: it lets the shooting's tight step tolerance
  // converge where the identity's linear rate ran into cut steps (forward flight), while
  // marches at their looser tolerance cut more steps with it (docs/formulation.md).
  bool exact_rotation_tangent = false;
};

struct StepStatus {
  bool converged = false;
  int iterations = 0;  // Newton iterations of the accepted step (all sub-steps)
  int factorizations = 0;
  int substeps = 1;
  std::string message;  // when it failed: time, and what Newton saw
};

class GeneralizedAlpha {
 public:
  GeneralizedAlpha(const Model& model, const GeneralizedAlphaOptions& options);
  // Consistent initial accelerations: solves M vdot_0 = -r(q_0, v_0, 0, t_0) and sets the
  // algorithmic accelerations to them.
  bool initialize(State& state, const InputSchedule& inputs);
  // Advances state from state.time to state.time + h.
  StepStatus step(State& state, double h, const InputSchedule& inputs);

  double length_scale() const { return length_scale_; }

  // The step transition (solve/step_transition.cpp; Floquet analysis takes its product over
  // a period, the monodromy): the derivative of the integrator's state after the last
  // step() with respect to the state before it, y = (q, v, vdot, a), 4 dof_count() entries
  // in that order, each over the model's dofs: q the tangent increments (dx, dphi, the left
  // perturbation of the orientations) and scalar values, v velocities and rates, vdot
  // accelerations (for first-order and algebraic scalars, their value again: the Newton
  // unknown), a the algorithmic accelerations. Exact for the scheme (the exponential map's
  // tangent included): one assembly of K, C and M at the end of the step, one sparse
  // factorization, 4 dof_count() solves. `end` is the state step() returned. False when
  // that step was cut (its transition is a product over the sub-steps) or the matrix is
  // singular.
  bool last_step_transition(const State& end, Eigen::MatrixXd& Phi);
  // The transition applied to the columns of Y (4 dof_count() rows): PhiY = Phi Y, without
  // forming Phi. Its cost is one sparse factorization and Y.cols() sparse solves, so a
  // Floquet analysis on a reduced basis of k columns pays O(k) solves per step. Y and PhiY
  // must be different matrices (false otherwise). False too when dF/du is near singular.
  bool apply_last_step_transition(const State& end, const Eigen::MatrixXd& Y,
                                  Eigen::MatrixXd& PhiY);
  // The transition kept in `out`, to be applied later (solve/step_transition.hpp: the
  // linearized revolution stores one per step). Same cost and failures as above, without
  // the solves; `out` keeps its storage and sparse analysis from one capture to the next.
  bool capture_last_step_transition(const State& end, StepTransition& out);
  // Steps that had to be cut: with capture on, step() also captures the transition of each
  // sub-step of a cut step (their product, in order, is the step's transition), so that a
  // shooting or Floquet revolution need not fail where one step needed cutting. After a
  // step() with substeps > 1: substep_transitions() of them were captured (0 when one of
  // them was singular), substep_transition(i) the i-th, to be swapped into the caller's
  // storage (the pool keeps its storage either way).
  void set_capture_substeps(bool on) { capture_substeps_ = on; }
  // Input sensitivities (the trim's Jacobian, analysis/trim_sensitivity.hpp): with
  // `schedules` set (nullptr: off), every transition captured also carries the derivative of
  // the end state y_{n+1} with respect to parameters p_j at fixed y_n, parameter j's inputs
  // being those of schedules[j] (the inputs at p + step e_j): by a forward difference of the
  // residual at the end of the step,
  //   dy_{n+1}/dp_j = (the end rows of) -(dF/du)^-1 (r(end; p + step e_j) - r(end; p)) / step,
  // the inputs entering the residual at t_{n+1} only (StepTransition::input_columns). One
  // residual assembly and one solve per parameter and step.
  void set_input_perturbations(const std::vector<const InputSchedule*>* schedules, double step) {
    input_schedules_ = schedules;
    input_step_ = step;
  }
  int substep_transitions() const { return substep_count_; }
  StepTransition& substep_transition(int i) { return substep_pool_[static_cast<size_t>(i)]; }
  // The algorithmic state (vdot, a) the next step starts from, and a way to set it (with a
  // state whose q and v it belongs to): finite-difference checks of the transition.
  const Eigen::VectorXd& accelerations() const { return vdot_base_; }
  const Eigen::VectorXd& algorithmic_accelerations() const { return a_base_; }
  void set_algorithmic_state(const Eigen::VectorXd& vdot, const Eigen::VectorXd& a) {
    vdot_base_ = vdot;
    a_base_ = a;
  }

 private:
  bool attempt(State& state, double h, const InputSchedule& inputs, StepStatus& status);
  // The transition of the attempt just made: of size h from the algorithmic accelerations
  // a_n (those it started from) to `end`.
  bool capture_transition(const State& end, double h, const Eigen::VectorXd& a_n,
                          StepTransition& out);
  void update_kinematics(State& state, double h);  // from base_, vdot_ -> q, v, vdot
  // The exponential map's tangent in the iteration matrix: the node rotation columns of
  // the stiffness part times T(psi), psi = h dq_phi the step's rotation increment.
  void add_rotation_tangent(const State& state, double h, double c_q, double constraint_scale);

  const Model& model_;
  GeneralizedAlphaOptions opt_;
  double alpha_m_, alpha_f_, gamma_, beta_;
  double length_scale_;
  Assembler assembler_;
  SparseMatrix J_;
  SparseMatrix Ks_;  // the stiffness part alone, for the rotation tangent
  Eigen::VectorXd scratch_r_;
  std::vector<Mat3> step_tangent_;  // T(psi) - I of each node in the step being solved
  SparseLU lu_;
  bool factor_valid_ = false;
  double factor_h_ = 0.0;
  int last_iterations_ = 0;  // Newton iterations of the last converged attempt
  double last_h_ = 0.0;      // the last step()'s size and sub-step count (its transition)
  int last_substeps_ = 0;
  // The transition's work (sized on first use, then reused: Floquet calls it every step).
  SparseMatrix M_, Fu_;
  StepTransition transition_;  // of apply_last_step_transition
  TransitionScratch transition_scratch_;
  std::vector<int> dof_node_;  // node of each node dof
  bool capture_substeps_ = false;
  std::vector<StepTransition> substep_pool_;  // the sub-steps' transitions of a cut step
  const std::vector<const InputSchedule*>* input_schedules_ = nullptr;
  double input_step_ = 0.0;
  State input_state_;               // the end of the step with a parameter's inputs
  Eigen::VectorXd input_residual_;  // its residual
  int substep_count_ = 0;
  State base_;                  // state at t_n
  State start_;                 // state at the start of step(), for step cutting
  Eigen::VectorXd a_, a_base_;  // algorithmic accelerations at t_{n+1}, t_n
  Eigen::VectorXd vdot_, vdot_base_, v_base_;
  Eigen::VectorXd r_, dv_, scratch_, a_start_, vdot_start_;
};

}  // namespace colibri
