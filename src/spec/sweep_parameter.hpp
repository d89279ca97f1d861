// The case parameters a parameter sweep (analysis parameter_sweep) can vary, each with its
// case-file unit, accepted range and what it needs in the case: a name as written in the
// case file, e.g. rotor.rigid_blade.damper.
#pragma once

#include <string>
#include <vector>

#include "spec/case_spec.hpp"

namespace colibri {

struct SweepParameter {
  std::string name;      // dotted case key
  std::string unit;      // in the case file
  double to_si = 1.0;    // SI value = case value * to_si
  double min = 0.0, max = 0.0;
  bool min_open = false;  // min excluded (stiffness, mass: > 0)
  std::string meaning;
  std::string needs;                          // what the case must have ("" = anything)
  bool (*applies)(const CaseSpec&) = nullptr;  // whether the case has it
  void (*apply)(CaseSpec&, double si) = nullptr;
  // An input of the operating point (controls, flight condition): one built model serves
  // every value. Otherwise the value changes the model, which is built for each point.
  bool operating_point = false;
};

const std::vector<SweepParameter>& sweep_parameters();
const SweepParameter* find_sweep_parameter(const std::string& name);  // nullptr if unknown

}  // namespace colibri
