// The element interface: an element knows physics, not time (STYLE.md).
//
// It adds its residual r (inertial minus internal minus applied loads, so that r = 0 is
// equilibrium and the stiffness block is positive for a stable structure) and, on request,
//   J = c.stiffness * dr/dq + c.damping * dr/dv + c.mass * dr/da
// where q holds per node the tangent-space increment (dx, dphi) with the left perturbation
// R <- exp(dphi) R (math/rotation.hpp), v = (v, w) and a = (a, wd). The caller chooses the
// coefficients: (1,0,0) for statics, (1,0,0),(0,1,0),(0,0,1) to extract K, G, M, and the
// integrator's own for time marching.
//
// An element may also depend on scalar unknowns (Model::add_scalar); their local dofs
// follow the node dofs, and their kinds are in the model's dof map (model/dof_map.hpp).
// Second-order scalar coordinates (hinge angles) are node-like: their columns are
//   c.stiffness * dr/dq + c.damping * dr/dv + c.mass * dr/da.
// First-order states (inflow states; algebraic ones and multipliers too) have columns
//   c.state_value * dr/dq + c.state_rate * dr/dqdot.
// Built from (c_q, c_v, c_a) the state coefficients are (c_q, c_v), so that K and G see
// those columns; a time integrator with its own first-order rule sets them apart. They
// cannot be a column scaling applied after the element: dr/dq and dr/dqdot of one column
// (an inflow equation) are summed inside the element with coefficients whose ratio differs
// from c_v / c_q (docs/formulation.md, "The dof map").
//
// Constraint rows (the rows of a joint's multipliers) are written unscaled; the assembler
// scales them by the solver's constraint scale (model/assembly.hpp).
#pragma once

#include <Eigen/Core>
#include <string>

#include "model/state.hpp"

namespace colibri {

struct JacobianCoefficients {
  double stiffness = 1.0;    // c_q
  double damping = 0.0;      // c_v
  double mass = 0.0;         // c_a
  double state_value = 1.0;  // on dr/dq of first-order state columns
  double state_rate = 0.0;   // on dr/dqdot of first-order state columns
  // With acceleration_constraints a constraint element writes its constraint rows at the
  // acceleration level, G vdot + d^2c/dt^2 with Jacobian c.mass G (consistent initial
  // accelerations). A different equation, not a coefficient: only the element knows the
  // explicit time dependence of its constraint (a pitch command), so it stays here.
  bool acceleration_constraints = false;

  JacobianCoefficients() = default;
  JacobianCoefficients(double c_q, double c_v, double c_a)
      : stiffness(c_q), damping(c_v), mass(c_a), state_value(c_q), state_rate(c_v) {}
  // The first-order state coefficients set apart (a time integrator's first-order rule).
  JacobianCoefficients(double c_q, double c_v, double c_a, double value, double rate)
      : stiffness(c_q), damping(c_v), mass(c_a), state_value(value), state_rate(rate) {}
  double scalar_value() const { return state_value; }
  double scalar_rate() const { return state_rate; }
};

// Energy and momenta of the model in the inertial frame (for conservation checks).
struct EnergyBalance {
  double kinetic = 0.0;                  // [J]
  double strain = 0.0;                   // [J]
  Vec3 linear_momentum = Vec3::Zero();   // [kg m/s], hub-frame components
  Vec3 angular_momentum = Vec3::Zero();  // about the hub origin [kg m^2/s]
};

class Element {
 public:
  virtual ~Element() = default;
  virtual const std::string& label() const = 0;
  virtual int node_count() const = 0;
  virtual int node(int i) const = 0;  // model index of local node i; 6 local dofs per node
  virtual int scalar_count() const { return 0; }
  virtual int scalar(int /*i*/) const { return -1; }  // model index of local scalar i
  int local_dofs() const { return 6 * node_count() + scalar_count(); }

  // Adds the residual to r (size local_dofs()) and, when J is not null, the scaled
  // Jacobian to *J (square, same size). Must not allocate.
  virtual void add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                   Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const = 0;

  // Adds the element's kinetic and strain energy and momenta. Elements that store no
  // energy (applied loads) add nothing.
  virtual void add_energy(const State& state, EnergyBalance& balance) const {}

  // The stiffness in factored form dr/dq = P^T Q, with P and Q of stiffness_factor_rows()
  // x local_dofs(), for an element whose stiffness is exactly that at `state` (an
  // unstressed structure at rest in a frame at rest: Q maps a motion to its strain
  // increments times the section stiffness, P to the virtual strains its loads work on).
  // The eigen analysis refines the near-zero roots of a free structure with it
  // (analysis/zero_roots.hpp): for a rigid motion P u and Q u are rounding-level strains,
  // and their product loses nothing, where u^T K u is a difference of large entries.
  // Returns false where that does not hold (the default: an element whose stiffness is not
  // a strain stiffness, or a stressed or moving state).
  // Whether the element's loads approximate the gradient of a potential (the strain energy
  // of a continuum) without being one exactly, so that the non-symmetric part of its
  // stiffness, less the connection term of the rotations, is a discretization error: the
  // finite-volume beam. The eigen analysis estimates the spurious damping of the modes from
  // it (analysis/spurious_damping.hpp). False (the default) for elements that are exact
  // gradients (springs, rigid inertia) and for non-conservative physics (aerodynamics,
  // dampers, inflow), whose non-symmetric stiffness is physical.
  virtual bool approximates_potential() const { return false; }

  virtual int stiffness_factor_rows() const { return 0; }
  virtual bool stiffness_factor(const State& /*state*/, Eigen::Ref<Eigen::MatrixXd> /*P*/,
                                Eigen::Ref<Eigen::MatrixXd> /*Q*/) const {
    return false;
  }
};

}  // namespace colibri
