// The inputs a time integrator reads at time t besides the state (DESIGN.md: operating point
// and analyses): the hub-frame motion, the load factor and the controls. The analysis that
// owns them sets them on the state; the integrator calls set() at every time it evaluates
// the residual. A trim or a march of the rotor schedules the controls and the flight
// condition this way; tests use FunctionSchedule.
#pragma once

#include <functional>

#include "model/state.hpp"

namespace colibri {

class InputSchedule {
 public:
  virtual ~InputSchedule() = default;
  // Sets state.frame, state.load_factor and state.controls (and what the model derives from
  // them) at time t.
  virtual void set(double t, State& state) const = 0;
};

// A schedule from two functions of time: the frame motion and the load factor; the controls
// stay as they are on the state.
struct FunctionSchedule final : InputSchedule {
  std::function<HubFrameMotion(double)> frame;
  std::function<double(double)> load_factor;
  void set(double t, State& state) const override {
    state.frame = frame(t);
    state.load_factor = load_factor(t);
  }
};

}  // namespace colibri
