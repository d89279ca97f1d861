#include "analysis/zero_roots.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "solve/sparse_lu.hpp"

namespace colibri {

namespace {

constexpr double kCluster = 1e-5;      // |s| / w_ref below which a root is near zero
constexpr double kRank = 1e-8;         // singular value / largest: in the cluster's subspace
constexpr double kConsistent = 1e3;    // multiples of eps max|K_ii| allowed between K forms
constexpr double kSigma = 1e-2;        // inverse-iteration shift / smallest elastic root

// Global dofs of an element's local dofs (-1: clamped).
std::vector<int> element_dofs(const Model& model, const Element& e) {
  std::vector<int> dofs;
  for (int i = 0; i < e.node_count(); ++i) {
    const int first = model.first_dof(e.node(i));
    for (int j = 0; j < 6; ++j) dofs.push_back(first < 0 ? -1 : first + j);
  }
  for (int i = 0; i < e.scalar_count(); ++i) dofs.push_back(model.scalar_dof(e.scalar(i)));
  return dofs;
}

// An orthonormal basis of the columns of X (those above kRank of the largest).
Eigen::MatrixXd orthonormal_basis(const Eigen::MatrixXd& X) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(X, Eigen::ComputeThinU);
  const Eigen::VectorXd& sv = svd.singularValues();
  Eigen::Index rank = 0;
  while (rank < sv.size() && sv[rank] > kRank * sv[0]) ++rank;
  return svd.matrixU().leftCols(rank);
}

}  // namespace

