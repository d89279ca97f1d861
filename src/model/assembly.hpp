// Sparse assembly with the pattern built once and filled in place (STYLE.md).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "model/model.hpp"

namespace colibri {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class Assembler {
 public:
  explicit Assembler(const Model& model);

  const Model& model() const { return model_; }

  // A matrix with the model's pattern (all blocks any element touches), values zero.
  const SparseMatrix& pattern() const { return pattern_; }

  // r = sum of element residuals; if J is not null it must have the pattern() structure
  // and is overwritten with the scaled Jacobian. The constraint rows (multiplier dofs of
  // the dof map) of r and J are multiplied by constraint_scale: the time integrator passes
  // 1 / (h^2 beta') so that its iteration matrix stays well conditioned as the step shrinks
  // (structure/joint.hpp). Allocates nothing.
  void assemble(const State& state, const JacobianCoefficients& c, Eigen::VectorXd& r,
                SparseMatrix* J, double constraint_scale = 1.0);

 private:
  const Model& model_;
  SparseMatrix pattern_;
  // An element's unknowns grouped as they lie in the global vector: a node (6 consecutive
  // dofs) or a scalar (1 dof). global < 0: a clamped node. constraint: a multiplier's row.
  struct Group {
    int global, size, local;
    bool constraint;
  };
  std::vector<std::vector<Group>> groups_;
  // Per element, per (row group a, local column j) the value index of group a's first row
  // in the global column of j, or -1 when either is clamped.
  std::vector<std::vector<int>> block_offsets_;
  Eigen::VectorXd r_local_;
  Eigen::MatrixXd J_local_;
};

}  // namespace colibri
