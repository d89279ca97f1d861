// Conformance suite for every element (STYLE.md): the analytic Jacobian blocks (stiffness,
// damping, mass) against central finite differences through retract at random deformed
// and rotating states; zero residual in the reference state; objectivity under a rigid
// motion; no heap allocation in the residual and Jacobian.
#include <gtest/gtest.h>

#include <iostream>
#include <atomic>
#include <cstdlib>
#include <new>

#include "allocation_counter.hpp"
#include "model/assembly.hpp"
#include "structure/beam_interpolation.hpp"
#include "structure/finite_volume_beam.hpp"
#include "structure/hub_node.hpp"
#include "structure/joint.hpp"
#include "structure/point_load.hpp"
#include "structure/rigid_body.hpp"
#include "test_support.hpp"

using namespace colibri;

namespace {

// A curved, twisted three-node beam with coupled stiffness and offset inertia.
struct BeamFixture {
  Model model;
  const FiniteVolumeBeam* beam = nullptr;
  std::array<int, 3> nodes;
  std::array<Vec3, 3> x0;
  std::array<Mat3, 3> R0;
  std::array<Mat6, 2> D;
  std::array<RigidInertia, 3> inertia;
  // damped: a random symmetric positive definite viscous section law D_v at each point.
  explicit BeamFixture(unsigned seed, bool damped = false, bool massless = false) {
    std::mt19937 g(seed);
    const Mat3 base = exp_so3(Vec3(0.2, -0.1, 0.3));
    for (int i = 0; i < 3; ++i) {
      const double s = 0.4 * i;
      const Vec3 k(0.3, 0.2, -0.4);  // twist and curvature
      x0[i] = Vec3(1.0, 0.5, -0.2) + base * (s * tangent_so3(s * k) * Vec3::UnitX());
      R0[i] = base * exp_so3(s * k);
      Node n;
      n.x0 = x0[i];
      n.R0 = R0[i];
      nodes[i] = model.add_node(n);
    }
    D = {test::random_spd6(g, 10.0), test::random_spd6(g, 10.0)};
    for (auto& b : inertia) {
      b.mass = 1.5;
      b.offset = test::random_vec(g, 0.1);
      const Mat3 A = Mat3::Random() * 0.1;
      b.inertia = A * A.transpose() + 0.05 * Mat3::Identity();
      if (massless) b = RigidInertia{};
    }
    std::array<Mat6, 2> Dv = {Mat6::Zero(), Mat6::Zero()};
    if (damped) Dv = {test::random_spd6(g, 3.0), test::random_spd6(g, 3.0)};
    auto e = std::make_unique<FiniteVolumeBeam>("beam", nodes, x0, R0, D, inertia, Dv);
    beam = e.get();
    model.add_element(std::move(e));
    model.finalize();
  }
  State random_state(unsigned seed, double amplitude) const {
    std::mt19937 g(seed);
    State s = model.reference_state();
    for (auto& n : s.nodes) {
      n.x += test::random_vec(g, amplitude);
      n.R = retract(n.R, test::random_vec(g, 3.0 * amplitude));
      n.v = test::random_vec(g, 1.0);
      n.w = test::random_vec(g, 1.0);
      n.a = test::random_vec(g, 1.0);
      n.wd = test::random_vec(g, 1.0);
    }
    s.frame.omega = test::random_vec(g, 2.0);
    s.frame.omega_dot = test::random_vec(g, 1.0);
    s.frame.acceleration = test::random_vec(g, 1.0);
    return s;
  }
};

double relative_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  return (A - B).norm() / std::max(B.norm(), 1e-300);
}

}  // namespace