ZeroRootRefinement refine_zero_roots(const Model& model, const State& state,
                                     const LinearizedSystem& sys, std::vector<EigenPair>& pairs) {
  ZeroRootRefinement out;
  const Eigen::Index n = sys.K.rows();
  double kmax = 0.0, mmax = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    kmax = std::max(kmax, std::abs(sys.K.coeff(i, i)));
    mmax = std::max(mmax, std::abs(sys.M.coeff(i, i)));
  }
  if (kmax == 0.0 || mmax == 0.0) return out;
  const double w_ref = std::sqrt(kmax / mmax);
  size_t c = 0;
  while (c < pairs.size() && std::abs(pairs[c].s) < kCluster * w_ref) ++c;
  out.cluster = static_cast<int>(c);
  if (c == 0) return out;

  // The cluster's subspace: real and imaginary parts of its vectors, orthonormalized.
  Eigen::MatrixXd X(n, 2 * static_cast<Eigen::Index>(c));
  for (size_t j = 0; j < c; ++j) {
    X.col(2 * static_cast<Eigen::Index>(j)) = pairs[j].q.real();
    X.col(2 * static_cast<Eigen::Index>(j) + 1) = pairs[j].q.imag();
  }
  Eigen::MatrixXd U = orthonormal_basis(X);
  const Eigen::Index rank = U.cols();
  out.rank = static_cast<int>(rank);

  // Every element's stiffness in factored form, or no refinement.
  struct Factor {
    Eigen::MatrixXd P, Q;
  };
  std::vector<Factor> factors;
  for (const auto& element : model.elements()) {
    const int rows = element->stiffness_factor_rows();
    factors.push_back({Eigen::MatrixXd(rows, element->local_dofs()),
                       Eigen::MatrixXd(rows, element->local_dofs())});
    if (!element->stiffness_factor(state, factors.back().P, factors.back().Q)) return out;
  }

  // Undamped cluster only (the Ritz step below is for M s^2 + K).
  {
    const Eigen::MatrixXd Mc = U.transpose() * (sys.M * U);
    const Eigen::MatrixXd Gc = U.transpose() * (sys.G * U);
    if (Gc.cwiseAbs().maxCoeff() > 1e-10 * w_ref * Mc.cwiseAbs().maxCoeff()) return out;
  }

  // The solver's vectors carry its tolerance (elastic content of 1e-8 shows as a rigid
  // root of 1e-8 of the elastic ones): two steps of inverse iteration with K + sigma M,
  // sigma well below the elastic roots and well above the rounding of K, remove it.
  const double next = c < pairs.size() ? std::abs(pairs[c].s) : kCluster * w_ref;
  const double sigma = kSigma * kSigma * next * next;
  SparseMatrix A = sys.K + sigma * sys.M;
  SparseLU lu;
  if (!lu.factorize(A)) return out;
  for (int step = 0; step < 2; ++step) {
    Eigen::MatrixXd Y = sys.M * U;
    for (Eigen::Index j = 0; j < rank; ++j) {
      Eigen::VectorXd y = Y.col(j);
      lu.solve(y);
      Y.col(j) = y;
    }
    U = orthonormal_basis(Y);
    if (U.cols() != rank) return out;
  }
  // K_c = (P U)^T (Q U), element by element.
  Eigen::MatrixXd Kc = Eigen::MatrixXd::Zero(rank, rank);
  for (size_t k = 0; k < factors.size(); ++k) {
    const Element& element = *model.elements()[k];
    if (factors[k].P.rows() == 0) continue;
    const std::vector<int> dofs = element_dofs(model, element);
    Eigen::MatrixXd Ue = Eigen::MatrixXd::Zero(element.local_dofs(), rank);
    for (size_t i = 0; i < dofs.size(); ++i)
      if (dofs[i] >= 0) Ue.row(static_cast<Eigen::Index>(i)) = U.row(dofs[i]);
    Kc.noalias() += (factors[k].P * Ue).transpose() * (factors[k].Q * Ue);
  }
  const Eigen::MatrixXd Ka = U.transpose() * (sys.K * U);
  out.mismatch = (Ka - Kc).cwiseAbs().maxCoeff() / kmax;
  if (out.mismatch > kConsistent * std::numeric_limits<double>::epsilon()) return out;

  // K_c y = lambda M_c y, s = sqrt(-lambda): with M_c = L L^T, the standard problem of
  // L^-1 K_c L^-T (K_c need not be symmetric: the finite-volume beam's is not).
  const Eigen::MatrixXd Mc = U.transpose() * (sys.M * U);
  const Eigen::LLT<Eigen::MatrixXd> llt(Mc);
  if (llt.info() != Eigen::Success) return out;
  const Eigen::MatrixXd Linv = llt.matrixL().solve(Eigen::MatrixXd::Identity(rank, rank));
  const Eigen::EigenSolver<Eigen::MatrixXd> ritz(Linv * Kc * Linv.transpose());
  if (ritz.info() != Eigen::Success) return out;
  const Eigen::MatrixXcd Y = Linv.transpose().cast<std::complex<double>>() * ritz.eigenvectors();
  std::vector<EigenPair> refined(static_cast<size_t>(rank));
  for (Eigen::Index j = 0; j < rank; ++j) {
    EigenPair& p = refined[static_cast<size_t>(j)];
    p.s = std::sqrt(-ritz.eigenvalues()[j]);
    if (p.s.imag() < 0.0) p.s = -p.s;  // the upper half plane, as eigen_pairs
    p.q = U.cast<std::complex<double>>() * Y.col(j);
  }
  std::sort(refined.begin(), refined.end(),
            [](const EigenPair& a, const EigenPair& b) { return std::abs(a.s) < std::abs(b.s); });
  // The members of a split defective pair span a little of the elastic modes too (their
  // vectors differ by it): a Ritz value that comes out of the cluster is one of those
  // elastic modes, which the solver has found already. Only the cluster's own are kept.
  while (!refined.empty() && std::abs(refined.back().s) >= kCluster * w_ref) refined.pop_back();
  out.rank = static_cast<int>(refined.size());
  pairs.erase(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(c));
  pairs.insert(pairs.begin(), refined.begin(), refined.end());
  out.applied = true;
  return out;
}

}  // namespace colibri
