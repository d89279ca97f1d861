// Error-controlled reference integrator: SUNDIALS IDA (variable order 1-5 and variable
// step, BDF) on the equations of motion written as a first-order DAE in local coordinates:
// each node's orientation is R = exp(psi) R_0 with psi its rotation vector relative to the
// orientation at the start (fine while |psi| < pi, as in the vibration and spin-up cases
// it is used for), and
//   x' = v,   psi' = T(psi)^-1 w,   r(q, v, (v', w'), t) = 0.
// The Newton matrix is IDA's dense difference quotient: meant for the small models that
// give reference solutions and work-precision comparisons, not for production runs.
#pragma once

#include <memory>

#include "solve/generalized_alpha.hpp"

namespace colibri {

struct IdaStatistics {
  long steps = 0;
  long residual_evaluations = 0;
  long jacobian_evaluations = 0;
  long nonlinear_iterations = 0;
  int last_order = 0;
};

class IdaIntegrator {
 public:
  // rtol, atol: IDA's relative and absolute tolerances (atol in the units of x, psi, v, w).
  // `inputs` must outlive the integrator (a temporary is refused at compile time).
  IdaIntegrator(const Model& model, const InputSchedule& inputs, double rtol, double atol);
  IdaIntegrator(const Model& model, const InputSchedule&& inputs, double rtol, double atol) = delete;
  ~IdaIntegrator();
  IdaIntegrator(const IdaIntegrator&) = delete;
  IdaIntegrator& operator=(const IdaIntegrator&) = delete;

  // Starts from `state` (positions, orientations, velocities at state.time); the initial
  // accelerations are made consistent (M vdot = -r). Returns false with message() set.
  bool initialize(const State& state);
  // Integrates to t_out and writes the solution there into `state`.
  bool advance(double t_out, State& state);
  IdaStatistics statistics() const;
  const std::string& message() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace colibri
