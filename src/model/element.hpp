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
// An element may also depend on first-order scalar states (Model::add_scalar: inflow
// states). Their local dofs follow the node dofs; their Jacobian columns are
//   c.scalar_value() * dr/dq + c.scalar_rate() * dr/dqdot,
// which default to the stiffness and damping coefficients (so K and G see them); a time
// integrator that treats them with its own first-order rule sets them apart. Second-order
// scalar coordinates (Scalar::second_order, hinge angles) are node-like: their columns are
//   c.stiffness * dr/dq + c.damping * dr/dv + c.mass * dr/da.
#pragma once

#include <Eigen/Core>
#include <string>

#include "model/state.hpp"

namespace colibri {

struct JacobianCoefficients {
  double stiffness = 1.0;
  double damping = 0.0;
  double mass = 0.0;
  double scalar_q = -1.0;  // coefficient of dr/dq on scalar columns; < 0: as stiffness
  double scalar_v = -1.0;  // coefficient of dr/dqdot on scalar columns; < 0: as damping
  // Constraint equations (joints: structure/joint.hpp) are multiplied by constraint_scale:
  // the time integrator sets 1 / (h^2 beta'), so that its iteration matrix stays well
  // conditioned as the step shrinks. With acceleration_constraints they are imposed on the
  // accelerations instead (consistent initial accelerations).
  double constraint_scale = 1.0;
  bool acceleration_constraints = false;
  double scalar_value() const { return scalar_q < 0.0 ? stiffness : scalar_q; }
  double scalar_rate() const { return scalar_v < 0.0 ? damping : scalar_v; }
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
  virtual int stiffness_factor_rows() const { return 0; }
  virtual bool stiffness_factor(const State& /*state*/, Eigen::Ref<Eigen::MatrixXd> /*P*/,
                                Eigen::Ref<Eigen::MatrixXd> /*Q*/) const {
    return false;
  }
};

}  // namespace colibri