TEST(FiniteVolumeBeam, JacobianBlocksMatchFiniteDifferences) {
  for (unsigned seed = 10; seed < 15; ++seed) {
    BeamFixture f(seed);
    const State s = f.random_state(seed, 0.15);
    const double h = 1e-6;
    const Eigen::MatrixXd K = test::local_jacobian(*f.beam, s, {1.0, 0.0, 0.0});
    const Eigen::MatrixXd C = test::local_jacobian(*f.beam, s, {0.0, 1.0, 0.0});
    const Eigen::MatrixXd M = test::local_jacobian(*f.beam, s, {0.0, 0.0, 1.0});
    EXPECT_LT(relative_error(K, test::fd_jacobian(*f.beam, s, 0, h)), 1e-6) << "seed " << seed;
    EXPECT_LT(relative_error(C, test::fd_jacobian(*f.beam, s, 1, h)), 1e-6) << "seed " << seed;
    EXPECT_LT(relative_error(M, test::fd_jacobian(*f.beam, s, 2, h)), 1e-6) << "seed " << seed;
    // The coefficients scale and sum the blocks.
    const Eigen::MatrixXd J = test::local_jacobian(*f.beam, s, {0.7, -1.3, 2.1});
    EXPECT_LT(relative_error(J, 0.7 * K - 1.3 * C + 2.1 * M), 1e-14);
  }
}

TEST(FiniteVolumeBeam, DampedJacobianBlocksMatchFiniteDifferences) {
  // Structural damping: the damping block D_v B and the q-dependence of the viscous loads
  // (rotation by R, d(B(q) u)) in the stiffness block, at large deformed states moving
  // with velocities of order 1 in a rotating frame. Central differences with h = 1e-6 are
  // good to about 1e-9 of the block; 1e-7 catches any wrong term (a dropped term is O(1)).
  for (unsigned seed = 30; seed < 36; ++seed) {
    BeamFixture f(seed, true);
    const State s = f.random_state(seed, seed < 33 ? 0.15 : 0.5);
    const double h = 1e-6;
    const Eigen::MatrixXd K = test::local_jacobian(*f.beam, s, {1.0, 0.0, 0.0});
    const Eigen::MatrixXd C = test::local_jacobian(*f.beam, s, {0.0, 1.0, 0.0});
    const Eigen::MatrixXd M = test::local_jacobian(*f.beam, s, {0.0, 0.0, 1.0});
    EXPECT_LT(relative_error(K, test::fd_jacobian(*f.beam, s, 0, h)), 1e-7) << "seed " << seed;
    EXPECT_LT(relative_error(C, test::fd_jacobian(*f.beam, s, 1, h)), 1e-7) << "seed " << seed;
    EXPECT_LT(relative_error(M, test::fd_jacobian(*f.beam, s, 2, h)), 1e-7) << "seed " << seed;
    const Eigen::MatrixXd J = test::local_jacobian(*f.beam, s, {0.7, -1.3, 2.1});
    EXPECT_LT(relative_error(J, 0.7 * K - 1.3 * C + 2.1 * M), 1e-14);
  }
}

TEST(FiniteVolumeBeam, DampedJacobianOfTheViscousLoadsAloneMatchesFiniteDifferences) {
  // Massless and with the elastic part subtracted (the same beam undamped), so that the
  // check sees the viscous terms alone and not behind the larger elastic ones.
  for (unsigned seed = 40; seed < 44; ++seed) {
    BeamFixture damped(seed, true, true), elastic(seed, false, true);
    const State s = damped.random_state(seed, 0.4);
    const double h = 1e-6;
    for (int block = 0; block < 2; ++block) {
      const JacobianCoefficients c{block == 0 ? 1.0 : 0.0, block == 1 ? 1.0 : 0.0, 0.0};
      const Eigen::MatrixXd Jv = test::local_jacobian(*damped.beam, s, c) -
                                 test::local_jacobian(*elastic.beam, s, c);
      const Eigen::MatrixXd Jv_fd = test::fd_jacobian(*damped.beam, s, block, h) -
                                    test::fd_jacobian(*elastic.beam, s, block, h);
      EXPECT_GT(Jv.norm(), 1.0);
      EXPECT_LT(relative_error(Jv, Jv_fd), 1e-7) << "seed " << seed << " block " << block;
    }
  }
}

