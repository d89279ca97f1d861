// Time marches of rigid-blade rotors on a moving hub (rotor issue): the time-domain route to
// the same stability answer, and the nonlinear lag damper.
//  - Hammond's rotor on its anisotropic hub, no dampers, at 26 rad/s (inside its second
//    band): integrated directly in time (blades in the rotating frame, the hub in the fixed
//    frame: periodic coefficients, no multiblade transform), started on the least stable
//    multiblade mode mapped back to the blades, grows at that root's rate (0.5 %).
//  - The isotropic rotor with dampers at 30 rad/s: started on the least damped mode of the
//    rotating-frame eigen analysis, decays at its rate (0.5 %).
//  - A piecewise-linear lag damper (a relief valve: slope 6000 N m s/rad up to 0.02 rad/s,
//    then 300): stable for small disturbances (the linear part exceeds the 4662 N m s/rad
//    that stabilizes the rotor at 18 rad/s), unstable for large ones, whose lag rates ride
//    on the weak post-knee slope. Its Jacobian on both sides of the knee against differences.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "analysis/eigen_analysis.hpp"
#include "analysis/multiblade.hpp"
#include "analysis/run_case.hpp"
#include "analysis/time_march.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "solve/generalized_alpha.hpp"
#include "structure/hinged_rigid_blade.hpp"
#include "test_support.hpp"

using namespace colibri;

