// Sparse LU (SuiteSparse KLU) behind a small interface,
// so the heavy template instantiation lives in one translation unit (deps.md, section 7).
// The symbolic analysis is done once per pattern and reused by every factorization.
#pragma once

#include <memory>

#include "model/assembly.hpp"

namespace colibri {

class SparseLU {
 public:
  SparseLU();
  ~SparseLU();
  SparseLU(SparseLU&&) noexcept;
  SparseLU& operator=(SparseLU&&) noexcept;
  // Numeric factorization; the first call (or a pattern change) also analyzes the pattern.
  // Returns false when the matrix is singular (the message says where).
  bool factorize(const SparseMatrix& A);
  // Solves A x = b in place, with the last factorization.
  void solve(Eigen::VectorXd& b) const;
  // Solves A X = B in place for every column of B (one pass through the factors).
  void solve(Eigen::MatrixXd& B) const;
  const std::string& message() const;
  // KLU's cheap reciprocal condition estimate of the last factorization (min/max |U_ii|).
  double rcond() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colibri