TEST(FiniteVolumeBeam, StrainRateIsTheTimeDerivativeOfTheDiscreteStrains) {
  // e_dot at each cut against the central difference of the strains along the motion
  // x(t) = x + t v, R(t) = exp(t w) R (to O(dt^2) = 1e-10), and equal to B(q) (v, w).
  BeamFixture f(8, true);
  const State s = f.random_state(80, 0.5);
  const double dt = 1e-5;
  State sp = s, sm = s;
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    sp.nodes[i].x += dt * s.nodes[i].v;
    sm.nodes[i].x -= dt * s.nodes[i].v;
    sp.nodes[i].R = retract(s.nodes[i].R, dt * s.nodes[i].w);
    sm.nodes[i].R = retract(s.nodes[i].R, -dt * s.nodes[i].w);
  }
  Eigen::Matrix<double, 18, 1> u;
  for (int i = 0; i < 3; ++i) {
    u.segment<3>(6 * i) = s.nodes[static_cast<size_t>(i)].v;
    u.segment<3>(6 * i + 3) = s.nodes[static_cast<size_t>(i)].w;
  }
  const std::array<const NodeState*, 3> n = {&s.nodes[0], &s.nodes[1], &s.nodes[2]};
  for (int g = 0; g < 2; ++g) {
    const Vec6 rate = f.beam->evaluate(s, g).strain_rate;
    const Vec6 fd = (f.beam->evaluate(sp, g).strain - f.beam->evaluate(sm, g).strain) / (2 * dt);
    EXPECT_GT(rate.norm(), 0.1);
    EXPECT_LT((rate - fd).norm(), 1e-8 * rate.norm()) << "cut " << g;
    const double xi = g == 0 ? -FiniteVolumeBeam::xi_eval : FiniteVolumeBeam::xi_eval;
    // ds/dxi of the reference at xi, as the element computes it.
    const std::array<double, 3> dN = FiniteVolumeBeam::shape_derivative(xi);
    const double jac = (dN[0] * f.x0[0] + dN[1] * f.x0[1] + dN[2] * f.x0[2]).norm();
    BeamPointKinematics k;
    BeamPointRates r;
    interpolate_beam(n, xi, jac, true, k, true, &r);
    Vec6 Bu;
    Bu << k.d_nu * u, k.d_kappa * u;
    Vec6 rates;
    rates << r.nu_dot, r.kappa_dot;
    EXPECT_LT((Bu - rates).norm(), 1e-13 * rates.norm()) << "cut " << g;
  }
}

TEST(FiniteVolumeBeam, DampingLoadsVanishForARigidVelocityField) {
  // Any rigid velocity field relative to H, v_i = v0 + W x x_i, w_i = W, on a deformed
  // beam in a rotating, accelerating hub frame: zero strain rates and the residual of the
  // massless damped beam equals the one at rest (to rounding of the rates, about 1e-15
  // relative).
  for (unsigned seed = 50; seed < 53; ++seed) {
    BeamFixture f(seed, true, true);
    State rest = f.random_state(seed, 0.5);
    std::mt19937 g(seed);
    const Vec3 v0 = test::random_vec(g, 2.0), W = test::random_vec(g, 3.0);
    State moving = rest;
    for (auto& n : rest.nodes) n.v = n.w = n.a = n.wd = Vec3::Zero();
    for (auto& n : moving.nodes) {
      n.v = v0 + W.cross(n.x);
      n.w = W;
    }
    for (int c = 0; c < 2; ++c)
      EXPECT_LT(f.beam->evaluate(moving, c).strain_rate.norm(), 1e-14 * (v0.norm() + W.norm()));
    const Eigen::VectorXd r0 = test::local_residual(*f.beam, rest);
    const Eigen::VectorXd r1 = test::local_residual(*f.beam, moving);
    EXPECT_LT((r1 - r0).norm(), 1e-13 * r0.norm()) << "seed " << seed;
    // The damping block annihilates the rigid field.
    const Eigen::MatrixXd C = test::local_jacobian(*f.beam, rest, {0.0, 1.0, 0.0});
    Eigen::VectorXd u(18);
    for (int i = 0; i < 3; ++i) {
      u.segment<3>(6 * i) = moving.nodes[static_cast<size_t>(i)].v;
      u.segment<3>(6 * i + 3) = W;
    }
    EXPECT_LT((C * u).norm(), 1e-13 * C.norm() * u.norm());
  }
}

