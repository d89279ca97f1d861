#include "analysis/constraint_reduction.hpp"

#include <Eigen/SVD>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "structure/joint.hpp"

namespace colibri {

namespace {

using Row = std::map<int, double>;  // reduced column -> coefficient

const Joint* as_joint(const Element& e) { return dynamic_cast<const Joint*>(&e); }

}  // namespace

bool has_constraints(const Model& model) {
  for (const auto& e : model.elements())
    if (as_joint(*e)) return true;
  return false;
}

SparseMatrix constraint_null_space(const Model& model, const LinearizedSystem& sys) {
  const int n = model.dof_count();
  std::vector<const Joint*> joints;
  std::vector<int> parent_joint(model.nodes().size(), -1);  // joint whose child a node is
  std::vector<bool> multiplier(static_cast<size_t>(n), false);
  for (const auto& e : model.elements()) {
    const Joint* j = as_joint(*e);
    if (!j) continue;
    const size_t b = static_cast<size_t>(j->node(1));
    if (parent_joint[b] >= 0)
      throw std::runtime_error("constraint elimination: node " + model.nodes()[b].label +
                               " is the child of two joints (" +
                               joints[static_cast<size_t>(parent_joint[b])]->label() + ", " +
                               j->label() + ")");
    if (model.first_dof(j->node(1)) < 0)
      throw std::runtime_error("constraint elimination: joint " + j->label() +
                               " has a clamped child node");
    parent_joint[b] = static_cast<int>(joints.size());
    joints.push_back(j);
    for (int i = 0; i < j->scalar_count(); ++i)
      multiplier[static_cast<size_t>(model.scalar_dof(j->scalar(i)))] = true;
  }

  // Reduced columns: nodes that are no joint's child, then scalars that are no multiplier.
  std::vector<Row> rows(static_cast<size_t>(n));
  std::vector<bool> done(static_cast<size_t>(n), false);
  int columns = 0;
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0 || parent_joint[i] >= 0) continue;
    for (int d = 0; d < 6; ++d) {
      rows[static_cast<size_t>(k + d)][columns++] = 1.0;
      done[static_cast<size_t>(k + d)] = true;
    }
  }
  for (int d = model.node_dof_count(); d < n; ++d) {
    done[static_cast<size_t>(d)] = true;
    if (!multiplier[static_cast<size_t>(d)]) rows[static_cast<size_t>(d)][columns++] = 1.0;
  }

  // Children in dependency order (a joint waits until its parent node is expressed).
  std::vector<bool> reduced(joints.size(), false);
  for (size_t pass = 0, left = joints.size(); left > 0; ++pass) {
    if (pass > joints.size())
      throw std::runtime_error("constraint elimination: the joints form a loop");
    for (size_t jj = 0; jj < joints.size(); ++jj) {
      if (reduced[jj]) continue;
      const Joint& j = *joints[jj];
      const int ka = model.first_dof(j.node(0)), kb = model.first_dof(j.node(1));
      if (ka >= 0 && !done[static_cast<size_t>(ka)]) continue;
      const int m = j.scalar_count();
      Eigen::MatrixXd GA = Eigen::MatrixXd::Zero(m, 6), GB(m, 6);
      for (int r = 0; r < m; ++r) {
        const int row = model.scalar_dof(j.scalar(r));
        for (int d = 0; d < 6; ++d) {
          if (ka >= 0) GA(r, d) = sys.K.coeff(row, ka + d);
          GB(r, d) = sys.K.coeff(row, kb + d);
        }
      }
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(GB, Eigen::ComputeFullU | Eigen::ComputeFullV);
      if (svd.rank() < m)
        throw std::runtime_error("constraint elimination: joint " + j.label() +
                                 " has dependent constraint rows at this state");
      // dq_B = -G_B^+ G_A dq_A + Z theta.
      const Eigen::MatrixXd T = -svd.solve(GA);  // 6 x 6
      const Eigen::MatrixXd Z = svd.matrixV().rightCols(6 - m);
      for (int d = 0; d < 6; ++d) {
        Row& row = rows[static_cast<size_t>(kb + d)];
        if (ka >= 0)
          for (int e = 0; e < 6; ++e)
            if (T(d, e) != 0.0)
              for (const auto& [col, value] : rows[static_cast<size_t>(ka + e)])
                row[col] += T(d, e) * value;
        for (int z = 0; z < 6 - m; ++z) row[columns + z] = Z(d, z);
        done[static_cast<size_t>(kb + d)] = true;
      }
      columns += 6 - m;
      reduced[jj] = true;
      --left;
    }
  }
  std::vector<Eigen::Triplet<double, int>> t;
  for (int i = 0; i < n; ++i)
    for (const auto& [col, value] : rows[static_cast<size_t>(i)]) t.emplace_back(i, col, value);
  SparseMatrix N(n, columns);
  N.setFromTriplets(t.begin(), t.end());
  return N;
}

LinearizedSystem reduce(const LinearizedSystem& sys, const SparseMatrix& N) {
  LinearizedSystem r;
  const SparseMatrix Nt = N.transpose();
  r.M = Nt * sys.M * N;
  r.G = Nt * sys.G * N;
  r.K = Nt * sys.K * N;
  return r;
}

}  // namespace colibri
