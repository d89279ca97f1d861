// Rigid blades with strip aerodynamics (aero/rigid_blade_aerodynamics.hpp), rotor issue:
//  - The hover flap root of an articulated rigid blade (e = 0, nu = 1, quasi-steady, no
//    inflow at zero thrust, no tip loss, no cut-out) against
//    tests/data/rigid_flap_hover_eigen_closed_form.csv (copied from ../shared/benchmarks/):
//    beta'' + (gamma/8) beta' + beta = 0 (' = d/dpsi), gamma = rho a c R^4 / I, for Lock
//    numbers 2..16 within 1e-3, through case files read by the product's reader. The
//    airfoil is the closed form's: constant lift slope, no drag.
//  - The element's Jacobian (hinge angle, its rate, the uniform inflow) against central
//    differences, flap and lag hinges, with collective, forward flight and a moving blade.
//  - A hover with uniform momentum inflow: thrust against a fine midpoint integration of
//    the blade-element thrust of the coned rigid blade (20 Gauss stations: 1e-6; the inflow
//    angle varies fast inboard, where U_T < v_0) and against momentum theory.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/eigen_analysis.hpp"
#include "analysis/run_case.hpp"
#include "analysis/time_march.hpp"
#include "hover_cases.hpp"
#include "io/case_reader.hpp"
#include "io/reference_table.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "test_support.hpp"

using namespace colibri;

namespace {

constexpr double kR = 5.0, kMass = 60.0, kOmega = 30.0, kRho = 1.225;

// The airfoil as colibri reads it back from the C81 file (the file's fixed-width fields
// round the coefficients: its lift slope is kLiftSlope to about 3e-6).
const AirfoilTable& airfoil() {
  static const std::shared_ptr<const AirfoilTable> table = load_airfoil(test::airfoil_file(0.0));
  return *table;
}
double lift_slope() { return airfoil().evaluate(0.0, 0.0).dcl_dalpha; }

// A case file of N rigid flap blades (uniform rods, hinge on the shaft) whose chord makes
// the Lock number gamma.
std::string lock_case(double gamma, const std::string& analysis, const std::string& inflow,
                      double collective_deg, int stations) {
  const double I = kMass * kR * kR / 3.0;
  const double chord = gamma * I / (kRho * lift_slope() * std::pow(kR, 4));
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("colibri_lock_" + std::to_string(gamma) + analysis + inflow + ".yaml"))
                               .string();
  std::ofstream out(path);
  out.precision(17);
  out << "analysis: " << analysis << "\nomega: " << kOmega << "\n"
      << "rotor:\n  blades: 3\n  collective_deg: " << collective_deg << "\n"
      << "  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: " << kR << ", mass: " << kMass
      << "}\n"
      << "aerodynamics:\n  inflow: " << inflow << "\n  stations: " << stations << "\n"
      << "  air: {density: " << kRho << ", speed_of_sound: 340.0}\n"
      << "  sections:\n    - {r: 0.0, chord: " << chord << ", airfoil: " << test::airfoil_file(0.0)
      << "}\n"
      << "eigen: {modes: 8}\n";
  return path;
}

TEST(RigidBladeAero, LockNumberFlapRootMatchesTheClosedForm) {
  const auto table = read_reference_table("tests/data/rigid_flap_hover_eigen_closed_form.csv");
  ASSERT_EQ(table.size(), 8u);
  for (const auto& row : table) {
    const double gamma = row[0];
    const std::complex<double> expected(row[1], row[2]);
    const Results r = run_case(read_case(lock_case(gamma, "eigen", "none", 0.0, 4)), nullptr);
    ASSERT_EQ(r.points.size(), 1u);
    double best = 1e300;
    std::complex<double> found;
    for (const Mode& m : r.points[0].modes) {
      const std::complex<double> s(m.real / kOmega, m.imag / kOmega);
      if (std::abs(s - expected) < best) {
        best = std::abs(s - expected);
        found = s;
      }
    }
    std::printf("gamma %4.1f: s/Omega = %.6f %+.6fi, closed form %.6f %+.6fi\n", gamma,
                found.real(), found.imag(), expected.real(), expected.imag());
    // The table's 6 decimals, and 1e-3 of the root (the acceptance tolerance).
    EXPECT_LT(best, std::max(1e-3 * std::abs(expected), 2e-6)) << "gamma " << gamma;
    if (gamma < 16.0) {
      EXPECT_NEAR(found.real(), -gamma / 16.0, 1e-6);
      EXPECT_NEAR(found.imag(), std::sqrt(1.0 - gamma * gamma / 256.0), 1e-6);
    }
  }
}

