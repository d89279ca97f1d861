#include "structure/hub_node.hpp"

#include "math/rotation.hpp"

namespace colibri {

HubNode::HubNode(std::string label, int node, const HubNodeProperties& properties,
                 const Vec3& shaft)
    : label_(std::move(label)),
      node_(node),
      p_(properties),
      ez_(shaft.normalized()),
      P_(Mat3::Identity() - ez_ * ez_.transpose()) {
  // The airframe as a point mass at its centre of mass (the node frame's -h e_z; node frame
  // = H in the reference): its inertia about the node is the parallel-axis term alone.
  airframe_.mass = p_.mass;
  airframe_.offset = -p_.centre_below_hub * ez_;
  airframe_.inertia = -p_.mass * skew(airframe_.offset) * skew(airframe_.offset);
}

void HubNode::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                  Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const NodeState& n = state.nodes[static_cast<size_t>(node_)];
  const Vec3& W = state.frame.omega;
  Mat6 Ji = Mat6::Zero();
  add_rigid_inertia(airframe_, n, state.frame, r.head<6>(), J ? &Ji : nullptr,
                    c.stiffness, c.damping, c.mass);
  r.head<3>() += P_ * (p_.stiffness * n.x + p_.damping * (n.v + W.cross(n.x)));
  if (J) {
    Ji.block<3, 3>(0, 0) += c.stiffness * (p_.stiffness * P_ + p_.damping * P_ * skew(W));
    Ji.block<3, 3>(0, 0) += c.damping * p_.damping * P_;
  }
  if (p_.tilts) {
    const double I = p_.tilt_inertia;
    const Vec3 RW = n.R * W, RWd = n.R * state.frame.omega_dot, shaft = n.R * ez_;
    const Vec3 omega_a = W + n.w - RW;
    const Vec3 omega_a_dot = state.frame.omega_dot + n.wd - n.w.cross(RW) - RWd;
    r.segment<3>(3) += I * (omega_a_dot + W.cross(omega_a)) +
                       p_.tilt_stiffness * ez_.cross(shaft) + p_.tilt_damping * P_ * omega_a;
    if (J) {
      // d/dphi (R v -> R v + dphi x R v), d/dw, d/dw'.
      const Mat3 Wx = skew(W), RWx = skew(RW);
      Ji.block<3, 3>(3, 3) +=
          c.stiffness * (I * (skew(n.w) * RWx + skew(RWd) + Wx * RWx) -
                         p_.tilt_stiffness * skew(ez_) * skew(shaft) + p_.tilt_damping * P_ * RWx);
      Ji.block<3, 3>(3, 3) += c.damping * (I * (RWx + Wx) + p_.tilt_damping * P_);
      Ji.block<3, 3>(3, 3).diagonal().array() += c.mass * I;
    }
  }
  if (J) J->block<6, 6>(0, 0) += Ji;
}

void HubNode::add_energy(const State& state, EnergyBalance& balance) const {
  const NodeState& n = state.nodes[static_cast<size_t>(node_)];
  add_rigid_energy(airframe_, n, state.frame, balance);
  balance.strain += 0.5 * p_.stiffness * (P_ * n.x).squaredNorm();
  if (!p_.tilts) return;
  const Vec3 omega_a = state.frame.omega + n.w - n.R * state.frame.omega;
  balance.kinetic += 0.5 * p_.tilt_inertia * omega_a.squaredNorm();
  balance.angular_momentum += p_.tilt_inertia * omega_a;
  balance.strain += p_.tilt_stiffness * (1.0 - ez_.dot(n.R * ez_));
}

}  // namespace colibri
