#include "model/model.hpp"

#include <algorithm>
#include <stdexcept>

#include "math/rotation.hpp"

namespace colibri {

int Model::add_node(const Node& node) {
  nodes_.push_back(node);
  return static_cast<int>(nodes_.size()) - 1;
}

int Model::add_scalar(const Scalar& scalar) {
  scalars_.push_back(scalar);
  return static_cast<int>(scalars_.size()) - 1;
}

void Model::add_element(std::unique_ptr<Element> element) {
  elements_.push_back(std::move(element));
}

void Model::finalize() {
  first_dof_.assign(nodes_.size(), -1);
  dof_count_ = 0;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (!nodes_[i].clamped) {
      first_dof_[i] = dof_count_;
      dof_count_ += 6;
    }
  }
  node_dof_count_ = dof_count_;
  dof_count_ += static_cast<int>(scalars_.size());
  length_scale_ = 1e-3;
  for (const Node& n : nodes_) length_scale_ = std::max(length_scale_, n.x0.norm());
  max_element_dofs_ = 0;
  for (const auto& e : elements_) max_element_dofs_ = std::max(max_element_dofs_, e->local_dofs());
  build_dof_map();
}

void Model::build_dof_map() {
  DofMap& map = dof_map_;
  map.node_dofs_ = node_dof_count_;
  map.kinds_.assign(static_cast<size_t>(dof_count_), DofKind::translation);
  for (int k = 0; k < node_dof_count_; k += 6)
    for (int j = 3; j < 6; ++j) map.kinds_[static_cast<size_t>(k + j)] = DofKind::rotation;
  map.multipliers_.clear();
  for (size_t i = 0; i < scalars_.size(); ++i) {
    const Scalar& sc = scalars_[i];
    const int d = scalar_dof(static_cast<int>(i));
    DofKind kind = DofKind::first_order;
    if (sc.multiplier)
      kind = DofKind::multiplier;
    else if (sc.second_order)
      kind = DofKind::second_order;
    else if (sc.algebraic)
      kind = DofKind::algebraic;
    map.kinds_[static_cast<size_t>(d)] = kind;
    if (kind == DofKind::multiplier) map.multipliers_.push_back(d);
  }
  // Each multiplier belongs to exactly one element, which becomes a constraint block.
  std::vector<int> owner(scalars_.size(), -1);
  map.constraints_.clear();
  map.constraint_of_.assign(elements_.size(), -1);
  for (size_t k = 0; k < elements_.size(); ++k) {
    const Element& e = *elements_[k];
    ConstraintBlock block;
    for (int a = 0; a < e.scalar_count(); ++a) {
      const size_t i = static_cast<size_t>(e.scalar(a));
      if (!scalars_[i].multiplier) continue;
      if (owner[i] >= 0)
        throw std::logic_error("multiplier " + scalars_[i].label + " belongs to two elements (" +
                               elements_[static_cast<size_t>(owner[i])]->label() + ", " +
                               e.label() + ")");
      owner[i] = static_cast<int>(k);
      block.rows.push_back(scalar_dof(static_cast<int>(i)));
    }
    if (block.rows.empty()) continue;
    block.element = static_cast<int>(k);
    block.parent = e.node_count() > 0 ? e.node(0) : -1;
    block.child = e.node_count() > 1 ? e.node(1) : -1;
    map.constraint_of_[k] = static_cast<int>(map.constraints_.size());
    map.constraints_.push_back(std::move(block));
  }
  for (size_t i = 0; i < scalars_.size(); ++i)
    if (scalars_[i].multiplier && owner[i] < 0)
      throw std::logic_error("multiplier " + scalars_[i].label + " belongs to no element");
}

State Model::reference_state() const {
  State s;
  s.nodes.resize(nodes_.size());
  for (size_t i = 0; i < nodes_.size(); ++i) {
    s.nodes[i].x = nodes_[i].x0;
    s.nodes[i].R = nodes_[i].R0;
  }
  s.scalars.resize(scalars_.size());
  for (size_t i = 0; i < scalars_.size(); ++i) s.scalars[i].q = scalars_[i].initial;
  return s;
}

void Model::retract(State& state, const Eigen::VectorXd& dq) const {
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const int k = first_dof_[i];
    if (k < 0) continue;
    state.nodes[i].x += dq.segment<3>(k);
    state.nodes[i].R = colibri::retract(state.nodes[i].R, dq.segment<3>(k + 3));
  }
  for (size_t i = 0; i < scalars_.size(); ++i)
    state.scalars[i].q += dq[node_dof_count_ + static_cast<Eigen::Index>(i)];
}

void Model::difference(const State& from, const State& to, Eigen::VectorXd& dq) const {
  dq.resize(dof_count_);
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const int k = first_dof_[i];
    if (k < 0) continue;
    dq.segment<3>(k) = to.nodes[i].x - from.nodes[i].x;
    dq.segment<3>(k + 3) = colibri::difference(from.nodes[i].R, to.nodes[i].R);
  }
  for (size_t i = 0; i < scalars_.size(); ++i)
    dq[node_dof_count_ + static_cast<Eigen::Index>(i)] = to.scalars[i].q - from.scalars[i].q;
}

}  // namespace colibri
