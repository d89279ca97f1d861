// The linearized revolution of a periodic orbit: the step transitions of one revolution,
// captured while the revolution is integrated and kept, so that the monodromy
// Phi = Phi_N ... Phi_1 can be applied to any block of vectors afterwards without
// integrating again (solve/step_transition.hpp). One application costs, per step, two
// sparse products and one pass through that step's sparse factors: for the 4-blade elastic
// rotor (481 dofs, 120 steps) 4.5 ms, a fortieth of the plain revolution it linearizes. Dense
// monodromies (the small models, the test oracle) apply it to the identity; Krylov methods
// (shooting by GMRES on Phi - I, Floquet by Krylov-Schur) apply it to one vector at a time.
//
// Memory: per step the matrices K and C and the factors of dF/du (about 1 MB per step for
// the 4-blade elastic rotor with 10 elements per blade).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solve/step_transition.hpp"

namespace colibri {

class LinearizedRevolution {
 public:
  // A revolution of N steps to capture (the transitions' storage and sparse analysis are
  // kept from one revolution to the next).
  void reset(int steps);
  // The storage of the current step's next transition (one per step; a step the integrator
  // had to cut has one per sub-step, in order), and the end of the step.
  StepTransition& next_transition();
  void end_step() { step_end_.push_back(used_); }
  bool complete() const { return steps_ > 0 && static_cast<int>(step_end_.size()) == steps_; }
  int steps() const { return steps_; }
  // Transitions held (N, or more where steps were cut).
  int transitions() const { return used_; }
  // Rows of the state y = (q, v, vdot, a): 4 dof_count() (0 before a capture).
  Eigen::Index rows() const { return complete() ? pool_.front().rows() : 0; }

  // PhiY = Phi Y over the revolution (Y with 4 dof_count() rows; Y and PhiY different
  // matrices); in `history`, when given, the products after 0, 1, .., N steps. False when
  // the revolution is not complete or a product is not finite.
  bool apply(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
             std::vector<Eigen::MatrixXd>* history = nullptr) const;
  // The same with the parameters' columns of each transition added after it
  // (StepTransition::input_columns; Y has one column per parameter): X_{k+1} = Phi_k X_k +
  // G_k from X_0 = Y, the response of the revolution to its start Y and to the parameters.
  // From Y = 0, X_N = dy_N/dp at a fixed start. False too when a transition has no such
  // columns.
  bool apply_with_inputs(const Eigen::MatrixXd& Y, Eigen::MatrixXd& X,
                         std::vector<Eigen::MatrixXd>* history = nullptr) const;
  // How many times apply() ran, and the columns it carried (Krylov methods report them).
  long applications() const { return applications_; }
  long columns() const { return columns_; }

 private:
  std::vector<StepTransition> pool_;  // transitions 0 .. used_ - 1 in use
  int used_ = 0, steps_ = 0;
  std::vector<int> step_end_;  // after step k: transitions 0 .. step_end_[k] - 1
  mutable TransitionScratch scratch_;
  mutable Eigen::MatrixXd work_;
  mutable long applications_ = 0, columns_ = 0;
  bool product(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
               std::vector<Eigen::MatrixXd>* history, bool inputs) const;
};

}  // namespace colibri
