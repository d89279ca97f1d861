#include "structure/section_law.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "spec/input_error.hpp"

namespace colibri {

namespace {

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// Strains at the section point d from the strains at the reference line: [[I, -skew(d)], [0, I]].
Mat6 offset_transform(double d_lag, double d_flap) {
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(0, 3) = -skew(Vec3(0.0, d_lag, d_flap));
  return t;
}

}  // namespace

Mat6 stiffness_from_engineering(double EA, double GA_lag, double GA_flap, double GJ, double EI_flap,
                                double EI_lag, double ea_lag, double ea_flap, double sc_lag,
                                double sc_flap) {
  Vec6 at_elastic_axis;
  at_elastic_axis << EA, 0.0, 0.0, 0.0, EI_flap, EI_lag;
  Vec6 at_shear_centre;
  at_shear_centre << 0.0, GA_lag, GA_flap, GJ, 0.0, 0.0;
  const Mat6 t_e = offset_transform(ea_lag, ea_flap);
  const Mat6 t_s = offset_transform(sc_lag, sc_flap);
  Mat6 d;
  d.noalias() = t_e.transpose() * at_elastic_axis.asDiagonal() * t_e;
  d.noalias() += t_s.transpose() * at_shear_centre.asDiagonal() * t_s;
  return d;
}

void check_section_stiffness(const Mat6& D, const std::string& where, const std::string& key) {
  if (!D.allFinite()) {
    throw InputError(where, key,
                     "the 6x6 section stiffness has a NaN or infinite entry; "
                     "expected finite numbers [N, N m, N m^2]");
  }
  const double scale = D.cwiseAbs().maxCoeff();
  const double asymmetry = (D - D.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    Eigen::Index i = 0;
    Eigen::Index j = 0;
    (D - D.transpose()).cwiseAbs().maxCoeff(&i, &j);
    std::ostringstream msg;
    msg.precision(12);
    msg << "the 6x6 section stiffness is not symmetric: D(" << i + 1 << "," << j + 1
        << ") = " << D(i, j) << " but D(" << j + 1 << "," << i + 1 << ") = " << D(j, i)
        << " (max|D - D^T| = " << asymmetry
        << "); expected max|D - D^T| <= 1e-12 max|D| = " << 1e-12 * scale;
    throw InputError(where, key, msg.str());
  }
  const Eigen::LLT<Mat6> llt(D);
  if (scale == 0.0 || llt.info() != Eigen::Success) {
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(D, Eigen::EigenvaluesOnly);
    std::ostringstream msg;
    msg.precision(6);
    msg << "the 6x6 section stiffness is not positive definite: its smallest eigenvalue is "
        << eig.eigenvalues()(0) << " (largest " << eig.eigenvalues()(5)
        << "); expected all eigenvalues > 0 (Cholesky factorization failed)";
    throw InputError(where, key, msg.str());
  }
}

void check_section_damping(const Mat6& Dv, const std::string& where, const std::string& key) {
  if (!Dv.allFinite()) {
    throw InputError(where, key,
                     "the 6x6 section damping has a NaN or infinite entry; "
                     "expected finite numbers [N s, N m s, N m^2 s]");
  }
  const double scale = Dv.cwiseAbs().maxCoeff();
  const double asymmetry = (Dv - Dv.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    Eigen::Index i = 0;
    Eigen::Index j = 0;
    (Dv - Dv.transpose()).cwiseAbs().maxCoeff(&i, &j);
    std::ostringstream msg;
    msg.precision(12);
    msg << "the 6x6 section damping is not symmetric: D_v(" << i + 1 << "," << j + 1
        << ") = " << Dv(i, j) << " but D_v(" << j + 1 << "," << i + 1 << ") = " << Dv(j, i)
        << " (max|D_v - D_v^T| = " << asymmetry
        << "); expected max|D_v - D_v^T| <= 1e-12 max|D_v| = " << 1e-12 * scale;
    throw InputError(where, key, msg.str());
  }
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(Dv, Eigen::EigenvaluesOnly);
  if (eig.eigenvalues()(0) < -1e-12 * scale) {
    std::ostringstream msg;
    msg.precision(6);
    msg << "the 6x6 section damping is not positive semi-definite: its smallest eigenvalue is "
        << eig.eigenvalues()(0) << " (largest " << eig.eigenvalues()(5)
        << "); expected all eigenvalues >= 0 (a negative one feeds energy into the blade)";
    throw InputError(where, key, msg.str());
  }
}

}  // namespace colibri
