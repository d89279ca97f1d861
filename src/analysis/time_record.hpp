// The record of one instant of a rotor state (TimeRecord, analysis/results.hpp): tip
// deflections and root loads in each blade's root frame, node positions, generalized
// coordinates and the rotor's thrust and power. Shared by the time march and the periodic
// orbit (analysis/time_march.cpp, analysis/periodic_point.cpp).
#pragma once

#include <utility>
#include <vector>

#include "analysis/results.hpp"
#include "math/types.hpp"
#include "rotor/rotor_model.hpp"

namespace colibri {

// Root loads: the residual at a blade's (clamped) root node is the load its support exerts
// on the blade (r = inertia - internal - applied = support load; on hinges, the root hinge's
// reaction). Elements on the root node are found once.
class RootLoads {
 public:
  explicit RootLoads(const RotorModel& rotor);
  // Force and moment on blade `blade` in its root frame turned by the collective [N, N m].
  Vec6 operator()(const State& state, size_t blade);
  // The same load in the hub frame H, the moment about the blade's root node.
  Vec6 in_hub_frame(const State& state, size_t blade);

 private:
  const RotorModel& rotor_;
  std::vector<std::vector<std::pair<int, int>>> touching_;  // (element, local node)
  Eigen::VectorXd r_;
};

// Fills `rec` from `state` at rotor speed `omega` and azimuth `azimuth` (time from the state).
void fill_record(const RotorModel& rotor, const State& state, double omega, double azimuth,
                 RootLoads& root_loads, TimeRecord& rec);

}  // namespace colibri