namespace {

struct History {
  std::vector<double> t, x;  // time, the watched coordinate
  MarchSummary summary;
};

// March `spec` at constant omega from its (rest) equilibrium with one coordinate disturbed,
// recording coordinate `watch` (index into the model's scalars).
History march(CaseSpec spec, double omega, double t_end, double dt, const std::string& disturb,
              double value, int watch) {
  spec.analysis = "march";
  spec.speed.profile = "constant";
  spec.speed.omega = omega;
  spec.omega = omega;
  spec.march.t_end = t_end;
  spec.march.dt = dt;
  spec.march.rho_inf = 1.0;  // no numerical dissipation: growth and decay are the physics'
  spec.march.tolerance = 1e-12;
  spec.march.initial = {{disturb, value}};
  History h;
  h.summary = run_march(spec, nullptr, [&h, watch](const TimeRecord& r, int, int) {
    h.t.push_back(r.time);
    h.x.push_back(r.coordinates[watch]);
  });
  return h;
}

// The exponential rate of the envelope: least squares of log |peak| against time over the
// peaks after t_from.
double envelope_rate(const History& h, double t_from) {
  double st = 0, sy = 0, stt = 0, sty = 0;
  int n = 0;
  for (size_t i = 1; i + 1 < h.x.size(); ++i) {
    const double a = std::abs(h.x[i]);
    if (h.t[i] < t_from || a < std::abs(h.x[i - 1]) || a < std::abs(h.x[i + 1])) continue;
    const double y = std::log(a);
    st += h.t[i];
    sy += y;
    stt += h.t[i] * h.t[i];
    sty += h.t[i] * y;
    ++n;
  }
  EXPECT_GT(n, 8);
  return (n * sty - st * sy) / (n * stt - st * st);
}

int scalar_index(const RotorModel& rotor, const std::string& label) {
  for (size_t i = 0; i < rotor.model.scalars().size(); ++i)
    if (rotor.model.scalars()[i].label == label) return static_cast<int>(i);
  return -1;
}

// March the rotor model directly (generalized-alpha, rho_inf = 1) at constant omega from a
// state on one mode: q = Re(eps q_mode), q' = Re(eps s q_mode), recording coordinate watch.
History march_mode(const RotorModel& rotor, double omega, const Eigen::VectorXcd& q_mode,
                   const Eigen::VectorXcd& v_mode, double t_end, double dt, int watch) {
  State s = operating_state(rotor, rotor.case_point);
  for (size_t i = 0; i < s.scalars.size(); ++i) {
    s.scalars[i].q = 1e-6 * q_mode[static_cast<Eigen::Index>(i)].real();
    s.scalars[i].v = 1e-6 * v_mode[static_cast<Eigen::Index>(i)].real();
  }
  FunctionSchedule data;
  data.frame = [&rotor, omega](double t) { return hub_motion(rotor, omega, omega * t); };
  data.load_factor = [](double) { return 1.0; };
  s.frame = data.frame(0.0);
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  opt.tolerance = 1e-13;
  GeneralizedAlpha integrator(rotor.model, opt);
  History h;
  EXPECT_TRUE(integrator.initialize(s, data));
  h.summary.completed = true;
  while (s.time < t_end - 0.5 * dt) {
    if (!integrator.step(s, dt, data).converged) {
      h.summary.completed = false;
      break;
    }
    h.t.push_back(s.time);
    h.x.push_back(s.scalars[static_cast<size_t>(watch)].q);
  }
  return h;
}

// Hammond, no dampers, 26 rad/s: the least stable multiblade mode, mapped back to the
// blades and the fixed-frame hub at psi = 0 (q = T z, q' = T s z + Omega T_psi z), grows in
// the direct time march (periodic coefficients, no transform) at its eigenvalue's rate.
TEST(RigidMarch, HammondGrowthMatchesTheMultibladeRoot) {
  const CaseSpec spec = read_case("cases/hammond1974_ground_resonance_undamped.yaml");
  const double omega = 26.0;
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  Assembler assembler(rotor->model);
  EigenSpec eigen = spec.eigen;
  eigen.modes = 12;
  const std::vector<Mode> modes =
      multiblade_modes(*rotor, assembler, operating_state(*rotor, rotor->case_point), omega, eigen);
  const Mode* worst = nullptr;
  ASSERT_TRUE(unstable(modes, &worst));
  Eigen::MatrixXd T, T1, T2;
  rigid_rotor_multiblade(*rotor).transform(0.0, T, T1, T2);
  const std::complex<double> sz(worst->real, worst->imag);
  const Eigen::VectorXcd q = T * worst->vector;
  const Eigen::VectorXcd v = T * (sz * worst->vector) + omega * (T1 * worst->vector);
  const History h = march_mode(*rotor, omega, q, v, 3.0, 1e-3, scalar_index(*rotor, "hub.x"));
  ASSERT_TRUE(h.summary.completed);
  const double rate = envelope_rate(h, 0.5);
  std::printf("Hammond at 26 rad/s: growth in time %.5f 1/s, multiblade eigen %.5f 1/s\n", rate,
              worst->real);
  EXPECT_NEAR(rate / worst->real, 1.0, 0.005);
}

// The isotropic rotor with dampers above its band (30 rad/s): the least damped mode of the
// rotating-frame eigen analysis decays in the time march at its rate.
TEST(RigidMarch, IsotropicDecayMatchesTheRotatingFrameRoot) {
  const CaseSpec spec = read_case("cases/ground_resonance_isotropic.yaml");
  const double omega = 30.0;
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  Assembler assembler(rotor->model);
  State s = operating_state(*rotor, rotor->case_point);
  s.frame = hub_motion(*rotor, omega);
  EigenSpec eigen = spec.eigen;
  eigen.modes = 12;
  const std::vector<Mode> modes = eigen_modes(*rotor, s, linearize(assembler, s), eigen);
  const Mode* worst = nullptr;
  ASSERT_FALSE(unstable(modes, &worst));
  const std::complex<double> sr(worst->real, worst->imag);
  const History h = march_mode(*rotor, omega, worst->vector, sr * worst->vector, 4.0, 1e-3,
                               scalar_index(*rotor, "hub.x"));
  ASSERT_TRUE(h.summary.completed);
  const double rate = envelope_rate(h, 0.0);
  std::printf("isotropic at 30 rad/s: decay in time %.5f 1/s, eigen %.5f 1/s\n", rate,
              worst->real);
  EXPECT_NEAR(rate / worst->real, 1.0, 0.005);
}

CaseSpec relief_valve_rotor() {
  CaseSpec spec = read_case("cases/ground_resonance_isotropic.yaml");
  RigidBladeSpec& b = spec.rotor.rigid_blade;
  b.damper = 6000.0;
  b.damper_law = "piecewise_linear";
  b.damper_knee_rate = 0.02;
  b.damper_post_knee = 300.0;
  return spec;
}

TEST(RigidMarch, ReliefValveDamperSmallDecaysLargeGrows) {
  const CaseSpec spec = relief_valve_rotor();
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  const int hub = scalar_index(*rotor, "hub.x");
  // Small: lag rates far below the knee (0.02 rad/s) at 18 rad/s; large: far above.
  const History small = march(spec, 18.0, 20.0, 2e-3, "hub.x", 1e-6, hub);
  const History large = march(spec, 18.0, 6.0, 2e-3, "hub.x", 0.01, hub);
  ASSERT_TRUE(small.summary.completed) << small.summary.message;
  ASSERT_TRUE(large.summary.completed) << large.summary.message;
  const double rs = envelope_rate(small, 10.0), rl = envelope_rate(large, 0.5);
  std::printf("relief-valve damper at 18 rad/s: small disturbance rate %.4f 1/s, large %.4f 1/s\n",
              rs, rl);
  EXPECT_LT(rs, -0.01);  // decays
  EXPECT_GT(rl, 0.01);   // grows
  // The small one decays at the rate of the linear law's eigen analysis.
  Assembler assembler(rotor->model);
  State s = operating_state(*rotor, rotor->case_point);
  s.frame = hub_motion(*rotor, 18.0);
  EigenSpec eigen = spec.eigen;
  eigen.modes = 12;
  const Mode* worst = nullptr;
  unstable(eigen_modes(*rotor, s, linearize(assembler, s), eigen), &worst);
  EXPECT_NEAR(rs / worst->real, 1.0, 0.02);
}

TEST(RigidMarch, PiecewiseDamperJacobianOnBothSidesOfTheKnee) {
  const CaseSpec spec = relief_valve_rotor();
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  for (double rate : {0.005, -0.012, 0.05, -0.3}) {  // below and above the knee
    State s = operating_state(*rotor, rotor->case_point);
    for (size_t i = 0; i < s.scalars.size(); ++i)
      s.scalars[i] = ScalarState{0.01 * static_cast<double>(i), rate, 0.2};
    s.frame = hub_motion(*rotor, 18.0);
    for (const auto& e : rotor->model.elements()) {
      const Eigen::MatrixXd J = test::local_jacobian(*e, s, JacobianCoefficients{0.0, 1.0, 0.0});
      const Eigen::MatrixXd J_fd = test::fd_jacobian(*e, s, 1, 1e-7);
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, J_fd.cwiseAbs().maxCoeff()))
          << e->label() << " at rate " << rate << "\n"
          << J << "\n"
          << J_fd;
    }
  }
  // The law itself: continuous at the knee, the slopes on each side.
  RigidBladeProperties p;
  p.damper = 6000.0;
  p.piecewise = true;
  p.knee_rate = 0.02;
  p.post_knee = 300.0;
  double slope = 0.0;
  EXPECT_DOUBLE_EQ(p.damper_moment(0.02, slope), 120.0);
  EXPECT_EQ(slope, 6000.0);
  EXPECT_DOUBLE_EQ(p.damper_moment(-0.12, slope), -(120.0 + 300.0 * 0.1));
  EXPECT_EQ(slope, 300.0);
}

}  // namespace
