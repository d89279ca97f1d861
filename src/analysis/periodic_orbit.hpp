// The periodic steady state of a rotor at a given operating point ("periodic orbit"), by
// Newton shooting on the time integrator's own discrete map over one revolution
// (DESIGN.md: periodic trim; docs/formulation.md, "Periodic orbit by shooting").
//
// The unknown is the integrator's full state at azimuth 0, y = (q, v, vdot, a) (positions
// and orientations, velocities, accelerations, the algorithmic accelerations of the
// generalized-alpha scheme), so that the orbit is a fixed point of the very map the march
// follows: y = F(y), F = N steps of size T/N, T = 2 pi / Omega. Newton on F(y) - y uses
// Phi - I, Phi = dF/dy the product of the exact step transitions, captured once per Newton
// revolution (GeneralizedAlpha::capture_last_step_transition, LinearizedRevolution) and
// then applied: formed on the fixed entries and factored (dense, small models) or by GMRES
// on the stored transitions (krylov, ShootingJacobian). The residual is the tangent-space
// difference y_N - y_0 (retract / difference for the orientations), each entry scaled by
// the size the time step resolves (lengths by the model size L, rates by L / h,
// accelerations by L / h^2, h the step; scalars by their scale): the periodicity residual is
// its largest entry.
//
// A solve reuses the factorization of Phi - I (or the stored transitions) that its workspace
// holds from an earlier solve
// (a chord iteration, no transitions integrated) while the residual falls fast: the trim's
// control perturbations and iterates pay plain revolutions (each point of a sweep starts a
// workspace of its own).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>
#include <vector>

#include "analysis/linearized_revolution.hpp"
#include "model/input_schedule.hpp"
#include "model/state.hpp"
#include "rotor/rotor_model.hpp"

namespace colibri {

// The inputs over a revolution at a steady operating point: azimuth Omega t, the controls
// (set at each blade's azimuth) and the flight condition.
class SteadySchedule final : public InputSchedule {
 public:
  SteadySchedule(const RotorModel& rotor, const OperatingPoint& op) : rotor_(rotor), op_(op) {}
  void set(double t, State& state) const override;

