// A rigid body attached to a node: a lumped mass on a blade (a tip weight, a balance mass, a
// damper's body), with its centre of mass off the node and its own rotary inertia, in the
// moving hub frame H (structure/rigid_inertia: centrifugal, Coriolis and Euler terms).
#pragma once

#include <string>

#include "model/element.hpp"
#include "structure/rigid_inertia.hpp"

namespace colibri {

class RigidBody final : public Element {
 public:
  // body: mass, centre of mass and inertia about the node, in the node frame.
  RigidBody(std::string label, int node, const RigidInertia& body)
      : label_(std::move(label)), node_(node), body_(body) {}

  const std::string& label() const override { return label_; }
  int node_count() const override { return 1; }
  int node(int) const override { return node_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;
  void add_energy(const State& state, EnergyBalance& balance) const override;
  // At rest in a frame at rest the body adds no stiffness: an empty factor (so that a free
  // structure carrying masses keeps the rigid-mode refinement, analysis/zero_roots.hpp).
  bool stiffness_factor(const State& state, Eigen::Ref<Eigen::MatrixXd> P,
                        Eigen::Ref<Eigen::MatrixXd> Q) const override;

 private:
  std::string label_;
  int node_;
  RigidInertia body_;
};

}  // namespace colibri
