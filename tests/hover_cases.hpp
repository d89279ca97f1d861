// Hover rotors built in code for the aerodynamics tests: stiff (rigid) blades with a
// constant-lift-slope airfoil written to a temporary C81 file (tests/aero_support.hpp).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "aero/c81.hpp"
#include "aero_support.hpp"
#include "beam_cases.hpp"

namespace colibri::test {

inline constexpr double kLiftSlope = 5.9;  // [1/rad]

struct HoverRotor {
  int blades = 4;
  double radius = 5.0, chord = 0.3, omega = 40.0, rho = 1.225;
  double collective = 0.0, twist = 0.0;  // twist: tip minus root [rad]
  double cutout = 0.0, cd0 = 0.0;
  std::string inflow = "uniform";
  bool tip_loss = false;
  int elements = 10, stations = 3;
};

// Several test processes write and read this file at once (ctest -j): each writes its own
// copy and renames it into place, so that a reader never sees a half-written table.
inline std::string airfoil_file(double cd0) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("colibri_linear_" + std::to_string(cd0) + ".c81");
  const std::filesystem::path mine = path.string() + "." + std::to_string(::getpid());
  {
    std::ofstream out(mine);
    write_c81(test::linear_airfoil(kLiftSlope, cd0)->data(), out);
  }
  std::filesystem::rename(mine, path);
  return path.string();
}

inline CaseSpec hover_case(const HoverRotor& h) {
  test::UniformBeam b;
  b.length = h.radius;
  b.EA = b.GA = 1e12;
  b.EI_flap = b.EI_lag = b.GJ = 1e10;
  b.mass = 5.0;
  b.elements = h.elements;
  CaseSpec spec = test::uniform_case(b);
  spec.analysis = "equilibrium";
  spec.omega = h.omega;
  spec.rotor.blades = h.blades;
  spec.rotor.collective = h.collective;
  SectionSpec root = spec.rotor.blade.sections[0], tip = root;
  root.r = 0.0;
  tip.r = h.radius;
  tip.twist = h.twist;
  spec.rotor.blade.sections = {root, tip};
  spec.aero.enabled = true;
  spec.aero.inflow = h.inflow;
  spec.aero.tip_loss = h.tip_loss;
  spec.aero.stations = h.stations;
  spec.aero.root_cutout = h.cutout;
  spec.aero.density = h.rho;
  AeroSectionSpec sec;
  sec.chord = h.chord;
  sec.airfoil = airfoil_file(h.cd0);
  spec.aero.sections = {sec};
  spec.equilibrium.tolerance = 1e-12;
  return spec;
}

}  // namespace colibri::test
