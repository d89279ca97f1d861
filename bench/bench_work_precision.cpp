// Work-precision comparison of the fixed-step generalized-alpha scheme and SUNDIALS IDA
// (variable order and step) on two cases:
//   vibration: the Wright blade (4 elements) at 6 rad/s launched with a 10 m/s flap-mode
//              tip velocity, 0.64 s (as tests/verification_time.cpp);
//   spin_up:   cases/spin_up_simo_vu_quoc.yaml (10 elements), 0 to 25 s.
// Error: the largest deviation of the tip (flap for vibration, lead-lag for spin-up) over
// the sample instants from IDA at its tightest tolerance. Prints a table and writes
// bench/work_precision.csv; plot: /usr/bin/python3 postproc/work_precision.py
// Run from the repository root: ./build/bench/bench_work_precision
#include <slepcsys.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include "rotor/operating_point.hpp"
#include "analysis/eigen_analysis.hpp"
#include "analysis/equilibrium.hpp"
#include "analysis/rotor_speed.hpp"
#include "io/case_reader.hpp"
#include "solve/generalized_alpha.hpp"
#include "solve/ida_integrator.hpp"
#include "structure/section_law.hpp"

using namespace colibri;

namespace {

struct Problem {
  std::string name;
  std::unique_ptr<RotorModel> rotor;
  State start;
  FunctionSchedule data;
  std::vector<double> samples;
  int component = 2;  // tip displacement component (B frame): 1 lag, 2 flap
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Eigen::VectorXd tip_series(const Problem& p, const std::function<bool(double, State&)>& advance) {
  const int tip = p.rotor->blades[0].nodes.back();
  Eigen::VectorXd out(static_cast<Eigen::Index>(p.samples.size()));
  State s = p.start;
  for (size_t k = 0; k < p.samples.size(); ++k) {
    if (!advance(p.samples[k], s)) return Eigen::VectorXd::Constant(out.size(), NAN);
    const Vec3 d =
        p.rotor->blades[0].root_frame.transpose() *
        (s.nodes[static_cast<size_t>(tip)].x - p.rotor->model.nodes()[static_cast<size_t>(tip)].x0);
    out[static_cast<Eigen::Index>(k)] = d[p.component];
  }
  return out;
}

Eigen::VectorXd run_alpha(const Problem& p, double h, double rho) {
  GeneralizedAlphaOptions opt;
  opt.rho_inf = rho;
  opt.tolerance = 1e-10;
  GeneralizedAlpha ga(p.rotor->model, opt);
  State s0 = p.start;
  ga.initialize(s0, p.data);
  State current = s0;
  return tip_series(p, [&](double t, State& s) {
    while (current.time < t - 1e-12) {
      const double step = std::min(h, t - current.time);
      if (!ga.step(current, step, p.data).converged) return false;
    }
    s = current;
    return true;
  });
}

Eigen::VectorXd run_ida(const Problem& p, double rtol) {
  IdaIntegrator ida(p.rotor->model, p.data, rtol, 1e-3 * rtol);
  if (!ida.initialize(p.start)) return {};
  return tip_series(p, [&](double t, State& s) { return ida.advance(t, s); });
}

Problem vibration() {
  Problem p;
  p.name = "vibration";
  CaseSpec spec;
  spec.path = "<vibration>";
  spec.rotor.blade.length = 31.623;
  spec.rotor.blade.elements = 4;
  SectionSpec s;
  s.stiffness = stiffness_from_engineering(1e11, 1e11, 1e11, 1e8, 1e8, 1e8, 0, 0, 0, 0);
  s.mass = 100.0;
  s.inertia = Vec3(2.0, 1.0, 1.0).asDiagonal();
  spec.rotor.blade.sections.push_back(s);
  p.rotor = build_rotor_model(spec);
  const double omega = 6.0;
  NewtonSolver newton(p.rotor->model);
  p.start = operating_state(*p.rotor, p.rotor->case_point);
  continue_equilibrium(*p.rotor, newton, p.start, 0.0, omega, 0.0, 1.0, spec.equilibrium);
  EigenSpec e;
  e.modes = 4;
  const auto modes = eigen_modes(*p.rotor, p.start, linearize(newton.assembler(), p.start), e);
  const Mode* flap = nullptr;
  for (const Mode& m : modes)
    if (m.label == "flap") {
      flap = &m;
      break;
    }
  const int tip = p.rotor->blades[0].nodes.back();
  const std::complex<double> phase(flap->shape_real(tip, 2), flap->shape_imag(tip, 2));
  for (size_t i = 0; i < p.start.nodes.size(); ++i) {
    if (p.rotor->model.first_dof(static_cast<int>(i)) < 0) continue;
    Vec6 q;
    for (int j = 0; j < 6; ++j)
      q[j] = 10.0 * (std::complex<double>(flap->shape_real(static_cast<Eigen::Index>(i), j),
                                          flap->shape_imag(static_cast<Eigen::Index>(i), j)) /
                     phase)
                        .real();
    p.start.nodes[i].v = q.head<3>();
    p.start.nodes[i].w = q.tail<3>();
  }
  const RotorModel* rotor = p.rotor.get();
  p.data.frame = [rotor, omega](double) { return hub_motion(*rotor, omega); };
  p.data.load_factor = [](double) { return 0.0; };
  for (int k = 1; k <= 16; ++k) p.samples.push_back(0.04 * k);
  p.component = 2;
  return p;
}

Problem spin_up() {
  Problem p;
  p.name = "spin_up";
  const CaseSpec spec = read_case("cases/spin_up_simo_vu_quoc.yaml");
  p.rotor = build_rotor_model(spec);
  p.start = operating_state(*p.rotor, p.rotor->case_point);
  const RotorSpeed speed(spec.speed);
  const Vec3 axis = p.rotor->shaft_axis;
  p.data.frame = [speed, axis](double t) {
    HubFrameMotion m;
    m.omega = speed.omega(t) * axis;
    m.omega_dot = speed.omega_dot(t) * axis;
    return m;
  };
  p.data.load_factor = [](double) { return 1.0; };
  for (int k = 1; k <= 25; ++k) p.samples.push_back(1.0 * k);
  p.component = 1;
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  int pargc = 1;
  SlepcInitialize(&pargc, &argv, nullptr, nullptr);
  setvbuf(stdout, nullptr, _IOLBF, 0);
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  std::ofstream csv("bench/work_precision.csv");
  csv << "# colibri work-precision: error = max tip deviation from IDA at the tightest tolerance\n";
  csv << "case,method,parameter,error_m,wall_s\n";
  std::printf("%-10s %-22s %12s %12s %10s\n", "case", "method", "parameter", "error [m]",
              "wall [s]");
  std::vector<Problem> problems;
  problems.push_back(vibration());
  problems.push_back(spin_up());
  for (const Problem& p : problems) {
    // Spin-up: 25 s of simulated time with IDA's dense difference-quotient Newton matrix
    // (240 unknowns) is slow at tight tolerances (rtol 1e-8 took 380 s, 1e-4 220 s); 1e-8 is
    // the reference there and only rtol 1e-3, 1e-4 are timed.
    const double ref_tol = p.name == "vibration" ? 1e-11 : 1e-8;
    const auto tr = std::chrono::steady_clock::now();
    const Eigen::VectorXd ref = run_ida(p, ref_tol);
    std::printf("%-10s reference: IDA rtol %.0e, %.2f s\n", p.name.c_str(), ref_tol,
                seconds_since(tr));
    auto report = [&](const std::string& method, double parameter, const Eigen::VectorXd& x,
                      double wall) {
      const double err = x.size() == ref.size() ? (x - ref).lpNorm<Eigen::Infinity>() : NAN;
      std::printf("%-10s %-22s %12.3e %12.3e %10.4f\n", p.name.c_str(), method.c_str(), parameter,
                  err, wall);
      csv << p.name << "," << method << "," << parameter << "," << err << "," << wall << std::endl;
    };
    const double h0 = p.name == "vibration" ? 0.02 : 0.05;
    for (double rho : {0.8, 0.0}) {
      for (int j = 0; j < (quick ? 3 : 6); ++j) {
        const double h = h0 / (1 << j);
        const auto t0 = std::chrono::steady_clock::now();
        const Eigen::VectorXd x = run_alpha(p, h, rho);
        report("gen-alpha rho=" + std::to_string(rho).substr(0, 3) + " (dt)", h, x,
               seconds_since(t0));
      }
    }
    for (double rtol : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
      if ((quick && rtol < 1e-5) || (p.name == "spin_up" && rtol < 1e-4)) break;
      const auto t0 = std::chrono::steady_clock::now();
      const Eigen::VectorXd x = run_ida(p, rtol);
      report("IDA (rtol)", rtol, x, seconds_since(t0));
    }
  }
  std::printf("wrote bench/work_precision.csv\n");
  SlepcFinalize();
  return 0;
}
