#include "analysis/spurious_damping.hpp"

#include <cmath>
#include <complex>

#include "math/rotation.hpp"

namespace colibri {

void element_spurious_stiffness(const Element& e, const State& state, Eigen::MatrixXd& A) {
  const int m = e.local_dofs();
  Eigen::VectorXd r = Eigen::VectorXd::Zero(m);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, m);
  Eigen::Ref<Eigen::MatrixXd> J_ref(J);
  e.add(state, r, &J_ref, JacobianCoefficients{1.0, 0.0, 0.0});
  A = 0.5 * (J - J.transpose());
  for (int a = 0; a < e.node_count(); ++a)
    A.block<3, 3>(6 * a + 3, 6 * a + 3) += 0.5 * skew(r.segment<3>(6 * a + 3));
}

SparseMatrix spurious_stiffness(const Model& model, const State& state) {
  std::vector<Eigen::Triplet<double, int>> t;
  Eigen::MatrixXd A;
  std::vector<int> global;
  for (const std::unique_ptr<Element>& element : model.elements()) {
    const Element& e = *element;
    if (!e.approximates_potential()) continue;
    element_spurious_stiffness(e, state, A);
    // Local dof -> global dof (-1: a clamped node).
    global.assign(static_cast<size_t>(e.local_dofs()), -1);
    for (int a = 0; a < e.node_count(); ++a) {
      const int k = model.first_dof(e.node(a));
      if (k >= 0)
        for (int d = 0; d < 6; ++d) global[static_cast<size_t>(6 * a + d)] = k + d;
    }
    for (int a = 0; a < e.scalar_count(); ++a)
      global[static_cast<size_t>(6 * e.node_count() + a)] = model.scalar_dof(e.scalar(a));
    for (Eigen::Index i = 0; i < A.rows(); ++i)
      for (Eigen::Index j = 0; j < A.cols(); ++j) {
        const int gi = global[static_cast<size_t>(i)], gj = global[static_cast<size_t>(j)];
        if (gi >= 0 && gj >= 0 && A(i, j) != 0.0) t.emplace_back(gi, gj, A(i, j));
      }
  }
  SparseMatrix K(model.dof_count(), model.dof_count());
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

void spurious_real_parts(const LinearizedSystem& sys, std::vector<EigenPair>& pairs) {
  for (EigenPair& p : pairs) p.spurious_real = 0.0;
  if (sys.K_spurious.nonZeros() == 0) return;
  using ComplexSparse = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;
  const ComplexSparse M = sys.M.cast<std::complex<double>>();
  const ComplexSparse G = sys.G.cast<std::complex<double>>();
  const ComplexSparse K = sys.K_spurious.cast<std::complex<double>>();
  for (EigenPair& p : pairs) {
    if (p.s.imag() == 0.0) continue;  // a real root: a real vector, and an empty identity
    const Eigen::VectorXcd& x = p.q;
    const std::complex<double> m = x.dot(M * x), b = x.dot(G * x);  // x.dot(y) = x^H y
    const double slope = (2.0 * p.s * m + b).imag();                // Im x^H P'(s) x
    const double size = 2.0 * std::abs(p.s) * std::abs(m) + std::abs(b);
    const double work = x.dot(K * x).imag();  // Im x^H K_sp x
    if (!(size > 0.0)) continue;
    // Below kSlopeFloor of its size the slope is a coalescence's, not a neutral mode's.
    const double floor = kSlopeFloor * size;
    p.spurious_real = -work / (slope >= 0.0 ? std::max(slope, floor) : std::min(slope, -floor));
  }
}

}  // namespace colibri
