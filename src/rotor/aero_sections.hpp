// The aerodynamic sections of a blade, for both blade kinds (elastic strips and rigid
// blades): one place that reads each airfoil table once and gives the section at a span
// station (chord and aerodynamic-centre offset linear between the case's sections, the
// airfoil blended linearly from the inboard section's table to the outboard one's), and
// the momentum inflow's starting guess.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "aero/airfoil_table.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

struct AeroSection {
  double chord = 0.0;      // [m]
  double ac_offset = 0.0;  // [m]
  const AirfoilTable* airfoil = nullptr;
  const AirfoilTable* airfoil_outboard = nullptr;  // blended in with weight `blend`
  double blend = 0.0;
};

class AeroSections {
 public:
  // Reads the tables the sections name (throws InputError naming a broken table's file and
  // line); the tables are appended to `airfoils`, which owns them.
  AeroSections(const AeroSpec& spec, std::vector<std::shared_ptr<const AirfoilTable>>& airfoils);
  // The section at span station s (from the blade root, or the hinge of a rigid blade) [m].
  AeroSection at(double s) const;
  // The sections' mean chord [m] (for the solidity of the inflow guess).
  double mean_chord() const;

 private:
  const AeroSpec& spec_;
  std::vector<const AirfoilTable*> tables_;  // one per section
};

// Hover momentum and blade-element theory with a = 2 pi (Leishman 3.3): the inflow ratio
// lambda for solidity times lift slope `sa` and the pitch at 0.75 R `theta` [rad].
double hover_inflow_ratio(double sa, double theta);

}  // namespace colibri
