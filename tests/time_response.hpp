// The frequency of a free vibration from a time march: zero crossings of a signal.
#pragma once

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "analysis/results.hpp"
#include "beam_cases.hpp"
#include "solve/generalized_alpha.hpp"

namespace colibri::test {

// The uniform rotating cantilever of Wright et al. (1982): sqrt(m L^4 / EI) = 1 s.
inline UniformBeam wright_beam(int elements) {
  UniformBeam b;
  b.length = 31.623;
  b.mass = 100.0;
  b.EI_flap = b.EI_lag = 1e8;
  b.EA = b.GA = 1e11;
  b.GJ = 1e8;
  b.inertia_polar = 2.0;
  b.inertia_flap = b.inertia_lag = 1.0;
  b.elements = elements;
  return b;
}

// The hub spinning at a constant omega, applied loads off.
inline FunctionSchedule constant_speed(const RotorModel& rotor, double omega) {
  FunctionSchedule d;
  d.frame = [&rotor, omega](double) { return hub_motion(rotor, omega); };
  d.load_factor = [](double) { return 0.0; };
  return d;
}

// The real, phase-aligned tangent vector of a mode, scaled to `tip_amplitude` in flap at the
// tip node `tip` (the start of a free vibration in that mode).
inline Eigen::VectorXd mode_vector(const Model& model, const Mode& mode, int tip,
                                   double tip_amplitude) {
  const std::complex<double> phase(mode.shape_real(tip, 2), mode.shape_imag(tip, 2));
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(model.dof_count());
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    for (int j = 0; j < 6; ++j) {
      const std::complex<double> q(mode.shape_real(static_cast<Eigen::Index>(i), j),
                                   mode.shape_imag(static_cast<Eigen::Index>(i), j));
      dq[k + j] = tip_amplitude * (q / phase).real();
    }
  }
  return dq;
}

struct CrossingFrequency {
  bool ok = false;
  std::string message;  // when not ok: the step that failed
  int crossings = 0;
  double frequency = 0.0;  // [rad/s], pi per half period, from the first to the last crossing
};

// Steps `integrator` `steps` times by h and times the sign changes of signal(state) (linear
// interpolation within a step).
template <class Signal>
CrossingFrequency crossing_frequency(GeneralizedAlpha& integrator, State& state,
                                     const FunctionSchedule& data, double h, int steps, Signal signal) {
  CrossingFrequency out;
  std::vector<double> crossings;
  double prev = signal(state), t_prev = state.time;
  for (int n = 0; n < steps; ++n) {
    const StepStatus st = integrator.step(state, h, data);
    if (!st.converged) {
      out.message = st.message;
      return out;
    }
    const double w = signal(state);
    if ((prev < 0.0) != (w < 0.0)) crossings.push_back(t_prev + h * prev / (prev - w));
    prev = w;
    t_prev = state.time;
  }
  out.crossings = static_cast<int>(crossings.size());
  if (crossings.size() >= 2)
    out.frequency = M_PI * (crossings.size() - 1) / (crossings.back() - crossings.front());
  out.ok = true;
  return out;
}

}  // namespace colibri::test
