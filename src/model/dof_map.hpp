// The dof map: the kind of every global unknown, built once by Model::finalize (STYLE.md:
// the model holds the dof map). Solvers loop over it instead of reading flags on nodes and
// scalars or casting elements to their types:
//   - the time integrator takes a dof's update rule (Newmark for translation, rotation and
//     second_order; the trapezoidal rule with the value as Newton unknown for first_order,
//     algebraic and multiplier) from its kind;
//   - the assembler scales the rows of multiplier dofs (the constraint equations) by the
//     solver's constraint scale;
//   - the eigen analysis finds the constraints (Joint elements) through constraints().
#pragma once

#include <vector>

namespace colibri {

enum class DofKind {
  translation,   // a node's dx (dofs 0..2 of a node)
  rotation,      // a node's dphi, left perturbation (dofs 3..5)
  second_order,  // a generalized coordinate with q, v, a (a hinge angle, a hub coordinate)
  first_order,   // a state with value and rate (a dynamic inflow state)
  algebraic,     // a first-order state whose equation has no rate (momentum inflow)
  multiplier,    // a Lagrange multiplier; its row is a constraint equation
};

// Node-like kinds: integrated as positions, Jacobian columns c_q dr/dq + c_v dr/dv + c_a dr/da.
inline bool second_order_kind(DofKind k) {
  return k == DofKind::translation || k == DofKind::rotation || k == DofKind::second_order;
}

// An element that owns multipliers (a joint, structure/joint.hpp): its constraint rows are
// the dofs of those multipliers; node(0) of the element is the parent, node(1) the child.
struct ConstraintBlock {
  int element = -1;     // index in Model::elements()
  int parent = -1;      // model node index of the parent (may be clamped)
  int child = -1;       // model node index of the child
  std::vector<int> rows;  // global dofs of its multipliers, in the element's order
};

class DofMap {
 public:
  int size() const { return static_cast<int>(kinds_.size()); }
  DofKind kind(int dof) const { return kinds_[static_cast<size_t>(dof)]; }
  bool second_order(int dof) const { return second_order_kind(kind(dof)); }
  bool constraint_row(int dof) const { return kind(dof) == DofKind::multiplier; }
  // Node dofs are [0, node_dofs()), scalar dofs [node_dofs(), size()).
  int node_dofs() const { return node_dofs_; }
  int multiplier_count() const { return static_cast<int>(multipliers_.size()); }
  const std::vector<int>& multipliers() const { return multipliers_; }  // their global dofs
  const std::vector<ConstraintBlock>& constraints() const { return constraints_; }
  // Index in constraints() of element e, or -1 when it owns no multipliers.
  int constraint_of(int element) const { return constraint_of_[static_cast<size_t>(element)]; }

 private:
  friend class Model;
  std::vector<DofKind> kinds_;
  int node_dofs_ = 0;
  std::vector<int> multipliers_;
  std::vector<ConstraintBlock> constraints_;
  std::vector<int> constraint_of_;
};

}  // namespace colibri
