#include "model/assembly.hpp"

#include <algorithm>
#include <cassert>

namespace colibri {

Assembler::Assembler(const Model& model) : model_(model) {
  const int n = model.dof_count();
  std::vector<Eigen::Triplet<double, int>> triplets;
  for (const auto& e : model.elements()) {
    for (int a = 0; a < e->node_count(); ++a) {
      const int ra = model.first_dof(e->node(a));
      if (ra < 0) continue;
      for (int b = 0; b < e->node_count(); ++b) {
        const int cb = model.first_dof(e->node(b));
        if (cb < 0) continue;
        for (int i = 0; i < 6; ++i)
          for (int j = 0; j < 6; ++j) triplets.emplace_back(ra + i, cb + j, 0.0);
      }
    }
  }
  pattern_.resize(n, n);
  pattern_.setFromTriplets(triplets.begin(), triplets.end());
  pattern_.makeCompressed();

  block_offsets_.resize(model.elements().size());
  for (size_t k = 0; k < model.elements().size(); ++k) {
    const Element& e = *model.elements()[k];
    const int nn = e.node_count();
    std::vector<int>& offsets = block_offsets_[k];
    offsets.assign(static_cast<size_t>(nn * nn * 6), -1);
    for (int a = 0; a < nn; ++a) {
      const int ra = model.first_dof(e.node(a));
      if (ra < 0) continue;
      for (int b = 0; b < nn; ++b) {
        const int cb = model.first_dof(e.node(b));
        if (cb < 0) continue;
        for (int c = 0; c < 6; ++c) {
          const int col = cb + c;
          const int* begin = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col];
          const int* end = pattern_.innerIndexPtr() + pattern_.outerIndexPtr()[col + 1];
          const int* it = std::lower_bound(begin, end, ra);
          assert(it != end && *it == ra && *(it + 5) == ra + 5);
          offsets[static_cast<size_t>((a * nn + b) * 6 + c)] =
              static_cast<int>(it - pattern_.innerIndexPtr());
        }
      }
    }
  }
  r_local_.resize(model.max_element_dofs());
  J_local_.resize(model.max_element_dofs(), model.max_element_dofs());
}

void Assembler::assemble(const State& state, const JacobianCoefficients& c, Eigen::VectorXd& r,
                         SparseMatrix* J) {
  assert(r.size() == model_.dof_count());
  r.setZero();
  if (J) {
    assert(J->nonZeros() == pattern_.nonZeros());
    std::fill(J->valuePtr(), J->valuePtr() + J->nonZeros(), 0.0);
  }
  for (size_t k = 0; k < model_.elements().size(); ++k) {
    const Element& e = *model_.elements()[k];
    const int nn = e.node_count();
    const int m = 6 * nn;
    Eigen::Ref<Eigen::VectorXd> r_e = r_local_.head(m);
    r_e.setZero();
    if (J) {
      Eigen::Ref<Eigen::MatrixXd> J_e = J_local_.topLeftCorner(m, m);
      J_e.setZero();
      e.add(state, r_e, &J_e, c);
    } else {
      e.add(state, r_e, nullptr, c);
    }
    for (int a = 0; a < nn; ++a) {
      const int ra = model_.first_dof(e.node(a));
      if (ra < 0) continue;
      r.segment<6>(ra) += r_local_.segment<6>(6 * a);
      if (!J) continue;
      for (int b = 0; b < nn; ++b) {
        const int* offsets = &block_offsets_[k][static_cast<size_t>((a * nn + b) * 6)];
        if (offsets[0] < 0) continue;
        for (int cc = 0; cc < 6; ++cc) {
          double* values = J->valuePtr() + offsets[cc];
          for (int i = 0; i < 6; ++i) values[i] += J_local_(6 * a + i, 6 * b + cc);
        }
      }
    }
  }
}

}  // namespace colibri
