#include "model/assembly.hpp"

#include <algorithm>
#include <cassert>

namespace colibri {

Assembler::Assembler(const Model& model) : model_(model) {
  const int n = model.dof_count();
  groups_.resize(model.elements().size());
  for (size_t k = 0; k < model.elements().size(); ++k) {
    const Element& e = *model.elements()[k];
    for (int a = 0; a < e.node_count(); ++a)
      groups_[k].push_back(Group{model.first_dof(e.node(a)), 6, 6 * a, false});
    for (int a = 0; a < e.scalar_count(); ++a) {
      const int d = model.scalar_dof(e.scalar(a));
      groups_[k].push_back(
          Group{d, 1, 6 * e.node_count() + a, model.dof_map().constraint_row(d)});
    }
  }

  std::vector<Eigen::Triplet<double, int>> triplets;
  for (const auto& groups : groups_)
    for (const Group& ga : groups) {
      if (ga.global < 0) continue;
      for (const Group& gb : groups) {
        if (gb.global < 0) continue;
        for (int i = 0; i < ga.size; ++i)
          for (int j = 0; j < gb.size; ++j)
            triplets.emplace_back(ga.global + i, gb.global + j, 0.0);
      }
    }
  pattern_.resize(n, n);
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();

  block_offsets_.resize(model.elements().size());
  for (size_t k = 0; k < model.elements().size(); ++k) {
    const std::vector<Group>& groups = groups_[k];
    const int m = model.elements()[k]->local_dofs();
    std::vector<int>& offsets = block_offsets_[k];
    offsets.assign(groups.size() * static_cast<size_t>(m), -1);
    for (size_t a = 0; a < groups.size(); ++a) {
      const Group& ga = groups[a];
      if (ga.global < 0) continue;
      for (const Group& gb : groups) {
        if (gb.global < 0) continue;
        for (int c = 0; c < gb.size; ++c) {
          const int col = gb.global + c;
          const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col];
          const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col + 1];
          const int* it = std::lower_bound(begin, end, ga.global);
          assert(it != end && *it == ga.global && *(it + ga.size - 1) == ga.global + ga.size - 1);
          offsets[a * static_cast<size_t>(m) + static_cast<size_t>(gb.local + c)] =
              static_cast<int>(it - pattern_.innerIndexPtr());
        }
      }
    }
  }
  r_local_.resize(model.max_element_dofs());
  J_local_.resize(model.max_element_dofs(), model.max_element_dofs());
}

void Assembler::assemble(const State& state, const JacobianCoefficients& c, Eigen::VectorXd& r,
                         SparseMatrix* J, double constraint_scale) {
  assert(r.size() == model_.dof_count());
  r.setZero();
  if (J) {
    assert(J->nonZeros() == pattern_.nonZeros());
    std::fill(J->valuePtr(), J->valuePtr() + J->nonZeros(), 0.0);
  }
  for (size_t k = 0; k < model_.elements().size(); ++k) {
    const Element& e = *model_.elements()[k];
    const int m = e.local_dofs();
    Eigen::Ref<Eigen::VectorXd> r_e = r_local_.head(m);
    r_e.setZero();
    if (J) {
      Eigen::Ref<Eigen::MatrixXd> J_e = J_local_.topLeftCorner(m, m);
      J_e.setZero();
      e.add(state, r_e, &J_e, c);
    } else {
      e.add(state, r_e, nullptr, c);
    }
    const std::vector<Group>& groups = groups_[k];
    for (size_t a = 0; a < groups.size(); ++a) {
      const Group& ga = groups[a];
      if (ga.global < 0) continue;
      const int* offsets = &block_offsets_[k][a * static_cast<size_t>(m)];
      if (ga.constraint) {  // one row, scaled
        r[ga.global] += constraint_scale * r_local_[ga.local];
        if (!J) continue;
        for (int j = 0; j < m; ++j)
          if (offsets[j] >= 0)
            J->valuePtr()[offsets[j]] += constraint_scale * J_local_(ga.local, j);
        continue;
      }
      r.segment(ga.global, ga.size) += r_local_.segment(ga.local, ga.size);
      if (!J) continue;
      for (int j = 0; j < m; ++j) {
        if (offsets[j] < 0) continue;
        double* values = J->valuePtr() + offsets[j];
        for (int i = 0; i < ga.size; ++i) values[i] += J_local_(ga.local + i, j);
      }
    }
  }
}

}  // namespace colibri
