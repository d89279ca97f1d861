#include "structure/hub_node.hpp"

#include "math/rotation.hpp"
#include "structure/rigid_inertia.hpp"

namespace colibri {

HubNode::HubNode(std::string label, int node, double mass, double stiffness, double damping,
                 const Vec3& shaft)
    : label_(std::move(label)),
      node_(node),
      mass_(mass),
      stiffness_(stiffness),
      damping_(damping),
      P_(Mat3::Identity() - shaft.normalized() * shaft.normalized().transpose()) {}

void HubNode::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                  Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const NodeState& n = state.nodes[static_cast<size_t>(node_)];
  const Vec3& W = state.frame.omega;
  RigidInertia body;
  body.mass = mass_;
  Mat6 Ji = Mat6::Zero();
  add_rigid_inertia(body, n, state.frame, r.head<6>(), J ? &Ji : nullptr, c.stiffness, c.damping,
                    c.mass);
  r.head<3>() += P_ * (stiffness_ * n.x + damping_ * (n.v + W.cross(n.x)));
  if (!J) return;
  Ji.block<3, 3>(0, 0) += c.stiffness * (stiffness_ * P_ + damping_ * P_ * skew(W));
  Ji.block<3, 3>(0, 0) += c.damping * damping_ * P_;
  J->block<6, 6>(0, 0) += Ji;
}

void HubNode::add_energy(const State& state, EnergyBalance& balance) const {
  const NodeState& n = state.nodes[static_cast<size_t>(node_)];
  RigidInertia body;
  body.mass = mass_;
  add_rigid_energy(body, n, state.frame, balance);
  balance.strain += 0.5 * stiffness_ * (P_ * n.x).squaredNorm();
}

}  // namespace colibri
