// The hub of elastic blades as a node on isotropic in-plane springs and dampers to the
// ground, written in the rotating hub frame H (rotor/rotor_model.cpp joins the blade roots
// to it and keeps it in the hub plane, unturned, with an in_plane joint; structure/joint.hpp).
//
// The ground point is H's origin. The support acts on the hub's displacement x (H
// components) and on its velocity relative to the ground, v + Omega x x (the damper does
// not turn with the rotor), in the plane normal to the shaft e_z (P = I - e_z e_z^T):
//   r = m a_inertial + k P x + c P (v + Omega x x),
// the inertia that of a point mass in the moving frame (structure/rigid_inertia). With
// equal stiffness and damping in every in-plane direction the equations are the same at
// every azimuth: time-invariant in H. (Anisotropic supports are periodic in H: the rigid
// rotor's multiblade route handles those.)
#pragma once

#include <string>

#include "model/element.hpp"

namespace colibri {

class HubNode final : public Element {
 public:
  // node: the hub's node (reference at H's origin); mass [kg], stiffness [N/m], damping
  // [N s/m] in the hub plane; shaft: e_z in H.
  HubNode(std::string label, int node, double mass, double stiffness, double damping,
          const Vec3& shaft);

  const std::string& label() const override { return label_; }
  int node_count() const override { return 1; }
  int node(int) const override { return node_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;
  void add_energy(const State& state, EnergyBalance& balance) const override;

 private:
  std::string label_;
  int node_;
  double mass_, stiffness_, damping_;
  Mat3 P_;  // projection on the hub plane
};

}  // namespace colibri
