// Elastic blades on hinges (rotor.blade.hinges: revolute joints with Lagrange multipliers):
// - an articulated stiff blade (flap and lag hinges at offset e) flaps and lags at the rigid
//   blade's closed form, nu_beta^2 = 1 + 3e/(2(R - e)), nu_zeta^2 = 3e/(2(R - e)), within
//   2e-5 for e/R = 0.01..0.3 (tests/data/rigid_blade_hinge_offset_closed_form.csv; measured
//   4.7e-6, the blade's flexibility and the table's 6 decimals);
// - a hinge spring adds K / I to nu^2, a lag damper gives Re s = -C / (2 I);
// - a pitch bearing's pitch-link stiffness acts in series with the blade's torsion;
// - prescribed pitch follows the swashplate (theta_1c, theta_1s) through a time march;
// - cyclic pitch through the pitch bearings of elastic blades hinged on the shaft tilts the
//   disc 90 deg later, beta_1c = -theta_1s, beta_1s = theta_1c, as for rigid blades (linear
//   theory; measured within 2e-3 of theta_1c with a stiff blade and a linear airfoil);
// - the free flap vibration of the hinged blade in a time march has the eigen frequency;
// - a swept tip (a welded kink): a flap tip force twists the blade by the torque of its
//   offset, -P l sin(sweep) s_k / GJ, within 1e-5 (measured 3e-7);
// - the iteration matrix of the time integrator stays conditioned as h shrinks (the
//   constraint rows scaled by 1 / (h^2 beta')): measured 3e3 -> 2.7e2 for h = 1e-2 -> 1e-5,
//   where unscaled it degrades as h^-2 (1.2e8 -> 6.4e12).
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analysis/time_march.hpp"
#include "beam_cases.hpp"
#include "time_response.hpp"
#include "hover_cases.hpp"
#include "io/case_reader.hpp"
#include "io/reference_table.hpp"
#include "model/assembly.hpp"
#include "solve/generalized_alpha.hpp"
#include "structure/joint.hpp"

using namespace colibri;

namespace {

constexpr double kRadius = 10.0, kMass = 10.0, kOmega = 10.0;

// A stiff uniform blade of radius kRadius with its root (and hinges) at e R.
CaseSpec hinged_case(double e_over_R, const std::vector<HingeSpec>& hinges, int elements = 8) {
  test::UniformBeam b;
  b.length = kRadius * (1.0 - e_over_R);
  b.mass = kMass;
  b.EA = b.GA = 1e11;
  b.EI_flap = b.EI_lag = 1e9;
  b.GJ = 1e8;
  b.inertia_polar = 1e-3;
  b.elements = elements;
  CaseSpec spec = test::uniform_case(b);
  spec.rotor.hub_radius = e_over_R * kRadius;
  spec.rotor.blade.hinges = hinges;
  return spec;
}

HingeSpec hinge(const std::string& type, double spring = 0.0, double damper = 0.0) {
  HingeSpec h;
  h.type = type;
  h.spring = spring;
  h.damper = damper;
  return h;
}

}  // namespace

TEST(ArticulatedBlade, FlapAndLagFrequenciesMatchTheRigidBladeClosedForm) {
  const auto table = read_reference_table("tests/data/rigid_blade_hinge_offset_closed_form.csv");
  ASSERT_GE(table.size(), 10u);
  double worst = 0.0;
  for (const std::vector<double>& row : table) {
    const double e = row[0];
    if (e == 0.0 || e > 0.3) continue;
    const test::Solved s =
        test::solve(hinged_case(e, {hinge("flap"), hinge("lag")}), kOmega, 4, 1.0);
    ASSERT_TRUE(s.status.converged) << s.status.message;
    const Mode* flap = test::first_mode(s.modes, "flap");
    const Mode* lag = test::first_mode(s.modes, "lag");
    ASSERT_NE(flap, nullptr);
    ASSERT_NE(lag, nullptr);
    const double nu_f = flap->frequency / kOmega, nu_l = lag->frequency / kOmega;
    EXPECT_NEAR(nu_f / std::sqrt(1.0 + 1.5 * e / (1.0 - e)), 1.0, 2e-5) << "e/R = " << e;
    EXPECT_NEAR(nu_l / std::sqrt(1.5 * e / (1.0 - e)), 1.0, 2e-5) << "e/R = " << e;
    EXPECT_NEAR(nu_f, row[1], 2e-5 * row[1]) << "e/R = " << e;
    EXPECT_NEAR(nu_l, row[3], 2e-5 * row[3]) << "e/R = " << e;
    EXPECT_LT(std::abs(flap->damping_ratio), 1e-8);
    worst = std::max({worst, std::abs(nu_f / row[1] - 1.0), std::abs(nu_l / row[3] - 1.0)});
  }
  std::printf("articulated stiff blade vs rigid closed form: largest relative error %.2e\n",
              worst);
}

