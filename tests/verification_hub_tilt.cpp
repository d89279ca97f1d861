// Ground resonance with the airframe's roll and pitch (rotor issue: hub and airframe
// degrees of freedom), through cases/ground_resonance_roll_pitch.yaml: four articulated
// elastic blades (flap and lag hinges at 0.3 m; stiff, EI = 1e9 N m^2) welded to a hub node
// that translates in the hub plane and tilts with the airframe (structure/hub_node.hpp, the
// tilting joint), in the rotating frame H.
//
// Against an independent model written here, with no colibri source: rigid uniform rods on
// coincident flap and lag hinges (flap inboard) on a hub that translates (x, y) and tilts
// (rotation vector a = (a_x, a_y)) in H, with the airframe a point mass a height h below the
// hub on the tilted shaft plus a tilt inertia I_t. Lagrange's equations for point masses in
// a frame turning at a constant Omega, linearized about the undeflected equilibrium q = 0:
//   sum m J^T (p'' + 2 Omega x p' + Omega x (Omega x p)) + (springs, dampers) = 0,
// p = p0 + J q + q^T H q / 2, so that
//   M = sum m J^T J,   G = sum m J^T [2 Omega x] J,
//   K = sum m (J^T [Omega x]^2 J + H_ij . (Omega x (Omega x p0))),
// with J and H of the exact kinematics by central differences; the tilt inertia adds
// I_t (a'' + 2 Omega x a' + Omega x (Omega x a)) (its angular velocity a' + Omega x a), and
// the ground-relative dampers c (x' + Omega x x). Every root at the 25 speeds of the case
// agrees within 2e-5 relative (measured 6e-6: the rest is the blades' flexibility and their
// polar inertia; near-coincident roots, such as critically damped lag pairs, compared as a
// group), and the three stability boundaries found by the fan plot's bisection (11.956,
// 18.443 and 29.889 rad/s: a band where the regressing lag mode meets a tilt mode, then one
// with the hub's translation, open beyond 50 rad/s) within 1e-5 (measured 2e-6).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "analysis/run_case.hpp"
#include "io/case_reader.hpp"

using namespace colibri;