 private:
  const RotorModel& rotor_;
  OperatingPoint op_;
};

// How the shooting solves its Newton correction with Phi - I: dense forms Phi from the
// stored step transitions (one column per fixed entry) and factors Phi - I; krylov runs
// GMRES on it, one application of the stored transitions per iteration; automatic is
// krylov above kDenseShootingLimit fixed entries.
enum class ShootingJacobian { automatic, dense, krylov };
constexpr int kDenseShootingLimit = 400;

struct ShootingOptions {
  int steps_per_revolution = 180;
  double rho_inf = 0.9;          // periodic work: < 1, or parasitic multipliers sit at -1
  double tolerance = 1e-9;       // on the scaled periodicity residual
  int max_iterations = 20;       // Newton (and chord) revolutions
  int settle_revolutions = 1;    // plain revolutions marched before Newton starts
  double step_tolerance = 1e-11; // the integrator's Newton, relative to the model size
  // false: no Newton, the march goes on revolution by revolution until the same residual
  // is met (the march to settlement that shooting replaces: benchmarks compare the two).
  bool newton = true;
  ShootingJacobian jacobian = ShootingJacobian::automatic;
  double krylov_tolerance = 1e-8;  // GMRES, relative to the scaled residual
};

// The integrator's state at azimuth 0: q and v in `state`, vdot and a beside it (empty:
// consistent accelerations are computed from the state, a = vdot).
struct OrbitStart {
  State state;
  Eigen::VectorXd accelerations;  // vdot, dof_count()
  Eigen::VectorXd algorithmic;    // a, dof_count()
};

// The factorization of Phi - I (in the scaled entries; dense) or the step transitions it
// is applied with (krylov), kept from one solve to the next (the chord iterations).
struct ShootingWorkspace {
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool valid = false;
  double rcond = 0.0;  // reciprocal condition estimate of Phi - I when factored
  // The step transitions of the last revolution integrated with them (its monodromy).
  LinearizedRevolution revolution;
};

struct PeriodicOrbit {
  bool converged = false;
  std::string message;       // why not
  OrbitStart start;          // the orbit's state at azimuth 0
  std::vector<State> states; // the converged revolution: steps_per_revolution + 1 states
  double residual = 0.0;     // scaled periodicity residual of that revolution
  int iterations = 0;        // Newton and chord iterations
  int revolutions = 0;       // integrated, settling included
  int transition_revolutions = 0;  // of which with the step transitions
  long step_iterations = 0;  // the integrator's Newton iterations, all steps
  bool krylov = false;       // the corrections came from GMRES (else a dense Phi - I)
  int krylov_iterations = 0; // GMRES iterations, all corrections (one application each)
};

// Phi - I of a linearized revolution on the fixed entries `kept`, in their scales `scale`
// (S^-1 (Phi - I) S), formed from the stored transitions and factored into workspace.lu,
// with its reciprocal condition (valid when above 1e-14): the dense correction. False when
// the monodromy is not finite.
bool factor_periodicity_jacobian(const LinearizedRevolution& revolution,
                                 const std::vector<int>& kept, const Eigen::VectorXd& scale,
                                 ShootingWorkspace& workspace);

// The orbit at `op` from `guess` (an equilibrium frozen at azimuth 0, or a previous orbit).
// `workspace` may carry a factorization from an earlier solve (reused while it works).
PeriodicOrbit solve_periodic_orbit(const RotorModel& rotor, const OperatingPoint& op,
                                   const OrbitStart& guess, const ShootingOptions& options,
                                   ShootingWorkspace& workspace);

// The size every entry of y = (q, v, vdot, a) is measured against at the step h (the
// periodicity residual's scaling, see the .cpp), 4 dof_count() entries.
Eigen::VectorXd entry_scales(const Model& model, double h);

// The entries of y that an orbit fixes, as indices into y = (q, v, vdot, a) of 4 dof_count()
// entries: all but the rates of algebraic states and multipliers (see the .cpp).
std::vector<int> fixed_entries(const Model& model);

// Parameters of the operating point whose effect on the revolution is wanted (the trim's
// unknowns): the operating points at p + step e_j, one per parameter.
struct InputPerturbations {
  std::vector<OperatingPoint> points;
  double step = 0.0;
};

// The linearized revolution along a converged orbit: the revolution from `start`
// integrated once more with each step's transition captured in `revolution` (then
// revolution.apply(Y, ..) is Phi Y, Phi the monodromy: Floquet analysis). False (with
// `message`) when a step fails.
// `states`, when given, receives the revolution's N + 1 states; with `inputs`, each
// transition carries its parameter columns too (LinearizedRevolution::apply_with_inputs).
bool linearize_orbit(const RotorModel& rotor, const OperatingPoint& op, const OrbitStart& start,
                     const ShootingOptions& options, LinearizedRevolution& revolution,
                     std::string& message, std::vector<State>* states = nullptr,
                     const InputPerturbations* inputs = nullptr);

// y + dy in the tangent space, as the shooting's Newton updates its start: q retracted
// (model.retract), v, vdot and a added; dy has 4 dof_count() entries.
void shift_start(const Model& model, OrbitStart& start, const Eigen::VectorXd& dy);
// A state moved by dq (retracted) and its rates by dv (dof_count() entries each).
void shift_state(const Model& model, State& state, const Eigen::VectorXd& dq,
                 const Eigen::VectorXd& dv);

// Phi Y along a converged orbit (linearize_orbit, then apply), in `history` (when given)
// the products after 0, 1, .., N steps.
bool propagate_along_orbit(const RotorModel& rotor, const OperatingPoint& op,
                           const OrbitStart& start, const ShootingOptions& options,
                           const Eigen::MatrixXd& Y, Eigen::MatrixXd& PhiY,
                           std::vector<Eigen::MatrixXd>* history, std::string& message);

}  // namespace colibri