TEST(FiniteVolumeBeam, ZeroDampingIsBitIdenticalToTheUndampedBeam) {
  // An explicit zero D_v (the fixture's) and no D_v at all: residual and every block equal
  // bit for bit, at a moving state (the undamped path never reads the velocities' strains).
  BeamFixture f(12);
  const FiniteVolumeBeam undamped("beam", f.nodes, f.x0, f.R0, f.D, f.inertia);
  const State s = f.random_state(120, 0.3);
  EXPECT_EQ(test::local_residual(*f.beam, s), test::local_residual(undamped, s));
  for (const JacobianCoefficients& c : {JacobianCoefficients{1.0, 0.0, 0.0},
                                        JacobianCoefficients{0.0, 1.0, 0.0},
                                        JacobianCoefficients{0.3, 0.5, 0.25}})
    EXPECT_EQ(test::local_jacobian(*f.beam, s, c), test::local_jacobian(undamped, s, c));
}

TEST(FiniteVolumeBeam, ReferenceStateHasZeroResidual) {
  BeamFixture f(3);
  const State s = f.model.reference_state();
  const Eigen::VectorXd r = test::local_residual(*f.beam, s);
  EXPECT_LT(r.norm(), 1e-13);
}

TEST(FiniteVolumeBeam, ObjectiveUnderRigidMotion) {
  BeamFixture f(4);
  State s = f.random_state(40, 0.2);
  for (auto& n : s.nodes) n.v = n.w = n.a = n.wd = Vec3::Zero();
  s.frame = HubFrameMotion{};
  const Mat3 Q = exp_so3(Vec3(1.1, -0.7, 2.0));
  const Vec3 c(3.0, -1.0, 0.5);
  State t = s;
  for (auto& n : t.nodes) {
    n.x = Q * n.x + c;
    n.R = Q * n.R;
  }
  for (int g = 0; g < 2; ++g) {
    const auto a = f.beam->evaluate(s, g);
    const auto b = f.beam->evaluate(t, g);
    EXPECT_LT((a.strain - b.strain).norm(), 1e-12 * a.strain.norm());
    EXPECT_LT((Q * a.force - b.force).norm(), 1e-12 * a.force.norm());
    EXPECT_LT((Q * a.moment - b.moment).norm(), 1e-12 * a.moment.norm());
  }
  // Nodal loads rotate with the motion (internal forces unchanged in the material sense).
  const Eigen::VectorXd rs = test::local_residual(*f.beam, s);
  const Eigen::VectorXd rt = test::local_residual(*f.beam, t);
  for (int i = 0; i < 6; ++i)
    EXPECT_LT((Q * rs.segment<3>(3 * i) - rt.segment<3>(3 * i)).norm(), 1e-12 * rs.norm());
}

TEST(FiniteVolumeBeam, StiffnessFactorOfAnUnstressedBeamIsItsStiffness) {
  // K = P^T Q at rest and unstressed for the curved, twisted, coupled element; P and Q
  // vanish on a rigid motion; refused for a stressed or moving element.
  for (unsigned seed = 20; seed < 23; ++seed) {
    BeamFixture f(seed);
    const State s = f.model.reference_state();
    Eigen::MatrixXd P(f.beam->stiffness_factor_rows(), f.beam->local_dofs()), Q = P;
    ASSERT_TRUE(f.beam->stiffness_factor(s, P, Q));
    const Eigen::MatrixXd K = test::local_jacobian(*f.beam, s, {1.0, 0.0, 0.0});
    EXPECT_LT(relative_error(P.transpose() * Q, K), 1e-12);
    Eigen::VectorXd rigid(18);
    const Vec3 t(0.3, -0.1, 0.7), theta(-0.2, 0.5, 0.4);
    for (int i = 0; i < 3; ++i) {
      rigid.segment<3>(6 * i) = t + theta.cross(s.nodes[static_cast<size_t>(i)].x);
      rigid.segment<3>(6 * i + 3) = theta;
    }
    EXPECT_LT((P * rigid).norm(), 1e-13 * P.norm());
    EXPECT_LT((Q * rigid).norm(), 1e-13 * Q.norm());
    State stressed = s;
    stressed.nodes[2].x += Vec3(1e-3, 0.0, 0.0);
    EXPECT_FALSE(f.beam->stiffness_factor(stressed, P, Q));
    State spinning = s;
    spinning.frame.omega = Vec3(0.0, 0.0, 1.0);
    EXPECT_FALSE(f.beam->stiffness_factor(spinning, P, Q));
    State moving = s;
    moving.nodes[1].w = Vec3(0.1, 0.0, 0.0);
    EXPECT_FALSE(f.beam->stiffness_factor(moving, P, Q));
  }
}

