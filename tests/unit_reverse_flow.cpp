// Reverse flow, computed by hand (aerodynamics issue): a section at azimuth 270 deg
// (retreating side) at advance ratio mu = 0.8.
//   Omega = 10 rad/s, R = 10 m, V = mu Omega R = 80 m/s, no inflow; the section at r = 4 m
//   (r/R = 0.4 < mu: inside the reverse-flow circle), pitched theta = 10 deg nose up.
//   In the hub frame H at azimuth psi = 270 deg the freestream (80, 0, 0)_F reads
//   (0, 80, 0)_H; the blade's own motion is Omega x p = (0, 40, 0): the air meets the
//   section at u_H = (0, 80 - 40, 0) = (0, 40, 0), from the trailing edge.
//   Section frame S = Rx(theta): u_S = (0, 40 cos theta, -40 sin theta), so
//   alpha = atan2(u_S3, -u_S2) = -(180 - 10) deg = -170 deg, Mach = 40/340.
//   Drag along the air's motion: +y_H; lift normal to it, along (air direction) x (span)
//   = y x x = -z_H: for a positive cl at -170 deg (a flat plate's sin 2 alpha) the
//   section is pushed DOWN, the known reverse-flow result for positive pitch.
//   F_H = 1/2 rho U^2 c (cd y - cl z) per unit span.
#include <gtest/gtest.h>

#include "rotor/operating_point.hpp"
#include "aero/strip_aerodynamics.hpp"
#include "aero_support.hpp"
#include "rotor/rotor_model.hpp"
#include "test_support.hpp"

using namespace colibri;

TEST(ReverseFlow, RetreatingSectionAtMu08SeesTheHandComputedAngleAndLoads) {
  const double Omega = 10.0, R = 10.0, mu = 0.8, r = 4.0, theta = 10.0 * M_PI / 180.0;
  const double rho = 1.2, a = 340.0, chord = 0.5;
  auto foil = test::smooth_airfoil(1.0);
  auto env = std::make_shared<RotorAeroEnvironment>();
  env->density = rho;
  env->speed_of_sound = a;
  env->tip_radius = R;
  env->inflow = InflowModel::none;
  RotorModel rotor;
  std::array<int, 3> nodes;
  for (int i = 0; i < 3; ++i) {
    Node n;
    n.x0 = Vec3(r - 0.5 + 0.5 * i, 0.0, 0.0);
    n.R0 = exp_so3(theta * Vec3::UnitX());
    nodes[static_cast<size_t>(i)] = rotor.model.add_node(n);
  }
  AeroStation st;
  st.xi = 0.0;
  st.weight = 1.0;
  st.owner = 1;
  st.chord = chord;
  st.radius = r;
  st.airfoil = foil.get();
  auto strip = std::make_unique<StripAerodynamics>(
      "strip", nodes, 0.5, std::vector<AeroStation>{st}, env, std::vector<int>{});
  const StripAerodynamics& e = *strip;
  rotor.model.add_element(std::move(strip));
  rotor.model.finalize();
  rotor.case_point.flight.forward_velocity = mu * Omega * R;

  State s = operating_state(rotor, rotor.case_point);
  s.frame = hub_motion(rotor, Omega, 1.5 * M_PI);  // azimuth 270 deg
  EXPECT_NEAR(s.frame.air_velocity.y(), 80.0, 1e-12);

  const std::vector<StationResult> out = e.evaluate(s);
  ASSERT_EQ(out.size(), 1u);
  const double alpha = -170.0 * M_PI / 180.0, U = 40.0, mach = U / a;
  EXPECT_NEAR(out[0].alpha, alpha, 1e-12);
  EXPECT_NEAR(out[0].mach, mach, 1e-12);
  // The smooth test airfoil (aero_support.hpp); -170 deg is a table node and the Mach
  // dependence is linear, so the table reproduces these exactly.
  const double cl = M_PI * std::sin(2.0 * alpha) * (1.0 + 0.3 * mach);
  const double cd = 0.01 + 0.02 * mach + 1.2 * std::sin(alpha) * std::sin(alpha);
  ASSERT_GT(cl, 0.0);
  const double q = 0.5 * rho * U * U;
  const Vec3 F = q * chord * Vec3(0.0, cd, -cl);
  EXPECT_LT((out[0].force - F).norm(), 1e-10 * F.norm()) << out[0].force.transpose();
  EXPECT_LT(out[0].force.z(), 0.0) << "positive pitch in reverse flow pushes the blade down";
  // The residual carries the same load on the owning node (r = -F).
  const Eigen::VectorXd res = test::local_residual(e, s);
  EXPECT_LT((res.segment<3>(6) + F).norm(), 1e-10 * F.norm());
}
