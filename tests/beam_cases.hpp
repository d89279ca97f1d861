// Test models built in code (the case files in cases/ are exercised by their own tests).
#pragma once

#include <memory>

#include "analysis/eigen_analysis.hpp"
#include "analysis/equilibrium.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "spec/case_spec.hpp"
#include "structure/section_law.hpp"

namespace colibri::test {

struct UniformBeam {
  double length = 1.0, EA = 1e6, GA = 1e6, GJ = 1.0, EI_flap = 1.0, EI_lag = 1.0;
  double mass = 1.0, inertia_polar = 1e-3, inertia_flap = 0.0, inertia_lag = 0.0;
  int elements = 16;
  std::string root = "clamped";
};

// The 10 m blade of the time-integration issue: m = 10 kg/m, EI_flap = 1e5, EI_lag = 4e5,
// GJ = 1e5 N m^2, EA = GA = 1e9 N, small physical rotary inertia.
inline UniformBeam ten_metre_blade(int elements) {
  UniformBeam b;
  b.length = 10.0;
  b.mass = 10.0;
  b.EA = b.GA = 1e9;
  b.EI_flap = 1e5;
  b.EI_lag = 4e5;
  b.GJ = 1e5;
  b.inertia_polar = 0.02;
  b.inertia_flap = b.inertia_lag = 0.01;
  b.elements = elements;
  return b;
}

inline CaseSpec uniform_case(const UniformBeam& b) {
  CaseSpec spec;
  spec.path = "<test>";
  spec.analysis = "eigen";
  spec.rotor.blade.length = b.length;
  spec.rotor.blade.elements = b.elements;
  spec.rotor.blade.root = b.root;
  SectionSpec s;
  s.stiffness = stiffness_from_engineering(b.EA, b.GA, b.GA, b.GJ, b.EI_flap, b.EI_lag, 0, 0, 0, 0);
  s.mass = b.mass;
  s.inertia = Vec3(b.inertia_polar, b.inertia_flap, b.inertia_lag).asDiagonal();
  spec.rotor.blade.sections.push_back(s);
  spec.equilibrium.tolerance = 1e-10;
  return spec;
}

// The first (lowest) mode with this label, or null.
inline const Mode* first_mode(const std::vector<Mode>& modes, const std::string& label) {
  for (const Mode& m : modes)
    if (m.label == label) return &m;
  return nullptr;
}

// Equilibrium at omega, then the modes about it.
struct Solved {
  std::unique_ptr<RotorModel> rotor;
  State state;
  ContinuationStatus status;
  std::vector<Mode> modes;
};

inline Solved solve(const CaseSpec& spec, double omega, int modes, double target = 0.0) {
  Solved out;
  out.rotor = build_rotor_model(spec);
  NewtonSolver newton(out.rotor->model);
  out.state = operating_state(*out.rotor, out.rotor->case_point);
  out.status =
      continue_equilibrium(*out.rotor, newton, out.state, 0.0, omega, 0.0, 1.0, spec.equilibrium);
  if (modes > 0) {
    EigenSpec e;
    e.modes = modes;
    e.target = target;
    out.modes = eigen_modes(*out.rotor, out.state, linearize(newton.assembler(), out.state), e);
  }
  return out;
}

}  // namespace colibri::test