// Two free nodes joined at a point off both, with its multipliers (multiplier scalars).
struct JointFixture {
  Model model;
  const Joint* joint = nullptr;
  JointFixture(JointKind kind, unsigned seed, bool piecewise_damper = false,
               bool spring = true) {
    std::mt19937 g(seed);
    const Vec3 xa = test::random_vec(g, 1.0), xb = test::random_vec(g, 1.0);
    const Mat3 Ra = exp_so3(test::random_vec(g, 1.0)), Rb = exp_so3(test::random_vec(g, 1.0));
    Node a, b;
    a.x0 = xa;
    a.R0 = Ra;
    b.x0 = xb;
    b.R0 = Rb;
    const int na = model.add_node(a), nb = model.add_node(b);
    std::array<int, 6> lambda{};
    for (int i = 0; i < Joint::equations(kind); ++i) {
      Scalar sc;
      sc.label = "lambda" + std::to_string(i);
      sc.multiplier = true;
      lambda[static_cast<size_t>(i)] = model.add_scalar(sc);
    }
    JointProperties p;
    p.kind = kind;
    p.point = test::random_vec(g, 1.0);
    p.axis = test::random_vec(g, 1.0).normalized();
    p.length = 0.7;
    if ((kind == JointKind::revolute || kind == JointKind::spherical) && spring) {
      p.spring = 3.0;
      p.damper = 0.8;
      p.damper_piecewise = piecewise_damper;
      p.damper_knee_rate = 0.3;
      p.damper_post_knee = 0.1;
      // With the relief-valve damper, a spring that stiffens past 0.2 rad too.
      p.spring_piecewise = piecewise_damper;
      p.spring_knee = 0.2;
      p.spring_post_knee = 7.0;
    }
    p.follows_controls = true;
    p.command_azimuth = 0.5;
    auto e = std::make_unique<Joint>("joint", na, nb, xa, Ra, xb, Rb, p, lambda);
    joint = e.get();
    model.add_element(std::move(e));
    model.finalize();
  }
  State random_state(unsigned seed) const {
    std::mt19937 g(seed);
    State s = model.reference_state();
    for (auto& n : s.nodes) {
      n.x += test::random_vec(g, 0.1);
      n.R = retract(n.R, test::random_vec(g, 0.3));
      n.v = test::random_vec(g, 1.0);
      n.w = test::random_vec(g, 1.0);
      n.a = test::random_vec(g, 1.0);
      n.wd = test::random_vec(g, 1.0);
    }
    for (auto& sc : s.scalars) sc.q = test::random_vec(g, 5.0).x();
    s.frame.azimuth = 1.3;
    s.frame.omega = Vec3(0.0, 0.0, 2.0);
    s.controls = Controls{0.05, 0.2, -0.1};
    return s;
  }
};

TEST(Joint, JacobianBlocksMatchFiniteDifferences) {
  for (JointKind kind : {JointKind::spherical, JointKind::revolute, JointKind::prescribed,
                        JointKind::in_plane, JointKind::tilting}) {
    for (unsigned seed = 30; seed < 33; ++seed) {
      JointFixture f(kind, seed);
      SCOPED_TRACE("kind " + std::to_string(static_cast<int>(kind)) + " seed " +
                   std::to_string(seed));
      test::expect_jacobians_match(f.model, f.random_state(seed), 1e-6, 1e-7);
    }
  }
}

TEST(Joint, SpringlessSphericalJointBlocksMatchFiniteDifferences) {
  JointFixture f(JointKind::spherical, 34, false, false);
  test::expect_jacobians_match(f.model, f.random_state(34), 1e-6, 1e-7);
}

