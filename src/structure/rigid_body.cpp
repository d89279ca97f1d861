#include "structure/rigid_body.hpp"

namespace colibri {

void RigidBody::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                    Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const NodeState& n = state.nodes[static_cast<size_t>(node_)];
  Mat6 Ji = Mat6::Zero();
  add_rigid_inertia(body_, n, state.frame, r.head<6>(), J ? &Ji : nullptr, c.stiffness,
                    c.damping, c.mass);
  if (J) J->block<6, 6>(0, 0) += Ji;
}

void RigidBody::add_energy(const State& state, EnergyBalance& balance) const {
  add_rigid_energy(body_, state.nodes[static_cast<size_t>(node_)], state.frame, balance);
}

}  // namespace colibri
