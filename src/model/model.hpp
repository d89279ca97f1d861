// The model: nodes, elements and the dof map. Immutable once built (STYLE.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/dof_map.hpp"
#include "model/element.hpp"

namespace colibri {

struct Node {
  std::string label;
  Vec3 x0 = Vec3::Zero();      // reference position in H [m]
  Mat3 R0 = Mat3::Identity();  // reference orientation
  bool clamped = false;        // fixed to the hub frame: no unknowns
};

// A scalar unknown: a first-order state (an inflow state) unless flagged otherwise; label,
// the size it typically has (for solver tolerances) and its unit, for messages. Its kind
// in the dof map (model/dof_map.hpp): multiplier, else second_order, else algebraic, else
// first_order.
struct Scalar {
  std::string label;
  double scale = 1.0;  // typical magnitude of q
  std::string unit;
  double initial = 0.0;  // value in the reference state (a starting guess for Newton)
  // A second-order generalized coordinate (q, v, a; integrated like node positions, its
  // Jacobian columns take the stiffness, damping and mass coefficients) instead of a
  // first-order state.
  bool second_order = false;
  // A first-order state whose equation has no rate (quasi-steady momentum inflow).
  bool algebraic = false;
  // A Lagrange multiplier of a constraint element (a joint's reaction): solved for like an
  // algebraic state, its row is a constraint equation (scaled by the solver).
  bool multiplier = false;
};

class Model {
 public:
  int add_node(const Node& node);
  int add_scalar(const Scalar& scalar);
  void add_element(std::unique_ptr<Element> element);
  // Assigns dof numbers and builds the dof map; call once after the last node/element is
  // added. Throws std::logic_error when a multiplier belongs to no element or to two.
  void finalize();

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Scalar>& scalars() const { return scalars_; }
  const std::vector<std::unique_ptr<Element>>& elements() const { return elements_; }
  int dof_count() const { return dof_count_; }
  // First global dof of node i (6 consecutive), or -1 when the node is clamped.
  int first_dof(int node) const { return first_dof_[node]; }
  // Global dof of scalar i; scalar dofs follow all node dofs, from node_dof_count() on.
  int scalar_dof(int i) const { return node_dof_count_ + i; }
  int node_dof_count() const { return node_dof_count_; }
  int max_element_dofs() const { return max_element_dofs_; }
  const DofMap& dof_map() const { return dof_map_; }
  // The model's size: the largest reference node distance from the hub origin, at least
  // 1e-3 m. Solvers scale their position tolerances by it.
  double length_scale() const { return length_scale_; }

  // A state at the reference configuration, at rest.
  State reference_state() const;
  // Applies the tangent-space increment dq (size dof_count) to positions and orientations
  // (and adds it to the scalar states).
  void retract(State& state, const Eigen::VectorXd& dq) const;
  // The increment dq with retract(from, dq) = to (positions, orientations, scalar values).
  void difference(const State& from, const State& to, Eigen::VectorXd& dq) const;

 private:
  void build_dof_map();

  std::vector<Node> nodes_;
  std::vector<Scalar> scalars_;
  std::vector<std::unique_ptr<Element>> elements_;
  std::vector<int> first_dof_;
  int node_dof_count_ = 0;
  int dof_count_ = 0;
  int max_element_dofs_ = 0;
  DofMap dof_map_;
  double length_scale_ = 1e-3;
};

}  // namespace colibri
