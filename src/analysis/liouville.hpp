// Liouville's formula along a periodic orbit (issue 18, item 6: "det(Phi) against
// exp(integral of tr A) where it is computable"). For the linearized motion x' = A(t) x
// about an orbit of period T, the monodromy Phi(T) has det Phi(T) = exp(int_0^T tr A dt)
// (Liouville; e.g. Hartman, Ordinary Differential Equations, ch. IV, sec. 1): the product
// of all Floquet multipliers, known without the monodromy. The integrator's monodromy has
// besides the physical multipliers the scheme's parasitic ones (near 0 for rho_inf < 1);
// the product of its physical ones converges to it at second order in the step
// (tests/verification_liouville.cpp; docs/formulation.md, Floquet analysis).
//
// Where it is computable here: a model whose unknowns are all second-order generalized
// coordinates (DofKind::second_order: rigid blades' hinge angles, hub coordinates),
// linearized at a state as M dq'' + C dq' + K dq = 0 with K, C, M the model's own Jacobian
// blocks (c_q, c_v, c_a = (1,0,0), (0,1,0), (0,0,1), model/element.hpp). In first-order
// form x = (dq, dq'), A = [0, I; -M^-1 K, -M^-1 C], so
//     tr A = -tr(M^-1 C).
// Refused (LiouvilleTrace::refusal says which unknown): node dofs (the rotations' left
// perturbation adds a kinematic block to A that this does not form), first-order and
// algebraic states and Lagrange multipliers (their rows need the reduced first-order
// form, not built).
//
// The integral over a revolution sampled at N + 1 equally spaced states s_0 .. s_N
// (s_N = s_0 on a periodic orbit) is the periodic trapezoidal rule, T / (N m) times the sum
// of tr A over N m equally spaced instants: spectrally accurate for a smooth periodic
// integrand (Trefethen and Weideman, SIAM Rev. 56, 2014). With m > 1 the states between
// two samples are the quintic Hermite interpolant of each coordinate's q, v, a (error
// O(h^6), far below the orbit's own), their inputs set by the schedule: the resolution a
// narrow feature of tr A(t) needs, such as a blade station crossing the reverse-flow
// boundary at high advance ratio, where the integrand varies over a fraction of a step
// and sampling it at the steps alone errs by O(h) times its height.
//
// M, C (and K) are assembled sparse and factored dense at every instant: meant for the
// small models it applies to (rigid rotors), not for a step loop.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "model/assembly.hpp"
#include "model/input_schedule.hpp"
#include "model/model.hpp"
#include "model/state.hpp"

namespace colibri {

class LiouvilleTrace {
 public:
  // Empty when the formula above applies to `model`; otherwise the reason, naming the
  // first unknown it does not cover.
  static std::string refusal(const Model& model);

  // Throws std::invalid_argument with refusal(model) when it is not empty.
  explicit LiouvilleTrace(const Model& model);

  // tr A = -tr(M^-1 C) at `state` (its inputs set: frame, flight condition, controls).
  // False when M is singular there (a coordinate without inertia).
  bool trace(const State& state, double& value);

  // A = [0, I; -M^-1 K, -M^-1 C] itself at `state` (2 dof_count() square). False when M is
  // singular there.
  bool first_order_matrix(const State& state, Eigen::MatrixXd& A);

  // int_0^T tr A dt over `revolution` (N + 1 states, equally spaced over `period`, the
  // last one the first's period later), by the periodic trapezoidal rule on `refine` m
  // instants per interval (m = 1: the samples themselves; m > 1: interpolated states,
  // `inputs` setting their frame, controls and load factor). False (with `message`) when M
  // is singular at an instant, fewer than 2 states or m < 1 are given.
  bool integral(const std::vector<State>& revolution, double period, const InputSchedule& inputs,
                int refine, double& value, std::string& message);

 private:
  const Model& model_;
  Assembler assembler_;
  SparseMatrix stiffness_, damping_, mass_;
  Eigen::VectorXd residual_;
  Eigen::MatrixXd dense_mass_, dense_damping_, dense_stiffness_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  State between_;  // an interpolated state
};

}  // namespace colibri
