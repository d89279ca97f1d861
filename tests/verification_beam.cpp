// Exact large-rotation and closed-form checks of the finite-volume beam:
// - roll-up of a cantilever under a tip moment k pi EI / L (exact elastica: tip at
//   L (sin(k pi), 1 - cos(k pi)) / (k pi)); 16 elements within 1e-5 L, order >= 3.8 over
//   4, 8, 16 elements (measured: 4.0; tip error 2.2e-7 L at 16), at most 10 steps;
// - path independence: 3, 30 and 300 continuation steps give the same configuration;
// - first torsion frequency of the non-rotating cantilever, pi/(2L) sqrt(GJ/I_p), 0.01 %;
// - free-free beam: six rigid-body modes (a near-zero cluster of rank 6, each below 1e-6
//   of the first elastic frequency) and the elastic frequencies (beta L)^2 sqrt(EI/(m L^4)),
//   beta L = 4.73004, 7.85320, within 0.05 %.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>

#include "analysis/zero_roots.hpp"
#include "beam_cases.hpp"

using namespace colibri;

namespace {

struct RollUp {
  Vec3 tip, mid;
  ContinuationStatus status;
};

RollUp roll_up(int elements, double k, int steps) {
  test::UniformBeam b;
  b.elements = elements;
  CaseSpec spec = test::uniform_case(b);
  LoadSpec load;
  load.r = b.length;
  load.moment = Vec3(0.0, 0.0, k * M_PI * b.EI_lag / b.length);
  spec.loads.push_back(load);
  spec.equilibrium.steps = steps;
  spec.equilibrium.max_steps = 1000;
  spec.equilibrium.tolerance = 1e-10;
  const test::Solved s = test::solve(spec, 0.0, 0);
  RollUp out;
  const auto& nodes = s.rotor->blades[0].nodes;
  out.tip = s.state.nodes[static_cast<size_t>(nodes.back())].x;
  out.mid = s.state.nodes[static_cast<size_t>(nodes[nodes.size() / 2])].x;
  out.status = s.status;
  return out;
}

Vec3 elastica(double k, double s_over_L) {
  const double a = k * M_PI * s_over_L;
  return Vec3(std::sin(a), 1.0 - std::cos(a), 0.0) / (k * M_PI);
}

}  // namespace

TEST(RollUp, HalfCircleTipAndFullCircleMidSpan) {
  for (double k : {1.0, 2.0}) {
    double err[3];
    const int n[3] = {4, 8, 16};
    for (int j = 0; j < 3; ++j) {
      const RollUp r = roll_up(n[j], k, k == 1.0 ? 1 : 2);
      ASSERT_TRUE(r.status.converged) << r.status.message;
      EXPECT_LE(r.status.steps, 10) << "iterations " << r.status.iterations;
      err[j] = k == 1.0 ? (r.tip - elastica(1.0, 1.0)).norm() : (r.mid - elastica(2.0, 0.5)).norm();
      if (k == 2.0) {
        EXPECT_LT(r.tip.norm(), 1e-4);  // the circle closes
      }
    }
    EXPECT_LT(err[2], 1e-5) << "k = " << k;
    // The issue asks for order >= 2; the formulation gives 4 (the two-point evaluation
    // integrates the exact tangent of the elastica at Gauss order), as a peer code does.
    EXPECT_GE(std::log2(err[0] / err[1]), 3.8)
        << "k = " << k << " errors " << err[0] << " " << err[1];
    EXPECT_GE(std::log2(err[1] / err[2]), 3.8)
        << "k = " << k << " errors " << err[1] << " " << err[2];
    std::printf("roll-up k = %g: errors / L at 4, 8, 16 elements: %.3e %.3e %.3e\n", k, err[0],
                err[1], err[2]);
  }
}

TEST(RollUp, PathIndependent) {
  const RollUp a = roll_up(8, 2.0, 3), b = roll_up(8, 2.0, 30), c = roll_up(8, 2.0, 300);
  ASSERT_TRUE(a.status.converged && b.status.converged && c.status.converged);
  EXPECT_LT((a.tip - b.tip).norm(), 1e-10);
  EXPECT_LT((a.tip - c.tip).norm(), 1e-10);
  EXPECT_LT((a.mid - c.mid).norm(), 1e-10);
}

TEST(Torsion, NonRotatingCantileverFirstFrequency) {
  test::UniformBeam b;
  b.elements = 32;
  b.GJ = 2.0;
  b.inertia_polar = 0.02;
  b.inertia_flap = 0.01;
  b.inertia_lag = 0.01;
  b.EI_flap = b.EI_lag = 1e4;  // bending far above torsion
  const test::Solved s = test::solve(test::uniform_case(b), 0.0, 6);
  const double exact = M_PI / (2.0 * b.length) * std::sqrt(b.GJ / b.inertia_polar);
  const Mode* torsion = nullptr;
  for (const Mode& m : s.modes)
    if (m.label == "torsion") {
      torsion = &m;
      break;
    }
  ASSERT_NE(torsion, nullptr);
  EXPECT_NEAR(torsion->frequency / exact - 1.0, 0.0, 1e-4);
}