// A relief-valve lag damper and a stiffening spring on the hinge: the blocks on both sides
// of each knee (relative rates about the axis of about +-1 rad/s against a knee at 0.3;
// angles from the command against a knee at 0.2 rad).
TEST(Joint, PiecewiseLinearDamperAndSpringBlocksMatchFiniteDifferences) {
  int rate_beyond = 0, rate_below = 0, angle_beyond = 0, angle_below = 0;
  for (unsigned seed = 30; seed < 50; ++seed) {
    JointFixture f(JointKind::revolute, seed, true);
    const State s = f.random_state(seed);
    const double rate = f.joint->axis_in_hub(s).dot(s.nodes[1].w - s.nodes[0].w);
    const double angle = f.joint->angle(s) - f.joint->command(s);
    (std::abs(rate) > 0.3 ? rate_beyond : rate_below)++;
    (std::abs(angle) > 0.2 ? angle_beyond : angle_below)++;
    SCOPED_TRACE("seed " + std::to_string(seed) + ", rate " + std::to_string(rate) +
                 ", angle " + std::to_string(angle));
    test::expect_jacobians_match(f.model, s, 1e-6, 1e-7);
  }
  EXPECT_GT(rate_beyond, 0);
  EXPECT_GT(rate_below, 0);
  EXPECT_GT(angle_beyond, 0);
  EXPECT_GT(angle_below, 0);
}

TEST(Joint, InPlaneJointLetsTheNodeSlideButNotLiftOrTurn) {
  JointFixture f(JointKind::in_plane, 42);
  State s = f.model.reference_state();
  s.frame.azimuth = std::atan(2.0) - 0.5;  // command 0.2 cos - 0.1 sin = 0
  const Vec3 e = f.joint->axis_in_hub(s);
  const Vec3 slide = e.cross(Vec3(0.3, -0.8, 0.5));  // normal to the axis
  State a = s, b = s, c = s;
  a.nodes[1].x += 0.2 * slide;
  b.nodes[1].x += 1e-3 * e;
  c.nodes[1].R = exp_so3(1e-3 * slide.normalized()) * c.nodes[1].R;
  EXPECT_LT(test::local_residual(*f.joint, a).tail(4).norm(), 1e-14);
  EXPECT_NEAR(test::local_residual(*f.joint, b)[12], 1e-3, 1e-15);
  EXPECT_GT(test::local_residual(*f.joint, c).segment(13, 2).norm(), 1e-5);
}

TEST(Joint, TiltingJointLetsTheNodeSlideAndTiltButNotLiftOrTurn) {
  JointFixture f(JointKind::tilting, 43);
  State s = f.model.reference_state();
  s.frame.azimuth = std::atan(2.0) - 0.5;  // command 0.2 cos - 0.1 sin = 0
  const Vec3 e = f.joint->axis_in_hub(s);
  const Vec3 slide = e.cross(Vec3(0.3, -0.8, 0.5));  // normal to the axis
  State a = s, b = s, c = s, d = s;
  a.nodes[1].x += 0.2 * slide;
  b.nodes[1].R = exp_so3(1e-3 * slide.normalized()) * b.nodes[1].R;
  c.nodes[1].x += 1e-3 * e;
  d.nodes[1].R = exp_so3(1e-3 * e) * d.nodes[1].R;
  EXPECT_LT(test::local_residual(*f.joint, a).tail(2).norm(), 1e-14);
  // Tilting: the spin row stays zero to first order (second order in the tilt).
  EXPECT_LT(std::abs(test::local_residual(*f.joint, b)[13]), 1e-6 * 0.7);
  EXPECT_NEAR(test::local_residual(*f.joint, c)[12], 1e-3, 1e-15);
  EXPECT_NEAR(test::local_residual(*f.joint, d)[13], 0.7 * 1e-3, 1e-9);
}