TEST(RigidBladeAero, JacobianMatchesFiniteDifferences) {
  for (const char* hinge : {"flap", "lag"}) {
    CaseSpec spec = read_case(lock_case(8.0, "equilibrium", "uniform", 6.0, 5));
    spec.rotor.rigid_blade.hinge = hinge;
    spec.rotor.rigid_blade.hinge_offset = 0.4;
    spec.aero.forward_velocity = 25.0;
    spec.aero.shaft_tilt = 0.05;
    const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
    State s = operating_state(*rotor, rotor->case_point);
    for (size_t i = 0; i < s.scalars.size(); ++i)
      s.scalars[i] = ScalarState{0.05 - 0.03 * static_cast<double>(i), 0.4 - 0.2 * i, 0.0};
    s.scalars[static_cast<size_t>(rotor->inflow_state)].q = 6.0;
    s.frame = hub_motion(*rotor, kOmega, 0.7);
    int checked = 0;
    for (const auto& e : rotor->model.elements()) {
      if (e->label().find(".aero") == std::string::npos) continue;
      for (int block = 0; block < 2; ++block) {
        const JacobianCoefficients c{block == 0 ? 1.0 : 0.0, block == 1 ? 1.0 : 0.0, 0.0};
        const Eigen::MatrixXd J = test::local_jacobian(*e, s, c);
        const Eigen::MatrixXd J_fd = test::fd_jacobian(*e, s, block, 1e-6);
        EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-6 * J_fd.cwiseAbs().maxCoeff())
            << hinge << " " << e->label() << " block " << block << "\n"
            << J << "\n"
            << J_fd;
      }
      ++checked;
    }
    EXPECT_EQ(checked, 3);
  }
}

// Hover, uniform momentum inflow, collective 8 deg: the coned blade (flap angle beta) sees
// U_T = Omega s cos(beta), U_P = v_0 cos(beta) in its section plane and a lift normal to the
// flow, so that its thrust per blade along the shaft is, with phi = atan(U_P / U_T),
//   T_b = int rho c U / 2 cl U_T cos(beta) ds,  cl = a (theta - phi)   (no drag)
// and the momentum balance T = 2 rho A v_0^2. Both are integrated here by a fine midpoint
// rule at colibri's coning and inflow.
TEST(RigidBladeAero, HoverThrustMatchesBladeElementMomentum) {
  const Results r = run_case(read_case(lock_case(8.0, "equilibrium", "uniform", 8.0, 20)), nullptr);
  const Equilibrium& eq = r.points[0].equilibrium;
  ASSERT_TRUE(eq.converged);
  const double beta = eq.coning, v0 = eq.inflow;
  EXPECT_GT(beta, 0.01);
  const double I = kMass * kR * kR / 3.0;
  const double chord = 8.0 * I / (kRho * lift_slope() * std::pow(kR, 4));
  double T = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) * kR / n;
    // Section plane of the coned blade (lead t horizontal, normal n tilted by beta): the
    // speeds along t and n are Omega s cos(beta) and v_0 cos(beta).
    const double UT = kOmega * s * std::cos(beta), UP = v0 * std::cos(beta);
    const double U = std::hypot(UT, UP), phi = std::atan2(UP, UT);
    const double cl = airfoil().evaluate(8.0 * M_PI / 180.0 - phi, U / 340.0).cl;
    const double f_normal = 0.5 * kRho * chord * U * cl * UT;  // lift component normal to disc
    T += f_normal * std::cos(beta) * kR / n;
  }
  T *= 3.0;
  std::printf("thrust: colibri %.4f N, blade element %.4f N, momentum %.4f N; coning %.4f deg\n",
              eq.thrust, T, 2.0 * kRho * M_PI * kR * kR * v0 * v0, beta * 180.0 / M_PI);
  EXPECT_NEAR(eq.thrust / T, 1.0, 1e-6);
  EXPECT_NEAR(eq.thrust / (2.0 * kRho * M_PI * kR * kR * v0 * v0), 1.0, 1e-8);
}

}  // namespace

