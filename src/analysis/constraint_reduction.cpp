#include "analysis/constraint_reduction.hpp"

#include <Eigen/SVD>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace colibri {

namespace {

using Row = std::map<int, double>;  // reduced column -> coefficient

}  // namespace

bool has_constraints(const Model& model) { return !model.dof_map().constraints().empty(); }

SparseMatrix constraint_null_space(const Model& model, const LinearizedSystem& sys) {
  const int n = model.dof_count();
  const DofMap& dofs = model.dof_map();
  const std::vector<ConstraintBlock>& joints = dofs.constraints();
  auto label = [&](const ConstraintBlock& j) -> const std::string& {
    return model.elements()[static_cast<size_t>(j.element)]->label();
  };
  std::vector<int> parent_joint(model.nodes().size(), -1);  // joint whose child a node is
  for (size_t jj = 0; jj < joints.size(); ++jj) {
    const ConstraintBlock& j = joints[jj];
    if (j.child < 0 || model.first_dof(j.child) < 0)
      throw std::runtime_error("constraint elimination: joint " + label(j) +
                               " has a clamped child node");
    const size_t b = static_cast<size_t>(j.child);
    if (parent_joint[b] >= 0)
      throw std::runtime_error("constraint elimination: node " + model.nodes()[b].label +
                               " is the child of two joints (" +
                               label(joints[static_cast<size_t>(parent_joint[b])]) + ", " +
                               label(j) + ")");
    parent_joint[b] = static_cast<int>(jj);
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
    if (!dofs.constraint_row(d)) rows[static_cast<size_t>(d)][columns++] = 1.0;
  }

  // Children in dependency order (a joint waits until its parent node is expressed).
  std::vector<bool> reduced(joints.size(), false);
  for (size_t pass = 0, left = joints.size(); left > 0; ++pass) {
    if (pass > joints.size())
      throw std::runtime_error("constraint elimination: the joints form a loop");
    for (size_t jj = 0; jj < joints.size(); ++jj) {
      if (reduced[jj]) continue;
      const ConstraintBlock& j = joints[jj];
      const int ka = j.parent >= 0 ? model.first_dof(j.parent) : -1, kb = model.first_dof(j.child);
      if (ka >= 0 && !done[static_cast<size_t>(ka)]) continue;
      const int m = static_cast<int>(j.rows.size());
      Eigen::MatrixXd GA = Eigen::MatrixXd::Zero(m, 6), GB(m, 6);
      for (int r = 0; r < m; ++r) {
        const int row = j.rows[static_cast<size_t>(r)];
        for (int d = 0; d < 6; ++d) {
          if (ka >= 0) GA(r, d) = sys.K.coeff(row, ka + d);
          GB(r, d) = sys.K.coeff(row, kb + d);
        }
      }
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(GB, Eigen::ComputeFullU | Eigen::ComputeFullV);
      if (svd.rank() < m)
        throw std::runtime_error("constraint elimination: joint " + label(j) +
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
  r.K_spurious = Nt * sys.K_spurious * N;
  return r;
}

}  // namespace colibri
