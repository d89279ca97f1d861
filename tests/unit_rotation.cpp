// The SO(3) kernels: exp/log round trip, tangent operator and its derivative against
// finite differences, small-angle branches continuous with the closed forms.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "test_support.hpp"

using namespace colibri;

TEST(Rotation, ExpLogRoundTrip) {
  std::mt19937 g(1);
  for (double scale : {1e-9, 1e-4, 5e-3, 0.02, 1.0, 3.0}) {
    for (int k = 0; k < 20; ++k) {
      Vec3 psi = test::random_vec(g, scale);
      if (psi.norm() > 3.1) psi *= 3.0 / psi.norm();
      const Mat3 R = exp_so3(psi);
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 4e-15);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
      EXPECT_LT((log_so3(R) - psi).norm(), 1e-13 * std::max(1.0, psi.norm()));
    }
  }
  // Near pi (the branch that reads the axis from the symmetric part).
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  for (double t : {3.12, 3.14, M_PI - 1e-9}) {
    const Vec3 psi = t * axis;
    EXPECT_LT((log_so3(exp_so3(psi)) - psi).norm(), 1e-7);
  }
}

TEST(Rotation, TangentMatchesFiniteDifferences) {
  std::mt19937 g(2);
  const double h = 1e-6;
  for (double scale : {1e-5, 4e-3, 0.5, 2.0}) {
    const Vec3 psi = test::random_vec(g, scale);
    const Mat3 T = tangent_so3(psi);
    EXPECT_LT((T * tangent_inverse_so3(psi) - Mat3::Identity()).norm(), 1e-14);
    for (int j = 0; j < 3; ++j) {
      Vec3 d = Vec3::Zero();
      d[j] = h;
      // d(exp(psi)) exp(psi)^T = [ (T dpsi) x ]
      const Mat3 dR = (exp_so3(psi + d) - exp_so3(psi - d)) / (2.0 * h);
      const Mat3 W = dR * exp_so3(psi).transpose();
      const Vec3 w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((w - T.col(j)).norm(), 1e-9);
    }
  }
}

TEST(Rotation, TangentDerivativeMatchesFiniteDifferences) {
  std::mt19937 g(3);
  const double h = 1e-6;
  for (double scale : {1e-5, 8e-3, 0.012, 0.7, 2.5}) {
    const Vec3 psi = test::random_vec(g, scale);
    const Vec3 a = test::random_vec(g, 1.0);
    const Mat3 D = tangent_derivative_so3(psi, a);
    for (int j = 0; j < 3; ++j) {
      Vec3 d = Vec3::Zero();
      d[j] = h;
      const Vec3 fd = (tangent_so3(psi + d) * a - tangent_so3(psi - d) * a) / (2.0 * h);
      EXPECT_LT((fd - D.col(j)).norm(), 1e-9) << "scale " << scale;
    }
  }
}

TEST(Rotation, TangentDirectionalDerivativeIsTheDerivativeAsAMatrixInA) {
  std::mt19937 g(4);
  for (double scale : {1e-5, 8e-3, 0.012, 0.7, 2.5}) {
    const Vec3 psi = test::random_vec(g, scale);
    const Vec3 a = test::random_vec(g, 1.0), c = test::random_vec(g, 1.0);
    const Vec3 expected = tangent_derivative_so3(psi, a) * c;
    EXPECT_LT((tangent_directional_so3(psi, c) * a - expected).norm(), 1e-14) << scale;
  }
}

TEST(Rotation, TangentSecondDerivativeMatchesFiniteDifferences) {
  // Against the fourth-order central difference (h = 1e-3, truncation ~1e-12) of
  // tangent_derivative_so3, whose closed form loses about eps / t^4 just above its series
  // switch at t = 1e-2 (1e-12 at t = 0.012, which a step of 1e-6 would turn into 1e-7).
  // Scales on both sides of that switch and of the second coefficients' switch at t = 1.
  std::mt19937 g(5);
  const double h = 1e-3;
  for (double scale : {1e-5, 8e-3, 0.012, 0.3, 0.99, 1.01, 2.5}) {
    const Vec3 psi = test::random_vec(g, 1.0).normalized() * scale;
    const Vec3 a = test::random_vec(g, 1.0), c = test::random_vec(g, 1.0);
    const Mat3 H = tangent_second_derivative_so3(psi, a, c);
    for (int j = 0; j < 3; ++j) {
      Vec3 d = Vec3::Zero();
      d[j] = h;
      const auto f = [&](double k) { return Vec3(tangent_derivative_so3(psi + k * d, a) * c); };
      const Vec3 fd = (f(-2.0) - 8.0 * f(-1.0) + 8.0 * f(1.0) - f(2.0)) / (12.0 * h);
      EXPECT_LT((fd - H.col(j)).norm(), 1e-9) << "scale " << scale;
    }
  }
}
