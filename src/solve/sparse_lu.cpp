#include "solve/sparse_lu.hpp"

#include <suitesparse/klu.h>

#include <string>

namespace colibri {

// KLU (SuiteSparse, Davis and Palamadai Natarajan 2010): block triangular form + AMD
// ordering analyzed once per pattern; a numeric factorization with partial pivoting the
// first time, then refactorizations on the same pivot sequence while they stay well
// conditioned. Fast on the block-banded matrices of beams and rotors.
struct SparseLU::Impl {
  klu_common common;
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  Eigen::Index rows = -1;
  Eigen::Index nonzeros = -1;
  std::string message;
  Impl() { klu_defaults(&common); }
  ~Impl() {
    if (numeric) klu_free_numeric(&numeric, &common);
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

SparseLU::SparseLU() : impl_(std::make_unique<Impl>()) {}
SparseLU::~SparseLU() = default;
SparseLU::SparseLU(SparseLU&&) noexcept = default;
SparseLU& SparseLU::operator=(SparseLU&&) noexcept = default;

bool SparseLU::factorize(const SparseMatrix& A) {
  Impl& s = *impl_;
  int* Ap = const_cast<int*>(A.outerIndexPtr());
  int* Ai = const_cast<int*>(A.innerIndexPtr());
  double* Ax = const_cast<double*>(A.valuePtr());
  if (A.rows() != s.rows || A.nonZeros() != s.nonzeros || !s.symbolic) {
    if (s.numeric) klu_free_numeric(&s.numeric, &s.common);
    if (s.symbolic) klu_free_symbolic(&s.symbolic, &s.common);
    s.symbolic = klu_analyze(static_cast<int>(A.rows()), Ap, Ai, &s.common);
    if (!s.symbolic) {
      s.message = "sparse LU analysis failed (KLU status " + std::to_string(s.common.status) + ")";
      return false;
    }
    s.rows = A.rows();
    s.nonzeros = A.nonZeros();
  }
  // Same pattern as before: refactor with the previous pivot sequence (no pivot search),
  // unless that loses accuracy (reciprocal condition estimate below 1e-13).
  if (s.numeric) {
    if (klu_refactor(Ap, Ai, Ax, s.symbolic, s.numeric, &s.common) && s.common.status == KLU_OK &&
        klu_rcond(s.symbolic, s.numeric, &s.common) && s.common.rcond > 1e-13) {
      s.message.clear();
      return true;
    }
    klu_free_numeric(&s.numeric, &s.common);
  }
  s.numeric = klu_factor(Ap, Ai, Ax, s.symbolic, &s.common);
  if (!s.numeric || s.common.status != KLU_OK) {
    s.message = s.common.status == KLU_SINGULAR
                    ? "singular matrix (a zero pivot in column " +
                          std::to_string(s.common.singular_col) + ")"
                    : "sparse LU failed (KLU status " + std::to_string(s.common.status) + ")";
    if (s.numeric) klu_free_numeric(&s.numeric, &s.common);
    return false;
  }
  s.message.clear();
  return true;
}

void SparseLU::solve(Eigen::VectorXd& b) const {
  Impl& s = *impl_;
  klu_solve(s.symbolic, s.numeric, static_cast<int>(s.rows), 1, b.data(), &s.common);
}

void SparseLU::solve(Eigen::MatrixXd& B) const {
  Impl& s = *impl_;
  if (B.cols() == 0) return;
  klu_solve(s.symbolic, s.numeric, static_cast<int>(s.rows), static_cast<int>(B.cols()), B.data(),
            &s.common);
}

double SparseLU::rcond() const {
  Impl& s = *impl_;
  if (!s.numeric || !klu_rcond(s.symbolic, s.numeric, &s.common)) return 0.0;
  return s.common.rcond;
}

const std::string& SparseLU::message() const { return impl_->message; }

}  // namespace colibri