namespace {

struct TiltingRotor {
  int blades = 4;
  double e = 0.3, L = 5.0, mass = 50.0;  // hinge offset, rod length [m], blade mass [kg]
  double airframe_mass = 1800.0, h = 1.5, tilt_inertia = 4000.0;
  double k = 3.2e5, c = 2530.0, k_tilt = 2.5e6, c_tilt = 2.0e4, c_lag = 1000.0;
};

using V3 = Eigen::Vector3d;

Eigen::Matrix3d rotation(const V3& phi) {
  const double t = phi.norm();
  if (t == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(t, phi / t).toRotationMatrix();
}

// Coordinates: (beta_k, zeta_k) per blade, then x, y, a_x, a_y.
struct MassPoint {
  int blade;     // -1: the airframe
  double s, m;   // distance from the hinges [m], mass [kg]
};

V3 position(const TiltingRotor& r, const Eigen::VectorXd& q, const MassPoint& p) {
  const int nb = r.blades;
  const V3 hub(q[2 * nb], q[2 * nb + 1], 0.0);
  const Eigen::Matrix3d tilt = rotation(V3(q[2 * nb + 2], q[2 * nb + 3], 0.0));
  if (p.blade < 0) return hub + tilt * V3(0.0, 0.0, -r.h);
  const double psi = 2.0 * M_PI * p.blade / nb;
  const double beta = q[2 * p.blade], zeta = q[2 * p.blade + 1];
  const V3 arm = rotation(V3(0.0, -beta, 0.0)) * rotation(V3(0.0, 0.0, zeta)) * V3(p.s, 0.0, 0.0);
  return hub + tilt * rotation(V3(0.0, 0.0, psi)) * (V3(r.e, 0.0, 0.0) + arm);
}

Eigen::VectorXcd reference_roots(const TiltingRotor& r, double Omega, double* equilibrium) {
  const int nb = r.blades, n = 2 * nb + 4;
  std::vector<MassPoint> points;
  const double xg[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, wg[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  for (int b = 0; b < nb; ++b)
    for (int g = 0; g < 3; ++g)
      points.push_back({b, 0.5 * r.L * (1.0 + xg[g]), 0.5 * wg[g] * r.mass});
  points.push_back({-1, 0.0, r.airframe_mass});
  const V3 W(0.0, 0.0, Omega);
  Eigen::Matrix3d Wx;
  Wx << 0, -Omega, 0, Omega, 0, 0, 0, 0, 0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), D = M, K = M;
  Eigen::VectorXd Q0 = Eigen::VectorXd::Zero(n);
  const double d1 = 1e-6, d2 = 1e-4;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (const MassPoint& p : points) {
    const V3 p0 = position(r, zero, p);
    Eigen::MatrixXd J(3, n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd qp = zero, qm = zero;
      qp[i] = d1;
      qm[i] = -d1;
      J.col(i) = (position(r, qp, p) - position(r, qm, p)) / (2.0 * d1);
    }
    const V3 centripetal = W.cross(W.cross(p0));
    M += p.m * J.transpose() * J;
    D += p.m * J.transpose() * (2.0 * Wx) * J;
    K += p.m * J.transpose() * Wx * Wx * J;
    Q0 += p.m * J.transpose() * centripetal;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd q1 = zero, q2 = zero, q3 = zero, q4 = zero;
        q1[i] += d2, q1[j] += d2;
        q2[i] += d2, q2[j] -= d2;
        q3[i] -= d2, q3[j] += d2;
        q4[i] -= d2, q4[j] -= d2;
        const V3 Hij = (position(r, q1, p) - position(r, q2, p) - position(r, q3, p) +
                        position(r, q4, p)) /
                       (4.0 * d2 * d2);
        K(i, j) += p.m * Hij.dot(centripetal);
      }
  }
  *equilibrium = Q0.cwiseAbs().maxCoeff();
  // Tilt inertia, supports (ground-relative dampers), lag dampers.
  const Eigen::Matrix2d W2 = Wx.topLeftCorner<2, 2>();
  const int x = 2 * nb, a = 2 * nb + 2;
  M.block<2, 2>(a, a) += r.tilt_inertia * Eigen::Matrix2d::Identity();
  D.block<2, 2>(a, a) += r.tilt_inertia * 2.0 * W2 + r.c_tilt * Eigen::Matrix2d::Identity();
  K.block<2, 2>(a, a) += r.tilt_inertia * W2 * W2 + r.c_tilt * W2 +
                         r.k_tilt * Eigen::Matrix2d::Identity();
  D.block<2, 2>(x, x) += r.c * Eigen::Matrix2d::Identity();
  K.block<2, 2>(x, x) += r.c * W2 + r.k * Eigen::Matrix2d::Identity();
  for (int b = 0; b < nb; ++b) D(2 * b + 1, 2 * b + 1) += r.c_lag;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -M.lu().solve(K);
  A.bottomRightCorner(n, n) = -M.lu().solve(D);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
}

// The largest growth rate, relative to each root's modulus, less 1e-8: the neutral flap
// roots (undamped in vacuum) sit at rounding level either side of zero.
double max_real(const TiltingRotor& r, double Omega) {
  double eq = 0.0;
  const Eigen::VectorXcd roots = reference_roots(r, Omega, &eq);
  double worst = -1.0;
  for (const std::complex<double>& s : roots) worst = std::max(worst, s.real() / std::abs(s));
  return worst - 1e-8;
}

double bisect(const TiltingRotor& r, double lo, double hi) {
  const bool lo_unstable = max_real(r, lo) > 0.0;
  for (int i = 0; i < 60 && hi - lo > 1e-9; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((max_real(r, mid) > 0.0) == lo_unstable ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The stability boundaries in [lo, hi]: sign changes of the largest real part on a fine
// grid, each bisected.
std::vector<double> boundaries(const TiltingRotor& r, double lo, double hi) {
  std::vector<double> out;
  const int n = 400;
  double previous = lo;
  for (int i = 1; i <= n; ++i) {
    const double omega = lo + (hi - lo) * i / n;
    if ((max_real(r, previous) > 0.0) != (max_real(r, omega) > 0.0))
      out.push_back(bisect(r, previous, omega));
    previous = omega;
  }
  return out;
}

// Roots that lie close together (a near-defective pair: critically damped lag modes) are
// ill-conditioned one by one, well-conditioned as a group: compare a cluster's mean.
struct Cluster {
  std::complex<double> reference = 0.0, colibri = 0.0;
  int size = 0, matched = 0;
};

}  // namespace

TEST(HubTilt, EveryRootAndTheBandsMatchTheLagrangianModel) {
  CaseSpec spec = read_case("cases/ground_resonance_roll_pitch.yaml");
  spec.output.clear();
  const Results results = run_case(spec, nullptr);
  const TiltingRotor rotor;
  double worst = 0.0;
  for (const SweepPoint& point : results.points) {
    double equilibrium = 0.0;
    const Eigen::VectorXcd ref = reference_roots(rotor, point.omega, &equilibrium);
    EXPECT_LT(equilibrium, 1e-6 * rotor.mass * point.omega * point.omega * rotor.L);
    ASSERT_EQ(point.modes.size(), 12u);
    // Clusters of the reference roots with Im >= 0 (a colibri mode is one of them).
    std::vector<int> cluster_of(static_cast<size_t>(ref.size()), -1);
    std::vector<Cluster> clusters;
    for (Eigen::Index i = 0; i < ref.size(); ++i) {
      if (ref[i].imag() < -1e-9 * std::abs(ref[i])) continue;
      for (Eigen::Index j = 0; j < i && cluster_of[static_cast<size_t>(i)] < 0; ++j)
        if (cluster_of[static_cast<size_t>(j)] >= 0 &&
            std::abs(ref[i] - ref[j]) < 1e-2 * std::abs(ref[i]))
          cluster_of[static_cast<size_t>(i)] = cluster_of[static_cast<size_t>(j)];
      if (cluster_of[static_cast<size_t>(i)] < 0) {
        cluster_of[static_cast<size_t>(i)] = static_cast<int>(clusters.size());
        clusters.emplace_back();
      }
      Cluster& c = clusters[static_cast<size_t>(cluster_of[static_cast<size_t>(i)])];
      c.reference += ref[i];
      ++c.size;
    }
    for (const Mode& m : point.modes) {
      const std::complex<double> s(m.real, m.imag);
      Eigen::Index best = -1;
      for (Eigen::Index i = 0; i < ref.size(); ++i)
        if (cluster_of[static_cast<size_t>(i)] >= 0 &&
            (best < 0 || std::abs(ref[i] - s) < std::abs(ref[best] - s)))
          best = i;
      Cluster& c = clusters[static_cast<size_t>(cluster_of[static_cast<size_t>(best)])];
      c.colibri += s;
      ++c.matched;
    }
    // The 12 modes are the 12 lowest roots: the reference's unmatched ones lie above them
    // (overdamped pairs count as two real roots).
    double highest = 0.0;
    for (const Mode& m : point.modes) highest = std::max(highest, m.frequency);
    for (const Cluster& c : clusters) {
      if (c.matched == 0) {
        EXPECT_GT(std::abs(c.reference) / c.size, highest * (1.0 - 1e-5))
            << "Omega " << point.omega << ": no colibri root near " << c.reference / double(c.size);
        continue;
      }
      ASSERT_EQ(c.matched, c.size) << "Omega " << point.omega << ": roots near " << c.reference;
      const double error = std::abs(c.colibri - c.reference) / std::abs(c.reference);
      worst = std::max(worst, error);
      EXPECT_LT(error, 2e-5) << "Omega " << point.omega << ": colibri " << c.colibri / double(c.size)
                             << ", model " << c.reference / double(c.size) << " (" << c.size
                             << " roots)";
    }
  }
  // Two bands here: the regressing lag mode meets a tilt mode, then the hub's translation.
  const std::vector<double> ref = boundaries(rotor, spec.sweep_omega.front(), spec.sweep_omega.back());
  ASSERT_EQ(results.boundaries.size(), ref.size());
  std::printf("worst root error %.2e over %zu speeds; boundaries:", worst, results.points.size());
  for (size_t i = 0; i < ref.size(); ++i) {
    std::printf(" %.7f (model %.7f)", results.boundaries[i].omega, ref[i]);
    EXPECT_EQ(results.boundaries[i].becomes_unstable, i % 2 == 0);
    EXPECT_NEAR(results.boundaries[i].omega / ref[i], 1.0, 1e-5);
  }
  std::printf(" rad/s\n");
}

TEST(HubTilt, AirResonanceCaseHeaderHolds) {
  // cases/air_resonance_hover.yaml states its numbers: stable up to 20.118 rad/s, then
  // unstable to the end of the sweep; a lag damper of 300 N m s/rad removes the band that
  // starts there (the regressing lag mode with the airframe) but not the one beyond about
  // 30 rad/s (the soft in-plane support: first edge 32.15 rad/s).
  CaseSpec spec = read_case("cases/air_resonance_hover.yaml");
  spec.output.clear();
  const Results bare = run_case(spec, nullptr);
  ASSERT_EQ(bare.boundaries.size(), 1u);
  EXPECT_TRUE(bare.boundaries[0].becomes_unstable);
  EXPECT_NEAR(bare.boundaries[0].omega, 20.118, 1e-3);
  EXPECT_EQ(bare.boundaries[0].label, "lag");
  spec.rotor.blade.hinges[1].damper = 300.0;  // the lag hinge
  const Results damped = run_case(spec, nullptr);
  ASSERT_EQ(damped.boundaries.size(), 1u);
  EXPECT_TRUE(damped.boundaries[0].becomes_unstable);
  EXPECT_NEAR(damped.boundaries[0].omega, 32.15, 1e-2);
  std::printf("air resonance: unstable from %.4f rad/s; with 300 N m s/rad lag dampers from %.4f\n",
              bare.boundaries[0].omega, damped.boundaries[0].omega);
}
