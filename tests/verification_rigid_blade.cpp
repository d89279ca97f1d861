// A rigid uniform blade on a hinge at offset e (rotor issue, first acceptance point):
// flap and lag natural frequencies from the eigen analysis of the hinged rigid blade in
// the rotating frame, against the closed form nu_beta^2 = 1 + (3/2) e/(1 - e),
// nu_zeta^2 = (3/2) e/(1 - e) (lengths / R) and its table
// tests/data/rigid_blade_hinge_offset_closed_form.csv (copied from
// ../shared/benchmarks/, 6 decimals). Also: the element's Jacobian (stiffness, damping,
// mass) against finite differences with a moving hub frame, and the time march of a free
// flap oscillation at the eigen frequency.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/eigen_analysis.hpp"
#include "io/reference_table.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "solve/generalized_alpha.hpp"
#include "structure/hinged_rigid_blade.hpp"
#include "test_support.hpp"

using namespace colibri;

namespace {

constexpr double kRadius = 5.0, kOmega = 10.0, kMassPerLength = 12.0;

struct RigidRotor {
  RotorModel rotor;
  const HingedRigidBlade* blade = nullptr;
  RigidRotor(double e_over_R, HingedRigidBlade::Hinge hinge, double spring = 0.0,
             double damper = 0.0) {
    Scalar angle;
    angle.label = "blade1.hinge";
    angle.unit = "rad";
    angle.second_order = true;
    const int k = rotor.model.add_scalar(angle);
    const double e = e_over_R * kRadius;
    RigidBladeProperties p = RigidBladeProperties::uniform_rod(kMassPerLength, kRadius - e, e);
    p.spring = spring;
    p.damper = damper;
    auto element = std::make_unique<HingedRigidBlade>("blade1", k, 0.3, hinge, p);
    blade = element.get();
    rotor.model.add_element(std::move(element));
    rotor.model.finalize();
  }
  // Eigen analysis about beta = 0 at Omega: the |s| / Omega of the first mode.
  double frequency_per_rev() const {
    State s = operating_state(rotor, rotor.case_point);
    s.frame = hub_motion(rotor, kOmega);
    Assembler assembler(rotor.model);
    EigenSpec e;
    e.modes = 1;
    const std::vector<Mode> modes = eigen_modes(rotor, s, linearize(assembler, s), e);
    return modes.empty() ? -1.0 : modes[0].frequency / kOmega;
  }
};

TEST(RigidBlade, FlapAndLagFrequenciesMatchTheClosedForm) {
  // Columns: e_over_R, nu_beta, nu_beta_sq, nu_zeta, nu_zeta_sq.
  const auto table = read_reference_table("tests/data/rigid_blade_hinge_offset_closed_form.csv");
  ASSERT_GE(table.size(), 10u);
  for (const std::vector<double>& row : table) {
    const double e = row[0];
    const double flap = RigidRotor(e, HingedRigidBlade::Hinge::flap).frequency_per_rev();
    const double closed_flap = std::sqrt(1.0 + 1.5 * e / (1.0 - e));
    EXPECT_NEAR(flap / closed_flap, 1.0, 1e-9) << "e/R = " << e;
    EXPECT_NEAR(flap, row[1], 6e-7) << "e/R = " << e;  // table rounding
    if (e == 0.0) continue;  // a lag hinge on the shaft has no restoring moment
    const double lag = RigidRotor(e, HingedRigidBlade::Hinge::lag).frequency_per_rev();
    const double closed_lag = std::sqrt(1.5 * e / (1.0 - e));
    EXPECT_NEAR(lag / closed_lag, 1.0, 1e-9) << "e/R = " << e;
    EXPECT_NEAR(lag, row[3], 6e-7) << "e/R = " << e;
  }
}

TEST(RigidBlade, HingeSpringAddsToTheCentrifugalStiffness) {
  const double e = 0.05, L = kRadius * (1 - e);
  const double I = kMassPerLength * L * L * L / 3.0, K = 0.3 * I * kOmega * kOmega;
  const double lag = RigidRotor(e, HingedRigidBlade::Hinge::lag, K).frequency_per_rev();
  EXPECT_NEAR(lag / std::sqrt(1.5 * e / (1.0 - e) + 0.3), 1.0, 1e-9);
}

TEST(RigidBlade, JacobianMatchesFiniteDifferences) {
  for (HingedRigidBlade::Hinge hinge :
       {HingedRigidBlade::Hinge::flap, HingedRigidBlade::Hinge::lag}) {
    const RigidRotor r(0.07, hinge, 1234.0, 56.0);
    State s = operating_state(r.rotor, r.rotor.case_point);
    s.scalars[0] = ScalarState{0.31, -0.7, 2.1};
    s.frame.omega = Vec3(0.2, -0.1, 9.0);
    s.frame.omega_dot = Vec3(0.05, 0.3, -1.2);
    s.frame.acceleration = Vec3(1.5, -2.0, 0.7);
    for (int block = 0; block < 3; ++block) {
      JacobianCoefficients c{block == 0 ? 1.0 : 0.0, block == 1 ? 1.0 : 0.0,
                             block == 2 ? 1.0 : 0.0};
      const Eigen::MatrixXd J = test::local_jacobian(*r.blade, s, c);
      const Eigen::MatrixXd J_fd = test::fd_jacobian(*r.blade, s, block, 1e-6);
      EXPECT_NEAR(J(0, 0), J_fd(0, 0), 1e-7 * std::max(1.0, std::abs(J_fd(0, 0))))
          << "block " << block;
    }
  }
}

TEST(RigidBlade, FreeFlapOscillationMarchesAtTheEigenFrequency) {
  const RigidRotor r(0.05, HingedRigidBlade::Hinge::flap);
  const double nu = r.frequency_per_rev(), period = 2.0 * M_PI / (nu * kOmega);
  State s = operating_state(r.rotor, r.rotor.case_point);
  s.scalars[0].v = 0.01;  // a small flap rate
  FunctionSchedule data;
  data.frame = [&r](double t) { return hub_motion(r.rotor, kOmega, kOmega * t); };
  data.load_factor = [](double) { return 1.0; };
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  GeneralizedAlpha integrator(r.rotor.model, opt);
  ASSERT_TRUE(integrator.initialize(s, data));
  // Upward zero crossings of beta: the first and the fifth give four periods.
  const double h = period / 400.0;
  std::vector<double> crossings;
  double previous = s.scalars[0].q;
  while (crossings.size() < 5 && s.time < 6.0 * period) {
    ASSERT_TRUE(integrator.step(s, h, data).converged);
    const double now = s.scalars[0].q;
    if (previous < 0.0 && now >= 0.0)
      crossings.push_back(s.time - h * now / (now - previous));  // linear interpolation
    previous = now;
  }
  ASSERT_EQ(crossings.size(), 5u);
  EXPECT_NEAR((crossings[4] - crossings[0]) / (4.0 * period), 1.0, 1e-4);
}

}  // namespace
