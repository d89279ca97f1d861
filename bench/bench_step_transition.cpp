// Benchmark: cost and accuracy of the generalized-alpha step transition
// (GeneralizedAlpha::last_step_transition, what Floquet analysis multiplies over a period)
// on the time-march benchmark's rotor: 1 and 4 cantilever blades of 10 elements, the 10 m
// blade (m = 10 kg/m, EI_flap = 1e5, EI_lag = 4e5, GJ = 1e5 N m^2, EA = 1e9 N) at 12 rad/s,
// 360 steps per revolution, rho_inf = 1. Accuracy: about the hover equilibrium the
// transition's eigenvalues contain the Cayley transform (1 + s h/2)/(1 - s h/2) of the eigen
// analysis' roots s; the largest distance over the 8 lowest roots is printed with the cost
// of one transition against one step, and peak memory.
// Run: ./build/bench/bench_step_transition
#include <slepcsys.h>
#include <sys/resource.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>

#include "analysis/eigen_analysis.hpp"
#include "analysis/equilibrium.hpp"
#include "rotor/rotor_model.hpp"
#include "solve/generalized_alpha.hpp"
#include "solve/newton.hpp"
#include "structure/section_law.hpp"

using namespace colibri;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run(int blades) {
  CaseSpec spec;
  spec.path = "<bench_step_transition>";
  spec.analysis = "eigen";
  spec.rotor.blades = blades;
  spec.rotor.blade.length = 10.0;
  spec.rotor.blade.elements = 10;
  SectionSpec s;
  s.stiffness = stiffness_from_engineering(1e9, 3e8, 3e8, 1e5, 1e5, 4e5, 0, 0, 0, 0);
  s.mass = 10.0;
  s.inertia = Vec3(0.02, 0.01, 0.01).asDiagonal();
  spec.rotor.blade.sections.push_back(s);
  spec.equilibrium.tolerance = 1e-10;
  const double omega = 12.0;
  const auto rotor = build_rotor_model(spec);
  const Model& model = rotor->model;
  NewtonSolver newton(model);
  State state = model.reference_state();
  const ContinuationStatus eq =
      continue_equilibrium(*rotor, newton, state, 0.0, omega, 0.0, 1.0, spec.equilibrium);
  if (!eq.converged) {
    std::printf("%d blades: equilibrium failed: %s\n", blades, eq.message.c_str());
    return;
  }
  EigenSpec e;
  e.modes = 8;
  const std::vector<Mode> modes =
      eigen_modes(*rotor, state, linearize(newton.assembler(), state), e);

  FunctionSchedule data;
  data.frame = [&rotor, omega](double) { return hub_motion(*rotor, omega); };
  data.load_factor = [](double) { return 0.0; };
  GeneralizedAlphaOptions opt;
  opt.rho_inf = 1.0;
  opt.tolerance = 1e-12;
  GeneralizedAlpha integrator(model, opt);
  const double h = 2.0 * M_PI / omega / 360.0;
  Eigen::MatrixXd Phi;
  // Accuracy: the transition of the first step from the equilibrium.
  bool ok = integrator.initialize(state, data) && integrator.step(state, h, data).converged &&
            integrator.last_step_transition(state, Phi);
  // Eigenvalues of the transition scaled to like units (v by h, vdot and a by h^2): its
  // blocks differ by up to 1e7, and unscaled the dense eigensolver loses accuracy.
  const Eigen::Index m = Phi.rows() / 4;
  Eigen::VectorXd units(4 * m);
  units << Eigen::VectorXd::Ones(m), Eigen::VectorXd::Constant(m, h),
      Eigen::VectorXd::Constant(2 * m, h * h);
  const Eigen::MatrixXd scaled = units.asDiagonal() * Phi * units.cwiseInverse().asDiagonal();
  const Eigen::VectorXcd mu = Eigen::EigenSolver<Eigen::MatrixXd>(scaled, false).eigenvalues();
  double worst = 0.0;
  for (const Mode& m : modes) {
    const std::complex<double> root(m.real, m.imag);
    const std::complex<double> cayley = (1.0 + 0.5 * h * root) / (1.0 - 0.5 * h * root);
    double nearest = 1e300;
    for (Eigen::Index i = 0; i < mu.size(); ++i) nearest = std::min(nearest, std::abs(mu[i] - cayley));
    worst = std::max(worst, nearest);
  }
  // Cost: steps and transitions (the latter after the last step).
  auto t0 = std::chrono::steady_clock::now();
  const int steps = 20;
  for (int k = 0; k < steps; ++k) ok = ok && integrator.step(state, h, data).converged;
  const double step_cost = seconds_since(t0) / steps;
  t0 = std::chrono::steady_clock::now();
  const int calls = 5;
  for (int k = 0; k < calls; ++k) ok = ok && integrator.last_step_transition(state, Phi);
  const double transition_cost = seconds_since(t0) / calls;
  // Applied to a reduced basis of 16 columns (what a reduced Floquet analysis would pay).
  const Eigen::MatrixXd Y = Eigen::MatrixXd::Random(Phi.cols(), 16);
  Eigen::MatrixXd PhiY;
  t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < calls; ++k) ok = ok && integrator.apply_last_step_transition(state, Y, PhiY);
  const double applied_cost = seconds_since(t0) / calls;
  rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  std::printf("%d blade(s) x 10 elements (%d dofs, transition %ld x %ld)%s:\n", blades,
              static_cast<int>(model.dof_count()), static_cast<long>(Phi.rows()),
              static_cast<long>(Phi.cols()), ok ? "" : " FAILED");
  std::printf("  max |mu - cayley(s)| over the %zu lowest roots %.2e\n", modes.size(), worst);
  std::printf("  one step %.3f ms, one transition %.1f ms (%.0f steps' worth); per revolution "
              "of 360 steps %.1f s; peak RSS %.1f MB\n",
              1e3 * step_cost, 1e3 * transition_cost, transition_cost / step_cost,
              360.0 * transition_cost, ru.ru_maxrss / 1024.0);
  std::printf("  applied to 16 columns %.2f ms (%.1f steps' worth; %.2f s per revolution)\n",
              1e3 * applied_cost, applied_cost / step_cost, 360.0 * applied_cost);
}

}  // namespace

int main(int argc, char** argv) {
  int pargc = 1;
  SlepcInitialize(&pargc, &argv, nullptr, nullptr);
  run(1);
  run(4);
  SlepcFinalize();
  return 0;
}