namespace {

// Swashplate cyclic pitch on articulated rigid blades in hover (e = 0, nu = 1, no inflow,
// linear drag-free airfoil): theta = theta_1c cos psi + theta_1s sin psi makes the flapping
// beta = beta_1c cos psi + beta_1s sin psi with beta_1c = -theta_1s, beta_1s = theta_1c
// (the 90 deg lag of a rotor flapping at resonance), whatever the Lock number. A time march
// through the case reader; harmonics of blade 1 (at psi = Omega t) over the last revolution.
TEST(RigidBladeAero, CyclicPitchTiltsTheDiscNinetyDegreesLater) {
  const double theta_1c = 1.0, theta_1s = 0.5;  // deg
  const double I = kMass * kR * kR / 3.0, gamma = 8.0;
  const double chord = gamma * I / (kRho * lift_slope() * std::pow(kR, 4));
  const int per_rev = 360, revs = 10;
  const double period = 2.0 * M_PI / kOmega;
  const std::string path =
      (std::filesystem::temp_directory_path() / "colibri_cyclic_march.yaml").string();
  {
    std::ofstream out(path);
    out.precision(17);
    out << "analysis: march\nspeed: {profile: constant, omega: " << kOmega << "}\n"
        << "march: {t_end: " << revs * period << ", dt: " << period / per_rev
        << ", rho_inf: 1.0, start: rest}\n"
        << "rotor:\n  blades: 3\n  cyclic_cos_deg: " << theta_1c << "\n  cyclic_sin_deg: "
        << theta_1s << "\n"
        << "  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: " << kR << ", mass: " << kMass
        << "}\n"
        << "aerodynamics:\n  inflow: none\n  stations: 6\n"
        << "  air: {density: " << kRho << ", speed_of_sound: 340.0}\n"
        << "  sections:\n    - {r: 0.0, chord: " << chord << ", airfoil: " << test::airfoil_file(0.0)
        << "}\n";
  }
  std::vector<double> t, beta;
  const MarchSummary m = run_march(read_case(path), nullptr, [&](const TimeRecord& r, int, int) {
    t.push_back(r.time);
    beta.push_back(r.coordinates[0]);  // blade 1's flap angle
  });
  ASSERT_TRUE(m.completed) << m.message;
  // Trapezoidal harmonics over the last revolution (the transient decays as
  // exp(-gamma/16 psi): 1e-14 after 9 revolutions).
  double c = 0.0, s = 0.0;
  const size_t last = beta.size() - 1, first = last - per_rev;
  for (size_t i = first; i < last; ++i) {
    const double psi = kOmega * t[i];
    c += beta[i] * std::cos(psi);
    s += beta[i] * std::sin(psi);
  }
  const double deg = 180.0 / M_PI;
  const double b1c = 2.0 * c / per_rev * deg, b1s = 2.0 * s / per_rev * deg;
  std::printf("cyclic theta_1c %.3f, theta_1s %.3f deg: flap beta_1c %.5f (closed form %.3f), "
              "beta_1s %.5f (%.3f) deg\n",
              theta_1c, theta_1s, b1c, -theta_1s, b1s, theta_1c);
  EXPECT_NEAR(b1c, -theta_1s, 2e-3 * theta_1c);
  EXPECT_NEAR(b1s, theta_1c, 2e-3 * theta_1c);
}

}  // namespace