TEST(Joint, ReferenceStateSatisfiesTheConstraintsAndConstraintRowsScale) {
  for (JointKind kind : {JointKind::spherical, JointKind::revolute, JointKind::prescribed,
                        JointKind::in_plane, JointKind::tilting}) {
    JointFixture f(kind, 40);
    State s = f.model.reference_state();
    EXPECT_NEAR(f.joint->angle(s), 0.0, 1e-14);
    s.frame.azimuth = -0.5;  // command theta_c = 0.2 at psi + psi_k = 0
    s.controls = Controls{0.0, 0.2, -0.1};
    const Eigen::VectorXd r = test::local_residual(*f.joint, s);
    const int m = Joint::equations(kind);
    // Position-level rows vanish except the prescribed angle row, l (0 - theta_c).
    const bool angle_row = kind == JointKind::prescribed || kind == JointKind::in_plane ||
                           kind == JointKind::tilting;
    for (int i = 0; i < m; ++i)
      EXPECT_NEAR(r[12 + i], angle_row && i == m - 1 ? -0.7 * 0.2 : 0.0, 1e-14) << "row " << i;
    // The dof map marks the multipliers' rows as the joint's constraint rows, and the
    // assembler's constraint scale multiplies those rows (residual and Jacobian) only. The
    // two free nodes and the multipliers number the global dofs as the local ones.
    const DofMap& dofs = f.model.dof_map();
    ASSERT_EQ(dofs.constraints().size(), 1u);
    EXPECT_EQ(dofs.constraints()[0].child, 1);
    for (int i = 0; i < 12 + m; ++i)
      EXPECT_EQ(dofs.constraint_row(i), i >= 12) << "dof " << i;
    const State t = f.random_state(41);
    Assembler assembler(f.model);
    SparseMatrix J1 = assembler.pattern(), J7 = assembler.pattern();
    Eigen::VectorXd r1(12 + m), r7(12 + m);
    assembler.assemble(t, {1.0, 0.0, 0.0}, r1, &J1);
    assembler.assemble(t, {1.0, 0.0, 0.0}, r7, &J7, 7.0);
    const Eigen::MatrixXd J = Eigen::MatrixXd(J1), Js = Eigen::MatrixXd(J7);
    EXPECT_LT(relative_error(Js.topRows(12), J.topRows(12)), 1e-15);
    EXPECT_LT(relative_error(Js.bottomRows(m), 7.0 * J.bottomRows(m)), 1e-15);
    EXPECT_LT((r7.head(12) - r1.head(12)).norm(), 1e-15 * (1.0 + r1.norm()));
    EXPECT_LT((r7.tail(m) - 7.0 * r1.tail(m)).norm(), 1e-15 * (1.0 + r1.norm()));
  }
}

// The hub node with the airframe's roll and pitch: its blocks at a tilted, moving state in
// a turning, accelerating frame.
// A hub node with every term on: translation and tilt supports, tilt inertia, and the
// airframe's mass below the hub; its state tilted and moving in a turning, accelerating frame.
struct HubNodeFixture {
  Model model;
  HubNodeFixture() {
    model.add_node(Node{});
    HubNodeProperties p;
    p.mass = 3.0;
    p.stiffness = 5.0;
    p.damping = 0.7;
    p.tilts = true;
    p.tilt_inertia = 2.0;
    p.tilt_stiffness = 4.0;
    p.tilt_damping = 0.9;
    p.centre_below_hub = 0.6;
    model.add_element(std::make_unique<HubNode>("hub", 0, p, Vec3::UnitZ()));
    model.finalize();
  }
  State random_state(unsigned seed) const {
    std::mt19937 g(seed);
    State s = model.reference_state();
    test::randomize(s.nodes[0], g, 0.1, 0.3);
    s.frame.omega = Vec3(0.0, 0.0, 2.0);
    s.frame.omega_dot = Vec3(0.0, 0.0, 0.4);
    return s;
  }
};

TEST(HubNode, JacobianBlocksMatchFiniteDifferences) {
  const HubNodeFixture f;
  for (unsigned seed = 80; seed < 83; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    test::expect_jacobians_match(f.model, f.random_state(seed), 1e-6, 1e-7);
  }
}

TEST(RigidBody, JacobianBlocksMatchFiniteDifferences) {
  // A lumped mass off its node with its own inertia, in a turning, accelerating frame.
  std::mt19937 g(90);
  Model model;
  model.add_node(Node{});
  RigidInertia body;
  body.mass = 2.0;
  body.offset = Vec3(0.1, -0.3, 0.2);
  body.inertia = Mat3(Vec3(0.5, 0.2, 0.3).asDiagonal()) - 2.0 * skew(body.offset) * skew(body.offset);
  model.add_element(std::make_unique<RigidBody>("mass", 0, body));
  model.finalize();
  State s = model.reference_state();
  test::randomize(s.nodes[0], g, 1.0, 1.0);
  s.frame.omega = Vec3(0.0, 0.0, 3.0);
  s.frame.omega_dot = Vec3(0.0, 0.0, 0.5);
  test::expect_jacobians_match(model, s, 1e-6, 1e-7);
}

