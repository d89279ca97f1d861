// Time march (analysis "march"): the rotor under a prescribed speed history Omega(t) and
// time-varying loads, integrated by the Lie-group generalized-alpha scheme
// (solve/generalized_alpha.hpp), started from the equilibrium at the t = 0 speed and loads
// or from rest, with an observer called after every recorded step.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/results.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

struct MarchSummary {
  bool completed = false;
  int steps = 0;
  double time = 0.0;  // reached [s]
  long newton_iterations = 0;
  long factorizations = 0;
  int cut_steps = 0;     // steps that needed step cutting
  double seconds = 0.0;  // compute time [s]
  std::string message;   // why it stopped early
  TimeRecord last;       // the final record
  std::vector<std::vector<int>> blade_nodes;
  std::vector<std::string> coordinate_labels;  // the model's scalars (TimeRecord::coordinates)
};

// Called with each record and the step count so far / in total.
using RecordObserver = std::function<void(const TimeRecord&, int step, int total)>;
// Called once the model is built, before the first record (e.g. to open the output file).
// blade_nodes: rows of TimeRecord::positions per blade (rigid blades: hinge and tip);
// coordinate_labels: the labels of TimeRecord::coordinates.
using MarchStart = std::function<void(const std::vector<std::vector<int>>& blade_nodes,
                                      const std::vector<std::string>& coordinate_labels)>;

MarchSummary run_march(const CaseSpec& spec, const MarchStart& on_start,
                       const RecordObserver& observer);

// JSON text of a march summary (for --summary).
std::string march_summary_json(const CaseSpec& spec, const MarchSummary& summary);
// Readable terminal summary.
std::string march_summary_table(const CaseSpec& spec, const MarchSummary& summary);

}  // namespace colibri