TEST(ArticulatedBlade, HingeSpringAndLagDamper) {
  const double e = 0.05, L = kRadius * (1.0 - e);
  const double I = kMass * L * L * L / 3.0, S = kMass * L * L / 2.0;
  const double K = 0.3 * I * kOmega * kOmega, C = 0.1 * I * kOmega;
  const test::Solved s =
      test::solve(hinged_case(e, {hinge("flap", K), hinge("lag", 0.0, C)}), kOmega, 4, 1.0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Mode* flap = test::first_mode(s.modes, "flap");
  const Mode* lag = test::first_mode(s.modes, "lag");
  ASSERT_NE(flap, nullptr);
  ASSERT_NE(lag, nullptr);
  const double nu_f2 = 1.0 + e * kRadius * S / I + K / (I * kOmega * kOmega);
  EXPECT_NEAR(flap->frequency / (kOmega * std::sqrt(nu_f2)), 1.0, 2e-4);
  // Lag: I s^2 + C s + e R S Omega^2 = 0.
  const double w2 = e * kRadius * S * kOmega * kOmega / I;
  EXPECT_NEAR(lag->real / (-C / (2.0 * I)), 1.0, 2e-4);
  EXPECT_NEAR(lag->imag / std::sqrt(w2 - C * C / (4.0 * I * I)), 1.0, 2e-4);
}

TEST(ArticulatedBlade, PiecewiseLinearHingeSpringPastItsKnee) {
  // A flap hinge spring that stiffens past 2 deg (1e4 N m/rad, then 1e5: a flap stop),
  // at rest, under a tip force F = 100 N up (fixed in the blade's root frame) at L from the
  // hinge: M_s(beta) = F L cos(beta), solved here by Newton; the stiff blade adds nothing
  // to the hinge angle (its bending is below 1e-8 of it).
  HingeSpec flap = hinge("flap", 1e4);
  flap.spring_law = "piecewise_linear";
  flap.spring_knee = 2.0 * M_PI / 180.0;
  flap.spring_post_knee = 1e5;
  CaseSpec spec = hinged_case(0.05, {flap}, 6);
  const double L = spec.rotor.blade.length, F = 100.0;
  LoadSpec load;
  load.r = L;
  load.force = Vec3(0.0, 0.0, F);
  spec.loads.push_back(load);
  const test::Solved s = test::solve(spec, 0.0, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const double beta = s.rotor->blades[0].hinges[0]->angle(s.state);
  double b = 0.0;
  for (int i = 0; i < 50; ++i) {  // k_2 (b - b_k) + k b_k = F L cos b beyond the knee
    const double r = flap.spring * flap.spring_knee + flap.spring_post_knee * (b - flap.spring_knee) -
                     F * L * std::cos(b);
    b -= r / (flap.spring_post_knee + F * L * std::sin(b));
  }
  std::printf("stiffening flap spring: hinge angle %.9f deg, closed form %.9f deg (linear "
              "spring: %.3f deg)\n",
              beta * 180.0 / M_PI, b * 180.0 / M_PI, F * L / flap.spring * 180.0 / M_PI);
  ASSERT_GT(b, flap.spring_knee);
  EXPECT_NEAR(beta / b, 1.0, 1e-6);
}

TEST(PitchBearing, PitchLinkStiffnessActsInSeriesWithTorsion) {
  // Non-rotating, a tip moment M about the span: tip twist M / k + M L / GJ.
  const double k = 2e5, M = 50.0;
  CaseSpec spec = hinged_case(0.1, {hinge("pitch", k)});
  LoadSpec load;
  load.r = spec.rotor.blade.length;
  load.moment = Vec3(M, 0.0, 0.0);
  spec.loads.push_back(load);
  const test::Solved s = test::solve(spec, 0.0, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const BladeNodes& blade = s.rotor->blades[0];
  const Mat3 R = s.state.nodes[static_cast<size_t>(blade.nodes.back())].R *
                 s.rotor->model.nodes()[static_cast<size_t>(blade.nodes.back())].R0.transpose();
  const double twist = std::atan2(R(2, 1), R(1, 1));
  const double expected = M / k + M * spec.rotor.blade.length / 1e8;
  EXPECT_NEAR(twist / expected, 1.0, 1e-6);
  ASSERT_EQ(blade.hinges.size(), 1u);
  EXPECT_NEAR(blade.hinges[0]->angle(s.state) / (M / k), 1.0, 1e-6);
}

TEST(PitchBearing, PrescribedPitchFollowsTheSwashplateInAMarch) {
  HingeSpec pitch = hinge("pitch");
  pitch.control = "prescribed";
  CaseSpec spec = hinged_case(0.1, {hinge("flap"), pitch}, 4);
  spec.rotor.cyclic_cos = 2.0 * M_PI / 180.0;
  spec.rotor.cyclic_sin = 1.0 * M_PI / 180.0;
  test::Solved s = test::solve(spec, kOmega, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  GeneralizedAlphaOptions opt;
  GeneralizedAlpha integrator(s.rotor->model, opt);
  FunctionSchedule data;
  const RotorModel& rotor = *s.rotor;
  data.frame = [&rotor](double t) { return hub_motion(rotor, kOmega, kOmega * t); };
  data.load_factor = [](double) { return 1.0; };
  State state = s.state;
  ASSERT_TRUE(integrator.initialize(state, data));
  const Joint& bearing = *rotor.blades[0].hinges[1];
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const StepStatus st = integrator.step(state, 2.0 * M_PI / kOmega / 100.0, data);
    ASSERT_TRUE(st.converged) << st.message;
    const double psi = state.frame.azimuth;
    const double theta = spec.rotor.cyclic_cos * std::cos(psi) + spec.rotor.cyclic_sin * std::sin(psi);
    worst = std::max(worst, std::abs(bearing.angle(state) - theta));
  }
  EXPECT_LT(worst, 1e-9) << "largest pitch error over two revolutions [rad]";
}

TEST(ArticulatedBlade, FreeFlapVibrationInAMarchHasTheEigenFrequency) {
  const test::Solved s = test::solve(hinged_case(0.05, {hinge("flap")}, 4), kOmega, 3, 1.0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Mode* flap = test::first_mode(s.modes, "flap");
  ASSERT_NE(flap, nullptr);
  const Model& model = s.rotor->model;
  const int tip = s.rotor->blades[0].nodes.back();
  // Start on the mode (real, phase-aligned), 1 mm at the tip.
  const std::complex<double> phase(flap->shape_real(tip, 2), flap->shape_imag(tip, 2));
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.dof_count());
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    for (int j = 0; j < 6; ++j)
      dq[k + j] = 1e-3 * (std::complex<double>(flap->shape_real(static_cast<Eigen::Index>(i), j),
                                               flap->shape_imag(static_cast<Eigen::Index>(i), j)) /
                          phase)
                             .real();
  }
  State state = s.state;
  const double z0 = state.nodes[static_cast<size_t>(tip)].x.z();
  model.retract(state, dq);
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  GeneralizedAlpha integrator(model, opt);
  FunctionSchedule data;
  const RotorModel& rotor = *s.rotor;
  data.frame = [&rotor](double) { return hub_motion(rotor, kOmega); };
  data.load_factor = [](double) { return 0.0; };
  ASSERT_TRUE(integrator.initialize(state, data));
  const double h = 2.0 * M_PI / flap->frequency / 400.0;
  const test::CrossingFrequency fit = test::crossing_frequency(
      integrator, state, data, h, 2400,
      [tip, z0](const State& st) { return st.nodes[static_cast<size_t>(tip)].x.z() - z0; });
  ASSERT_TRUE(fit.ok) << fit.message;
  ASSERT_GE(fit.crossings, 8);
  const double measured = fit.frequency;
  EXPECT_NEAR(measured / flap->frequency - 1.0, 0.0, 1e-4)
      << "eigen " << flap->frequency << " rad/s, time response " << measured << " rad/s";
}

TEST(GeneralizedAlpha, ConstraintScalingKeepsTheIterationMatrixConditioned) {
  // A soft blade on one flap hinge: every node has mass, nothing else stiffens the matrix.
  test::UniformBeam b;
  b.length = 5.0;
  b.mass = 10.0;
  b.EA = b.GA = 1e6;
  b.EI_flap = b.EI_lag = b.GJ = 1e4;
  b.inertia_polar = b.inertia_flap = b.inertia_lag = 0.1;
  b.elements = 2;
  CaseSpec spec = test::uniform_case(b);
  spec.rotor.hub_radius = 0.5;
  spec.rotor.blade.hinges = {hinge("flap")};
  const test::Solved s = test::solve(spec, kOmega, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  Assembler assembler(s.rotor->model);
  SparseMatrix J = assembler.pattern();
  Eigen::VectorXd r(J.rows());
  State state = s.state;
  state.frame = hub_motion(*s.rotor, kOmega);
  std::vector<double> scaled, unscaled;
  for (double h : {1e-2, 1e-3, 1e-4, 1e-5}) {
    for (bool scale : {true, false}) {
      // The integrator's coefficients at rho_inf = 1 (beta' = 1/4, gamma' = 1/2).
      const JacobianCoefficients c{0.25 * h * h, 0.5 * h, 1.0, 1.0, 2.0 / h};
      assembler.assemble(state, c, r, &J, scale ? 1.0 / c.stiffness : 1.0);
      const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(J)).singularValues();
      (scale ? scaled : unscaled).push_back(sv[0] / sv[sv.size() - 1]);
    }
  }
  std::printf("iteration matrix condition, h = 1e-2..1e-5: scaled %.2e %.2e %.2e %.2e, "
              "unscaled %.2e %.2e %.2e %.2e\n",
              scaled[0], scaled[1], scaled[2], scaled[3], unscaled[0], unscaled[1], unscaled[2],
              unscaled[3]);
  EXPECT_LT(scaled[3] / scaled[0], 10.0);
  EXPECT_GT(unscaled[3] / unscaled[0], 1e4);
}

TEST(PitchBearing, CyclicThroughThePitchLinksTiltsTheDiscNinetyDegreesLater) {
  // The rotor of verification_rigid_blade_aero's cyclic test (3 blades of 5 m and 60 kg on
  // flap hinges on the shaft, Lock number 8, linear drag-free airfoil, no inflow) made of
  // stiff elastic blades with a pitch bearing and a stiff pitch link, through a case file.
  const double R = 5.0, mass = 60.0, Omega = 30.0, rho = 1.225, gamma = 8.0;
  const double theta_1c = 1.0, theta_1s = 0.5;  // deg
  const double I = mass * R * R / 3.0;
  const double chord = gamma * I / (rho * test::kLiftSlope * std::pow(R, 4));
  const int per_rev = 200, revs = 10;
  const double period = 2.0 * M_PI / Omega;
  const std::string path =
      (std::filesystem::temp_directory_path() / "colibri_elastic_cyclic_march.yaml").string();
  {
    std::ofstream out(path);
    out.precision(17);
    out << "analysis: march\nspeed: {profile: constant, omega: " << Omega << "}\n"
        << "march: {t_end: " << revs * period << ", dt: " << period / per_rev
        << ", rho_inf: 0.9, start: rest}\n"
        << "rotor:\n  blades: 3\n  cyclic_cos_deg: " << theta_1c << "\n  cyclic_sin_deg: "
        << theta_1s << "\n"
        << "  blade:\n    length: " << R << "\n    elements: 6\n"
        << "    hinges:\n      - {type: flap, station: 0.0}\n"
        << "      - {type: pitch, station: 0.0, spring: 1.0e7}\n"
        << "    sections:\n      - {EA: 1.0e10, GA_lag: 1.0e10, GA_flap: 1.0e10, GJ: 1.0e7, "
        << "EI_flap: 1.0e8, EI_lag: 1.0e8, mass: " << mass / R << ", inertia_polar: 0.01}\n"
        << "aerodynamics:\n  inflow: none\n  stations: 2\n"
        << "  air: {density: " << rho << ", speed_of_sound: 340.0}\n"
        << "  sections:\n    - {r: 0.0, chord: " << chord << ", airfoil: "
        << test::airfoil_file(0.0) << "}\n";
  }
  std::vector<double> t, beta;
  int angle = -1;
  const MarchSummary m = run_march(
      read_case(path),
      [&](const std::vector<std::vector<int>>&, const std::vector<std::string>& labels) {
        for (size_t i = 0; i < labels.size(); ++i)
          if (labels[i] == "blade1.flap_hinge.angle") angle = static_cast<int>(i);
      },
      [&](const TimeRecord& r, int, int) {
        t.push_back(r.time);
        beta.push_back(r.coordinates[angle]);
      });
  ASSERT_TRUE(m.completed) << m.message;
  ASSERT_GE(angle, 0);
  double c = 0.0, s = 0.0;
  const size_t last = beta.size() - 1, first = last - per_rev;
  for (size_t i = first; i < last; ++i) {
    const double psi = Omega * t[i];
    c += beta[i] * std::cos(psi);
    s += beta[i] * std::sin(psi);
  }
  const double deg = 180.0 / M_PI;
  const double b1c = 2.0 * c / per_rev * deg, b1s = 2.0 * s / per_rev * deg;
  std::printf("elastic blades, cyclic theta_1c %.3f, theta_1s %.3f deg through the pitch links: "
              "beta_1c %.5f (rigid theory %.3f), beta_1s %.5f (%.3f) deg\n",
              theta_1c, theta_1s, b1c, -theta_1s, b1s, theta_1c);
  EXPECT_NEAR(b1c, -theta_1s, 2e-3 * theta_1c);
  EXPECT_NEAR(b1s, theta_1c, 2e-3 * theta_1c);
}

TEST(EigenAnalysis, IdenticalBladesInVacuumGiveTheSingleBladeRootsRepeated) {
  // Four uncoupled identical articulated blades: every single-blade root four times (the
  // blades are solved apart; together, Krylov-Schur's Schur reordering failed on the
  // exactly repeated roots).
  CaseSpec one = hinged_case(0.05, {hinge("flap"), hinge("lag", 0.0, 2e3)}, 6);
  CaseSpec four = one;
  four.rotor.blades = 4;
  const test::Solved a = test::solve(one, kOmega, 3, 1.0);
  const test::Solved b = test::solve(four, kOmega, 12, 1.0);
  ASSERT_TRUE(a.status.converged && b.status.converged);
  ASSERT_EQ(a.modes.size(), 3u);
  ASSERT_EQ(b.modes.size(), 12u);
  for (size_t i = 0; i < 12; ++i) {
    const Mode& m = b.modes[i];
    const Mode& ref = a.modes[i / 4];
    EXPECT_NEAR(m.real, ref.real, 1e-6 * ref.frequency) << "mode " << i;  // equilibria to Newton tolerance
    EXPECT_NEAR(m.imag, ref.imag, 1e-6 * ref.frequency) << "mode " << i;
    EXPECT_EQ(m.label, ref.label) << "mode " << i;
  }
}

TEST(SweptTip, SpuriousDampingOfTheFiniteVolumeBeamFallsWithTheElementSizeSquared) {
  // cases/swept_tip_fan_plot.yaml at 12 rad/s in vacuum: a conservative structure, neutral,
  // but the finite-volume beam is not variational (slightly non-symmetric stiffness): the
  // coupled swept blade's roots get damping ratios of either sign that fall as h^2
  // (measured on the largest: 1.01e-5, 2.54e-6, 6.34e-7 for 10, 20, 40 elements).
  CaseSpec spec = read_case("cases/swept_tip_fan_plot.yaml");
  double previous = 0.0;
  for (int elements : {10, 20, 40}) {
    spec.rotor.blade.elements = elements;
    const test::Solved s = test::solve(spec, 12.0, 10, 1.0);
    ASSERT_TRUE(s.status.converged);
    double largest = 0.0;
    for (const Mode& m : s.modes) largest = std::max(largest, std::abs(m.damping_ratio));
    std::printf("swept tip, %d elements: largest |damping ratio| %.3e\n", elements, largest);
    EXPECT_LT(largest, 1.5e-5 * std::pow(10.0 / elements, 2));
    if (previous > 0.0) {
      EXPECT_NEAR(previous / largest, 4.0, 0.4);  // second order
    }
    previous = largest;
  }
}

TEST(SphericalBearing, LinearizesLikeFlapLagAndPitchHingesAtOnePoint) {
  // A spherical hinge (flap and lag free, the pitch through the pitch link about the span)
  // and the stacked flap, lag and pitch hinges at the same station differ only at second
  // order in the angles: the same roots about the undeflected equilibrium in vacuum.
  const double link = 5e4;  // N m/rad
  const CaseSpec stacked =
      hinged_case(0.05, {hinge("flap"), hinge("lag"), hinge("pitch", link)}, 6);
  const CaseSpec spherical = hinged_case(0.05, {hinge("spherical", link)}, 6);
  const test::Solved a = test::solve(stacked, kOmega, 6, 1.0);
  const test::Solved b = test::solve(spherical, kOmega, 6, 1.0);
  ASSERT_TRUE(a.status.converged && b.status.converged);
  ASSERT_EQ(a.modes.size(), 6u);
  ASSERT_EQ(b.modes.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    std::printf("mode %zu: stacked %.10f, spherical %.10f rad/s (%s)\n", i, a.modes[i].frequency,
                b.modes[i].frequency, a.modes[i].label.c_str());
    // Equilibria to Newton's tolerance: measured 7e-8.
    EXPECT_NEAR(b.modes[i].frequency / a.modes[i].frequency, 1.0, 1e-6) << "mode " << i;
    EXPECT_EQ(b.modes[i].label, a.modes[i].label) << "mode " << i;
  }
  bool pitch = false;  // the pitch mode, on the link
  for (const Mode& m : b.modes) pitch = pitch || m.label == "torsion";
  EXPECT_TRUE(pitch);
}

TEST(SweptTip, FlapLoadOnASweptTipTwistsTheBlade) {
  // Tip swept 30 deg aft from 8 m on a 10 m blade (a welded kink): a flap tip force P acts
  // at 2 sin 30 = 1 m behind the inboard line, a torque -P (1 m) on it: the kink twists by
  // -P s_k / GJ (nose down), and the tip sits 1 m aft and 0.268 m short of the span.
  test::UniformBeam b;
  b.length = 10.0;
  b.elements = 10;
  b.EA = b.GA = 1e10;
  b.EI_flap = b.EI_lag = 1e7;
  b.GJ = 1e5;
  CaseSpec spec = test::uniform_case(b);
  spec.rotor.blade.kink_station = 8.0;
  spec.rotor.blade.sweep = M_PI / 6.0;
  const double P = 10.0;
  LoadSpec load;
  load.r = b.length;
  load.force = Vec3(0.0, 0.0, P);
  spec.loads.push_back(load);
  const test::Solved s = test::solve(spec, 0.0, 0);
  ASSERT_TRUE(s.status.converged) << s.status.message;
  const Model& model = s.rotor->model;
  const int tip = s.rotor->blades[0].nodes.back();
  const Vec3 tip0 = model.nodes()[static_cast<size_t>(tip)].x0;
  EXPECT_NEAR(tip0.x(), 8.0 + 2.0 * std::cos(M_PI / 6.0), 1e-12);
  EXPECT_NEAR(tip0.y(), -1.0, 1e-12);
  // The inboard node at the kink (the one before the weld).
  int kink = -1;
  for (size_t i = 0; i < model.nodes().size(); ++i)
    if (model.nodes()[i].label == "blade1.node16") kink = static_cast<int>(i);
  ASSERT_GE(kink, 0);
  const Mat3 dR = s.state.nodes[static_cast<size_t>(kink)].R *
                  model.nodes()[static_cast<size_t>(kink)].R0.transpose();
  const double twist = std::atan2(dR(2, 1), dR(1, 1));
  std::printf("swept tip: kink twist %.9e rad, linear theory %.9e\n", twist, -P * 8.0 / b.GJ);
  EXPECT_NEAR(twist / (-P * 1.0 * 8.0 / b.GJ), 1.0, 1e-5);  // measured 3e-7
}