TEST(RigidInertia, JacobianBlocksMatchFiniteDifferences) {
  // The inertia alone: a beam with zero stiffness isolates it.
  std::mt19937 g(7);
  BeamFixture f(7);
  State s = f.random_state(70, 0.3);
  const double h = 1e-6;
  const Eigen::MatrixXd C = test::local_jacobian(*f.beam, s, {0.0, 1.0, 0.0});
  EXPECT_LT(relative_error(C, test::fd_jacobian(*f.beam, s, 1, h)), 1e-7);
}

TEST(PointLoad, ResidualIsMinusTheScaledLoad) {
  Model model;
  Node n;
  model.add_node(n);
  PointLoad load("tip", 0, Vec3(1.0, 2.0, 3.0), Vec3(-4.0, 5.0, 6.0));
  State s = model.reference_state();
  s.load_factor = 0.5;
  const Eigen::VectorXd r = test::local_residual(load, s);
  EXPECT_DOUBLE_EQ(r[0], -0.5);
  EXPECT_DOUBLE_EQ(r[5], -3.0);
  EXPECT_EQ(test::local_jacobian(load, s, {1.0, 1.0, 1.0}).norm(), 0.0);
}

TEST(Assembly, AllocationCounterSeesEigenAllocations) {
  if (!COLIBRI_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation count unavailable under ASan";
  const long before = g_allocations.load();
  {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(100);  // malloc, not operator new
    EXPECT_EQ(v.sum(), 0.0);
  }
  EXPECT_GT(g_allocations.load() - before, 0);
}

TEST(Assembly, ResidualAndJacobianDoNotAllocate) {
  if (!COLIBRI_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation count unavailable under ASan";
  BeamFixture f(5);
  Assembler assembler(f.model);
  SparseMatrix J = assembler.pattern();
  Eigen::VectorXd r(f.model.dof_count());
  const State s = f.random_state(50, 0.1);
  assembler.assemble(s, {1.0, 0.5, 0.25}, r, &J);  // warm-up
  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) assembler.assemble(s, {1.0, 0.5, 0.25}, r, &J);
  EXPECT_EQ(g_allocations.load() - before, 0);
  // Joints (every kind, and a relief-valve damper), their constraint and acceleration-level
  // rows included; the hub node with the airframe's tilt.
  auto expect_no_allocation = [](const Model& model, const State& js, const std::string& what) {
    Assembler ja(model);
    SparseMatrix JJ = ja.pattern();
    Eigen::VectorXd rj(model.dof_count());
    JacobianCoefficients acc{0.0, 0.0, 1.0};
    acc.acceleration_constraints = true;
    ja.assemble(js, {1.0, 0.5, 0.25}, rj, &JJ);  // warm-up
    const long start = g_allocations.load();
    for (int k = 0; k < 10; ++k) {
      ja.assemble(js, {1.0, 0.5, 0.25}, rj, &JJ);
      ja.assemble(js, {1.0, 0.5, 0.25}, rj, &JJ, 7.0);  // constraint rows scaled
      ja.assemble(js, acc, rj, &JJ);
      ja.assemble(js, acc, rj, nullptr);
    }
    EXPECT_EQ(g_allocations.load() - start, 0) << what;
  };
  for (JointKind kind : {JointKind::spherical, JointKind::revolute, JointKind::prescribed,
                         JointKind::in_plane, JointKind::tilting}) {
    JointFixture jf(kind, 60);
    expect_no_allocation(jf.model, jf.random_state(61),
                         "joint kind " + std::to_string(static_cast<int>(kind)));
  }
  JointFixture relief(JointKind::revolute, 62, true);
  expect_no_allocation(relief.model, relief.random_state(63), "piecewise-linear damper");
  const HubNodeFixture hub;
  expect_no_allocation(hub.model, hub.random_state(64), "hub node");
  const BeamFixture damped(65, true);
  expect_no_allocation(damped.model, damped.random_state(66, 0.1), "beam with structural damping");
  // Assembled matrix equals the element's dense Jacobian (one element, no clamp).
  const Eigen::MatrixXd dense = test::local_jacobian(*f.beam, s, {1.0, 0.5, 0.25});
  EXPECT_LT((Eigen::MatrixXd(J) - dense).norm(), 1e-12 * dense.norm());
}
