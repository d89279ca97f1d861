// The operating point on a built rotor: rotor speed, swashplate controls and flight
// condition are inputs of the state, never constants of the model (DESIGN.md: operating
// point and analyses). One model serves a whole collective, cyclic or forward-speed sweep,
// and a trim iterates on the controls without rebuilding anything.
//
// The controls pitch each elastic blade through its pitch bearing (a prescribed joint or a
// pitch link following theta_c: structure/joint.hpp); a blade with none is pitched at its
// root: a clamped root node is turned by the collective (set_controls), a root welded to a
// hub turns through the weld, which then follows the controls. Rigid blades take the pitch in
// their aerodynamics.
#pragma once

#include "spec/case_spec.hpp"
#include "rotor/rotor_model.hpp"

namespace colibri {

// The operating point a case file names (rotor.collective_deg and the cyclic, omega, the
// aerodynamics' flight condition).
OperatingPoint case_operating_point(const CaseSpec& spec);

// Sets the state's controls and what the model derives from them: the orientation of the
// clamped roots the controls turn. Their pitch is taken at the state's frame azimuth, so
// call it after setting the frame (a driven root has no cyclic: the case reader refuses
// cyclic pitch on a blade with no pitch bearing).
void set_controls(const RotorModel& rotor, const Controls& controls, State& state);

// Turns each blade rigidly about its pitch axis (through its pitch point) by the change of
// its pitch from the controls `from` to `to`, taken at the state's frame azimuth; the
// controls of the state are left as they are (set_controls sets them). The starting guess
// of a blade at new controls: operating_state turns the unstrained blade from zero pitch,
// the continuation of analysis/equilibrium.hpp turns the previous equilibrium.
void turn_blades(const RotorModel& rotor, const Controls& from, const Controls& to, State& state);

// The reference state at an operating point, at rest: the flight condition, the frame at
// op.omega (azimuth 0) and the controls set; every blade turned rigidly by the collective
// about its pitch axis (so that Newton starts from the pitched, unstrained blade); the
// inflow states at their starting guess for the collective.
State operating_state(const RotorModel& rotor, const OperatingPoint& op);

// Where results are reported (elastic blades): the blade root frame B turned by the
// collective about its span axis, and a node's reference position turned with it (the
// unstrained blade at that collective, pitched as a whole at its root).
Mat3 pitched_root_frame(const BladeNodes& blade, double theta0);
Vec3 pitched_reference(const RotorModel& rotor, const BladeNodes& blade, double theta0, int node);

}  // namespace colibri
