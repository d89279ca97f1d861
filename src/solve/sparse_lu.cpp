#include "solve/sparse_lu.hpp"

#include <string>

#include <Eigen/SparseLU>

namespace colibri {

struct SparseLU::Impl {
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  Eigen::Index rows = -1;
  Eigen::Index nonzeros = -1;
  std::string message;
};

SparseLU::SparseLU() : impl_(std::make_unique<Impl>()) {}
SparseLU::~SparseLU() = default;

bool SparseLU::factorize(const SparseMatrix& A) {
  if (A.rows() != impl_->rows || A.nonZeros() != impl_->nonzeros) {
    impl_->lu.analyzePattern(A);
    impl_->rows = A.rows();
    impl_->nonzeros = A.nonZeros();
  }
  impl_->lu.factorize(A);
  if (impl_->lu.info() != Eigen::Success) {
    impl_->message = "singular matrix: " + impl_->lu.lastErrorMessage();
    return false;
  }
  impl_->message.clear();
  return true;
}

void SparseLU::solve(Eigen::VectorXd& b) const { b = impl_->lu.solve(b); }

const std::string& SparseLU::message() const { return impl_->message; }

}  // namespace colibri
