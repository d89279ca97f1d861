// A relief-valve lag damper on the hinge of an elastic blade (rotor issue: nonlinear lag
// dampers), cases/elastic_lag_damper_relief_valve_march.yaml: a stiff elastic blade (5 m, 50 kg, EI = 1e9 N m^2) on a lag hinge 0.3 m off the
// shaft at 18 rad/s, its damper 6000 N m s/rad up to the knee rate 0.02 rad/s and 300 beyond
// (structure/piecewise_law.hpp), driven by an in-plane tip force F sin(w t), F = 100 N,
// w = 3 rad/s (below the lag frequency, 5.4 rad/s): the lag rate goes past the knee. Against
// the rigid rod's lag equation integrated here (RK4, 1e-5 s steps):
//   I zeta'' + M_d(zeta') + e S Omega^2 sin zeta = F L cos zeta sin(w t),
//   I = m L^2/3, S = m L/2 (the load is fixed in the blade's root frame),
// the march's hinge angle within 1e-3 of its peak over 4 s (measured 5.8e-5); with a linear
// damper of 6000 N m s/rad the same forcing gives a history that differs by far more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/time_march.hpp"
#include "io/case_reader.hpp"
#include "structure/piecewise_law.hpp"

using namespace colibri;

namespace {

// As in the case file.
constexpr double kOmega = 18.0, kOffset = 0.3, kLength = 5.0, kMass = 50.0;
constexpr double kForce = 100.0, kFrequency = 3.0;

// The march's lag hinge angle at every step.
std::vector<double> march_angle(bool piecewise, std::vector<double>& t) {
  CaseSpec spec = read_case("cases/elastic_lag_damper_relief_valve_march.yaml");
  spec.output.clear();
  if (!piecewise) spec.rotor.blade.hinges[0].damper_law = "linear";
  std::vector<double> zeta;
  int angle = -1;
  t.clear();
  const MarchSummary m = run_march(
      spec,
      [&](const std::vector<std::vector<int>>&, const std::vector<std::string>& labels) {
        for (size_t i = 0; i < labels.size(); ++i)
          if (labels[i] == "blade1.lag_hinge.angle") angle = static_cast<int>(i);
      },
      [&](const TimeRecord& r, int, int) {
        t.push_back(r.time);
        zeta.push_back(r.coordinates[static_cast<size_t>(angle)]);
      });
  EXPECT_TRUE(m.completed) << m.message;
  EXPECT_GE(angle, 0);
  return zeta;
}

// The rigid rod's lag angle at the times t, by RK4.
std::vector<double> reference_angle(const std::vector<double>& t) {
  PiecewiseLinearLaw law;
  law.slope = 6000.0;
  law.piecewise = true;
  law.knee = 0.02;
  law.post_knee = 300.0;
  const double I = kMass * kLength * kLength / 3.0, S = kMass * kLength / 2.0;
  auto rhs = [&](double time, double z, double v, double& dz, double& dv) {
    double slope = 0.0;
    const double load = kForce * kLength * std::cos(z) * std::sin(kFrequency * time);
    dz = v;
    dv = (load - law.value(v, slope) - kOffset * S * kOmega * kOmega * std::sin(z)) / I;
  };
  std::vector<double> out;
  double time = 0.0, z = 0.0, v = 0.0;
  const double h = 1e-5;
  for (double target : t) {
    while (time < target - 0.5 * h) {
      double k1z, k1v, k2z, k2v, k3z, k3v, k4z, k4v;
      rhs(time, z, v, k1z, k1v);
      rhs(time + h / 2, z + h / 2 * k1z, v + h / 2 * k1v, k2z, k2v);
      rhs(time + h / 2, z + h / 2 * k2z, v + h / 2 * k2v, k3z, k3v);
      rhs(time + h, z + h * k3z, v + h * k3v, k4z, k4v);
      z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      time += h;
    }
    out.push_back(z);
  }
  return out;
}

}  // namespace

TEST(HingeDamper, ReliefValveOnAnElasticBladeFollowsTheRigidRod) {
  std::vector<double> t, t_linear;
  const std::vector<double> zeta = march_angle(true, t);
  const std::vector<double> linear = march_angle(false, t_linear);
  ASSERT_EQ(zeta.size(), linear.size());
  ASSERT_GT(zeta.size(), 1000u);
  const std::vector<double> ref = reference_angle(t);
  double peak = 0.0, error = 0.0, difference = 0.0, linear_peak = 0.0;
  for (size_t i = 0; i < zeta.size(); ++i) {
    peak = std::max(peak, std::abs(ref[i]));
    error = std::max(error, std::abs(zeta[i] - ref[i]));
    difference = std::max(difference, std::abs(linear[i] - ref[i]));
    linear_peak = std::max(linear_peak, std::abs(linear[i]));
  }
  std::printf("relief-valve lag damper: peak %.5e rad, march vs rigid rod %.3e of the peak; "
              "the linear damper's history (peak %.5e rad) differs by %.3e of it\n",
              peak, error / peak, linear_peak, difference / peak);
  EXPECT_GT(peak, 0.01);  // the forcing drives the lag rate far past the knee
  EXPECT_LT(error, 1e-3 * peak);
  EXPECT_GT(difference, 0.3 * peak);
}
