#include "math/rotation.hpp"

#include <cmath>

namespace colibri {

namespace {

// Coefficients of exp: R = I + a [psi x] + b [psi x]^2, a = sin t / t, b = (1 - cos t) / t^2.
// Of T: T = I + b [psi x] + c [psi x]^2, c = (t - sin t) / t^3.
// db/dt / t and dc/dt / t for the derivative of T. Series below t = 1e-2 (error < 1e-16).
struct Coefficients {
  double a, b, c, db_t, dc_t;
};

Coefficients coefficients(double t) {
  Coefficients k;
  const double t2 = t * t;
  if (t < 1e-2) {
    k.a = 1.0 - t2 / 6.0 * (1.0 - t2 / 20.0);
    k.b = 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0);
    k.c = 1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0);
    k.db_t = -1.0 / 12.0 + t2 / 180.0 * (1.0 - 3.0 * t2 / 112.0);
    k.dc_t = -1.0 / 60.0 + t2 / 1260.0 * (1.0 - t2 / 48.0);
  } else {
    const double s = std::sin(t), co = std::cos(t);
    k.a = s / t;
    k.b = (1.0 - co) / t2;
    k.c = (t - s) / (t2 * t);
    // b' = (t sin t - 2 (1 - cos t)) / t^3 ; c' = (-2 t - t cos t + 3 sin t) / t^4
    k.db_t = (t * s - 2.0 * (1.0 - co)) / (t2 * t2);
    k.dc_t = (3.0 * s - t * co - 2.0 * t) / (t2 * t2 * t);
  }
  return k;
}

}  // namespace

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

Mat3 exp_so3(const Vec3& psi) {
  const Coefficients k = coefficients(psi.norm());
  const Mat3 S = skew(psi);
  Mat3 R = Mat3::Identity();
  R.noalias() += k.a * S;
  R.noalias() += k.b * S * S;
  return R;
}

Vec3 log_so3(const Mat3& R) {
  const double cos_t = std::max(-1.0, std::min(1.0, 0.5 * (R.trace() - 1.0)));
  const Vec3 axial(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // 2 sin t n
  const double sin_t = 0.5 * axial.norm();
  const double t = std::atan2(sin_t, cos_t);
  if (t < 1e-2) {
    // t / sin t = 1 + t^2/6 + 7 t^4/360
    const double t2 = t * t;
    return 0.5 * (1.0 + t2 / 6.0 + 7.0 * t2 * t2 / 360.0) * axial;
  }
  if (t < 3.1) return 0.5 * t / sin_t * axial;
  // Near pi: axis from the symmetric part, B = (R + R^T)/2 - cos t I = (1 - cos t) n n^T.
  const Mat3 B = 0.5 * (R + R.transpose()) - cos_t * Mat3::Identity();
  int j = 0;
  B.diagonal().maxCoeff(&j);
  Vec3 n = B.col(j) / std::sqrt(B(j, j) * (1.0 - cos_t));
  n.normalize();
  if (n.dot(axial) < 0.0) n = -n;
  return t * n;
}

Mat3 tangent_so3(const Vec3& psi) {
  const Coefficients k = coefficients(psi.norm());
  const Mat3 S = skew(psi);
  Mat3 T = Mat3::Identity();
  T.noalias() += k.b * S;
  T.noalias() += k.c * S * S;
  return T;
}

Mat3 tangent_inverse_so3(const Vec3& psi) {
  // T^-1 = I - 1/2 [psi x] + d [psi x]^2, d = (1 - (t/2) cot(t/2)) / t^2 (series below 1e-2).
  const double t = psi.norm();
  double d;
  if (t < 1e-2) {
    const double t2 = t * t;
    d = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  } else {
    d = (1.0 - 0.5 * t / std::tan(0.5 * t)) / (t * t);
  }
  const Mat3 S = skew(psi);
  Mat3 Ti = Mat3::Identity();
  Ti.noalias() -= 0.5 * S;
  Ti.noalias() += d * S * S;
  return Ti;
}

Mat3 tangent_derivative_so3(const Vec3& psi, const Vec3& a) {
  // T a = a + b psi x a + c psi x (psi x a); d(t)/d(psi) = psi^T / t.
  const Coefficients k = coefficients(psi.norm());
  const Vec3 pa = psi.cross(a);
  const Vec3 ppa = psi.cross(pa);
  Mat3 D;
  D.noalias() = k.db_t * pa * psi.transpose();
  D.noalias() -= k.b * skew(a);
  D.noalias() += k.dc_t * ppa * psi.transpose();
  D.noalias() -= k.c * (skew(pa) + skew(psi) * skew(a));
  return D;
}

}  // namespace colibri