TEST(FreeFree, SixRigidBodyModesAndElasticFrequencies) {
  test::UniformBeam b;
  b.elements = 32;
  b.root = "free";
  b.EI_flap = 1.0;
  b.EI_lag = 4.0;
  b.EA = b.GA = 1e6;  // shear-rigid, as the Euler-Bernoulli closed form assumes
  b.GJ = 1.0;
  b.inertia_polar = 1e-4;
  const test::Solved s = test::solve(test::uniform_case(b), 0.0, 16, 1.0);
  const double flap1 = 4.73004074 * 4.73004074, flap2 = 7.85320462 * 7.85320462;
  // The zero eigenvalues of a free body are defective pairs, which rounding splits into
  // near-zero real or complex pairs of size sqrt(eps) w_max: count the rigid-body modes as
  // the rank of the near-zero cluster's shapes, and bound their size.
  std::vector<const Mode*> rigid, elastic;
  for (const Mode& m : s.modes) (m.frequency < 1e-3 * flap1 ? rigid : elastic).push_back(&m);
  // The refinement was taken, and its energy form agreed with the assembled K.
  {
    NewtonSolver newton(s.rotor->model);
    const LinearizedSystem sys = linearize(newton.assembler(), s.state);
    EigenSpec e;
    e.modes = 16;
    e.target = 1.0;
    std::vector<EigenPair> pairs = eigen_pairs(sys, e);
    const ZeroRootRefinement z = refine_zero_roots(s.rotor->model, s.state, sys, pairs);
    EXPECT_TRUE(z.applied);
    EXPECT_EQ(z.rank, 6);
    std::printf("zero-root cluster: %d roots, rank %d, K forms agree to %.1e max|K_ii|\n",
                z.cluster, z.rank, z.mismatch);
  }
  ASSERT_GE(rigid.size(), 6u);
  ASSERT_GE(elastic.size(), 3u);
  Eigen::MatrixXd shapes(s.modes[0].shape_real.size(), 2 * static_cast<Eigen::Index>(rigid.size()));
  for (size_t i = 0; i < rigid.size(); ++i) {
    shapes.col(static_cast<Eigen::Index>(2 * i)) = rigid[i]->shape_real.reshaped();
    shapes.col(static_cast<Eigen::Index>(2 * i + 1)) = rigid[i]->shape_imag.reshaped();
  }
  for (Eigen::Index j = 0; j < shapes.cols(); ++j) {
    const double norm = shapes.col(j).norm();
    if (norm > 0.0) shapes.col(j) /= norm;
  }
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(shapes).singularValues();
  int rank = 0;
  for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv[i] > 1e-6 * sv[0] ? 1 : 0;
  EXPECT_EQ(rank, 6);
  // Refined from the strain energy (analysis/zero_roots.hpp): measured 1e-13..7e-10;
  // from the assembled K alone they would be 2e-6..3e-5 (sqrt(eps) w_max).
  ASSERT_EQ(rigid.size(), 6u);
  for (const Mode* m : rigid) {
    std::printf("rigid-body mode: %.3e of flap 1 (%s)\n", m->frequency / flap1, m->label.c_str());
    EXPECT_LT(m->frequency, 1e-6 * flap1);
  }
  EXPECT_NEAR(elastic[0]->frequency / flap1 - 1.0, 0.0, 5e-4);
  EXPECT_EQ(elastic[0]->label, "flap");
  EXPECT_NEAR(elastic[1]->frequency / (2.0 * flap1) - 1.0, 0.0, 5e-4);  // lag: sqrt(4) x
  EXPECT_EQ(elastic[1]->label, "lag");
  EXPECT_NEAR(elastic[2]->frequency / flap2 - 1.0, 0.0, 5e-4);
  EXPECT_EQ(elastic[2]->label, "flap");
}

