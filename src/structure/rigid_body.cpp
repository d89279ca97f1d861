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

bool RigidBody::stiffness_factor(const State& state, Eigen::Ref<Eigen::MatrixXd>,
                                 Eigen::Ref<Eigen::MatrixXd>) const {
  const NodeState& n = state.nodes[static_cast<size_t>(node_)];
  const HubFrameMotion& f = state.frame;
  return f.omega.isZero() && f.omega_dot.isZero() && f.acceleration.isZero() && n.v.isZero() &&
         n.w.isZero() && n.a.isZero() && n.wd.isZero();
}

void RigidBody::add_energy(const State& state, EnergyBalance& balance) const {
  add_rigid_energy(body_, state.nodes[static_cast<size_t>(node_)], state.frame, balance);
}

}  // namespace colibri
