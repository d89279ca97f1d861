// One step's transition of the generalized-alpha scheme, kept so that it can be applied
// again without integrating the step (solve/step_transition.cpp has the formulas).
//
// GeneralizedAlpha::capture_last_step_transition fills it at the end of a step: the
// Newmark coefficients of the step, each node's exp(psi) and T(psi) (psi the step's
// rotation), the stiffness and damping Jacobians K and C at the end of the step, and the
// sparse factorization of dF/du. Applying it to a block Y of 4 dof_count() rows costs two
// sparse products and one pass through the factors: the linearized revolution of a
// periodic orbit stores one per step and applies the monodromy to as many vectors as a
// Krylov method asks for, at a small fraction of the cost of integrating the revolution.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "math/types.hpp"
#include "model/assembly.hpp"
#include "solve/sparse_lu.hpp"

namespace colibri {

class Model;

// The work blocks of an application (shared by the steps of a revolution).
struct TransitionScratch {
  Eigen::MatrixXd Zq, Zv, rhs;
};

class StepTransition {
 public:
  // PhiY = Phi Y (Y with 4 dof_count() rows; Y and PhiY different matrices). False when Y
  // has the wrong size, the transition was never captured, or the result is not finite.
  bool apply(const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY, TransitionScratch& w) const;
  bool captured() const { return model_ != nullptr; }
  Eigen::Index rows() const;  // 4 dof_count() of the model (0 before a capture)
  // dy_{n+1}/dp at fixed y_n for the parameters the integrator was given
  // (GeneralizedAlpha::set_input_perturbations): 4 dof_count() rows, a column per parameter
  // (none without them).
  const Eigen::MatrixXd& input_columns() const { return inputs_; }

 private:
  friend class GeneralizedAlpha;
  const Model* model_ = nullptr;
  double h_ = 0.0;
  // Newmark coefficients: q1 and v1 on (v_n, vdot_n, a_n, u); a1 on (vdot_n, a_n, u).
  double q_v_ = 0.0, q_d_ = 0.0, q_a_ = 0.0, q_u_ = 0.0;
  double v_d_ = 0.0, v_a_ = 0.0, v_u_ = 0.0;
  double a_vd_ = 0.0, a_a_ = 0.0, s_ = 0.0;
  std::vector<Mat3> exp_, tangent_;  // exp(psi), T(psi) of each node (identity: no dofs)
  // Per dof, the coefficients of u in q1 and v1 (q_u, v_u; first-order and algebraic
  // scalars 1 and 2 / h): the end rows as two diagonal scalings of du.
  Eigen::VectorXd u_in_q_, u_in_v_;
  SparseMatrix K_, C_;               // at the end of the step
  SparseLU Fu_lu_;                   // dF/du
  Eigen::MatrixXd inputs_;           // dy_{n+1}/dp (input_columns)
};

}  // namespace colibri