TEST(SectionOffsets, TensionOffTheElasticAxisBendsTheBeam) {
  // A tip tension P applied on the reference line, 0.01 m below the elastic axis (offset
  // in flap), bends the cantilever with the constant moment P e: tip flap deflection
  // P e L^2 / (2 EI_flap), upwards (the lower fibres carry more tension), for small P L^2/EI.
  test::UniformBeam b;
  b.elements = 8;
  CaseSpec spec = test::uniform_case(b);
  const double e = 0.01, P = 1e-3;
  spec.rotor.blade.sections[0].stiffness =
      stiffness_from_engineering(b.EA, b.GA, b.GA, b.GJ, b.EI_flap, b.EI_lag, 0.0, e, 0.0, 0.0);
  LoadSpec load;
  load.r = b.length;
  load.force = Vec3(P, 0.0, 0.0);
  spec.loads.push_back(load);
  const test::Solved s = test::solve(spec, 0.0, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Vec3 tip = s.state.nodes[static_cast<size_t>(s.rotor->blades[0].nodes.back())].x;
  const double expected = P * e * b.length * b.length / (2.0 * b.EI_flap);
  EXPECT_NEAR(tip.z() / expected - 1.0, 0.0, 1e-3) << "tip z " << tip.z();
  EXPECT_NEAR(tip.y(), 0.0, 1e-12);
  // The reference line, e below the neutral axis, stretches by P/EA plus kappa e = P e^2/EI.
  const double stretch = P * b.length * (1.0 / b.EA + e * e / b.EI_flap);
  EXPECT_NEAR((tip.x() - b.length) / stretch, 1.0, 1e-3);
}

TEST(TipMass, CantileverWithATipMassMatchesTheFrequencyEquation) {
  // A point mass M at the tip of a uniform cantilever (rotor.blade.masses, a rigid body on
  // the tip node), M = m L: the Euler-Bernoulli frequency equation
  //   1 + cos(l) cosh(l) + (M / m L) l (cos(l) sinh(l) - sin(l) cosh(l)) = 0,
  //   w = l^2 sqrt(EI / (m L^4)),
  // has l_1 = 1.24792, l_2 = 4.03114. 20 elements, shear-stiff, no rotary inertia: flap 1
  // and 2 within 1e-3 (the beam's O(h^2) error; measured 3e-6 and 1.6e-4).
  test::UniformBeam b = test::ten_metre_blade(20);
  b.EA = b.GA = 1e12;
  b.inertia_polar = 1e-3;
  b.inertia_flap = b.inertia_lag = 0.0;
  CaseSpec spec = test::uniform_case(b);
  BladeMassSpec tip;
  tip.station = b.length;
  tip.mass = b.mass * b.length;
  spec.rotor.blade.masses.push_back(tip);
  const test::Solved s = test::solve(spec, 0.0, 6);
  ASSERT_TRUE(s.status.converged);
  auto f = [](double l) {
    return 1.0 + std::cos(l) * std::cosh(l) +
           l * (std::cos(l) * std::sinh(l) - std::sin(l) * std::cosh(l));
  };
  auto root = [&](double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      ((f(lo) > 0.0) == (f(mid) > 0.0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double scale = std::sqrt(b.EI_flap / (b.mass * std::pow(b.length, 4)));
  const double w1 = std::pow(root(1.0, 2.0), 2) * scale, w2 = std::pow(root(3.5, 4.5), 2) * scale;
  std::vector<double> flap;
  for (const Mode& m : s.modes)
    if (m.label == "flap") flap.push_back(m.frequency);
  ASSERT_GE(flap.size(), 2u);
  std::printf("tip mass M = m L: flap %.6f, %.6f rad/s; frequency equation %.6f, %.6f\n", flap[0],
              flap[1], w1, w2);
  EXPECT_NEAR(flap[0] / w1, 1.0, 1e-3);
  EXPECT_NEAR(flap[1] / w2, 1.0, 1e-3);
  // Without the mass the first flap frequency is 1.875^2 scale: the mass is there.
  EXPECT_LT(flap[0], 0.75 * 3.5160 * scale);
}

TEST(TipMass, TipPitchInertiaMatchesTheTorsionFrequencyEquation) {
  // A rigid body of polar inertia I_t at the tip (its flap and lag inertia do not enter
  // torsion): beta tan(beta) = rho J L / I_t, w = (beta / L) sqrt(GJ / rho J); with
  // I_t = rho J L, beta_1 = 0.860334. Checks the builder's rotary inertia of a body.
  test::UniformBeam b = test::ten_metre_blade(20);
  CaseSpec spec = test::uniform_case(b);
  BladeMassSpec tip;
  tip.station = b.length;
  tip.mass = 1.0;  // on the axis: no torsion coupling
  tip.inertia = Vec3(b.inertia_polar * b.length, 0.5 * b.inertia_polar * b.length,
                     0.5 * b.inertia_polar * b.length);
  spec.rotor.blade.masses.push_back(tip);
  const test::Solved s = test::solve(spec, 0.0, 12);
  ASSERT_TRUE(s.status.converged);
  double beta = 0.8;
  for (int i = 0; i < 50; ++i)
    beta -= (beta * std::tan(beta) - 1.0) / (std::tan(beta) + beta / std::pow(std::cos(beta), 2));
  const double w = beta / b.length * std::sqrt(b.GJ / b.inertia_polar);
  double torsion = 0.0;
  for (const Mode& m : s.modes)
    if (m.label == "torsion" && torsion == 0.0) torsion = m.frequency;
  std::printf("tip pitch inertia rho J L: torsion %.6f rad/s, frequency equation %.6f\n", torsion, w);
  ASSERT_GT(torsion, 0.0);
  EXPECT_NEAR(torsion / w, 1.0, 1e-3);
}
