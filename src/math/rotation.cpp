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

// (db/dt / t)' / t and (dc/dt / t)' / t, the coefficients of the second derivative of T:
// with T = I + b [psi x] + c [psi x]^2, b = sum_k (-1)^k t^2k / (2k + 2)!,
// c = sum_k (-1)^k t^2k / (2k + 3)!, each is sum_{k >= 2} (-1)^k 2k (2k - 2) t^(2k - 4) / n!
// with n = 2k + 2 (b) and 2k + 3 (c). Series below t = 1 (error < 1e-18; the closed forms
// lose eps / t^6 to cancellation), closed forms above.
struct SecondCoefficients {
  double ddb_t, ddc_t;
};

SecondCoefficients second_coefficients(double t) {
  SecondCoefficients k{0.0, 0.0};
  if (t < 1.0) {
    const double t2 = t * t;
    double power = 1.0, fb = 720.0, fc = 5040.0;  // t^(2k-4), (2k+2)!, (2k+3)! at k = 2
    for (int j = 2; j < 11; ++j) {
      const double sign = (j % 2 == 0) ? 1.0 : -1.0;
      const double num = sign * 2.0 * j * (2.0 * j - 2.0) * power;
      k.ddb_t += num / fb;
      k.ddc_t += num / fc;
      power *= t2;
      fb *= (2.0 * j + 3.0) * (2.0 * j + 4.0);
      fc *= (2.0 * j + 4.0) * (2.0 * j + 5.0);
    }
    return k;
  }
  const double s = std::sin(t), co = std::cos(t);
  const double t2 = t * t, t4 = t2 * t2;
  // b1 = b'/t = sin t / t^3 - 2 (1 - cos t) / t^4, b1' = cos t / t^3 - 5 sin t / t^4
  // + 8 (1 - cos t) / t^5; c1 = c'/t = (1 - cos t) / t^4 - 3 (t - sin t) / t^5,
  // c1' = sin t / t^4 - 7 (1 - cos t) / t^5 + 15 (t - sin t) / t^6.
  k.ddb_t = (co - 5.0 * s / t + 8.0 * (1.0 - co) / t2) / t4;
  k.ddc_t = (s / t - 7.0 * (1.0 - co) / t2 + 15.0 * (t - s) / (t2 * t)) / t4;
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

Mat3 tangent_directional_so3(const Vec3& psi, const Vec3& c) {
  // d/de T(psi + e c) = db_t (psi.c) [psi x] + b [c x] + dc_t (psi.c) [psi x]^2
  //                   + c ([c x][psi x] + [psi x][c x]).
  const Coefficients k = coefficients(psi.norm());
  const double pc = psi.dot(c);
  const Mat3 S = skew(psi), C = skew(c);
  Mat3 D;
  D.noalias() = (k.db_t * pc) * S;
  D.noalias() += k.b * C;
  D.noalias() += (k.dc_t * pc) * S * S;
  D.noalias() += k.c * (C * S + S * C);
  return D;
}

Mat3 tangent_second_derivative_so3(const Vec3& psi, const Vec3& a, const Vec3& c) {
  // h(psi) = D_psi[T a] c = b1 (psi.c) psi x a + b c x a + c1 (psi.c) psi x (psi x a)
  //        + c_ (c x (psi x a) + psi x (c x a)),   b1 = db/dt / t, c1 = dc/dt / t,
  // and d(b1)/d(psi) = ddb_t psi^T (the same for c1), so dh/dpsi is, term by term:
  const Coefficients k = coefficients(psi.norm());
  const SecondCoefficients k2 = second_coefficients(psi.norm());
  const double pc = psi.dot(c);
  const Vec3 pa = psi.cross(a), ppa = psi.cross(pa), ca = c.cross(a);
  const Mat3 A = skew(a);
  Mat3 H;
  H.noalias() = (k2.ddb_t * pc) * pa * psi.transpose();
  H.noalias() += k.db_t * pa * c.transpose();
  H.noalias() -= (k.db_t * pc) * A;
  H.noalias() += k.db_t * ca * psi.transpose();
  H.noalias() += (k2.ddc_t * pc) * ppa * psi.transpose();
  H.noalias() += k.dc_t * ppa * c.transpose();
  H.noalias() -= (k.dc_t * pc) * (skew(pa) + skew(psi) * A);
  H.noalias() += k.dc_t * (c.cross(pa) + psi.cross(ca)) * psi.transpose();
  H.noalias() -= k.c * (skew(c) * A + skew(ca));
  return H;
}

}  // namespace colibri
