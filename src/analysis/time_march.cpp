#include "analysis/time_march.hpp"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "analysis/equilibrium.hpp"
#include "analysis/rotor_speed.hpp"
#include "analysis/time_record.hpp"
#include "math/rotation.hpp"
#include "rotor/operating_point.hpp"
#include "rotor/rotor_model.hpp"
#include "rotor/rotor_performance.hpp"
#include "solve/generalized_alpha.hpp"
#include "structure/joint.hpp"

namespace colibri {

namespace {

// The march's inputs: the rotor speed history, the case's controls and flight condition,
// the loads on.
class MarchSchedule final : public InputSchedule {
 public:
  MarchSchedule(const RotorModel& rotor, const RotorSpeed& speed, const OperatingPoint& op)
      : rotor_(rotor), speed_(speed), op_(op) {}
  void set(double t, State& state) const override {
    state.frame = hub_motion(op_.flight, speed_.omega(t), speed_.azimuth(t));
    state.frame.omega_dot = speed_.omega_dot(t) * Vec3::UnitZ();
    state.flight = op_.flight;
    state.load_factor = 1.0;
    set_controls(rotor_, op_.controls, state);
  }

 private:
  const RotorModel& rotor_;
  const RotorSpeed& speed_;
  OperatingPoint op_;
};

}  // namespace

MarchSummary run_march(const CaseSpec& spec, const MarchStart& on_start,
                       const RecordObserver& observer) {
  const auto t0 = std::chrono::steady_clock::now();
  MarchSummary summary;
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  for (size_t b = 0; b < rotor->blades.size(); ++b)
    summary.blade_nodes.push_back(
        rotor->blades[b].nodes.empty()
            ? std::vector<int>{static_cast<int>(2 * b), static_cast<int>(2 * b + 1)}  // sticks
            : rotor->blades[b].nodes);
  for (const Scalar& s : rotor->model.scalars()) summary.coordinate_labels.push_back(s.label);
  for (const BladeNodes& bn : rotor->blades)
    for (const Joint* j : bn.hinges) summary.coordinate_labels.push_back(j->label() + ".angle");
  if (on_start) on_start(summary.blade_nodes, summary.coordinate_labels);
  const RotorSpeed speed(spec.speed);
  OperatingPoint op = rotor->case_point;
  op.omega = speed.omega(0.0);
  const MarchSchedule data(*rotor, speed, op);

  State state = operating_state(*rotor, op);
  state.time = 0.0;
  if (spec.march.start == "equilibrium") {
    NewtonSolver newton(rotor->model);
    const ContinuationStatus st = continue_equilibrium(*rotor, newton, state, 0.0, speed.omega(0.0),
                                                       0.0, 1.0, spec.equilibrium);
    if (!st.converged) {
      summary.message = "initial equilibrium at t = 0 did not converge: " + st.message;
      return summary;
    }
  }
  // Initial disturbances of generalized coordinates (labels validated by the reader).
  for (const auto& [label, value] : spec.march.initial)
    for (size_t i = 0; i < rotor->model.scalars().size(); ++i)
      if (rotor->model.scalars()[i].label == label) state.scalars[i].q = value;
  GeneralizedAlphaOptions opt;
  opt.rho_inf = spec.march.rho_inf;
  opt.tolerance = spec.march.tolerance;
  GeneralizedAlpha integrator(rotor->model, opt);
  if (!integrator.initialize(state, data)) {
    summary.message =
        "the mass matrix is singular: no consistent initial accelerations "
        "(a node without mass or rotary inertia)";
    return summary;
  }
  RootLoads root_loads(*rotor);
  TimeRecord rec;
  const int total = static_cast<int>(std::ceil(spec.march.t_end / spec.march.dt - 1e-9));
  fill_record(*rotor, state, speed.omega(state.time), speed.azimuth(state.time), root_loads, rec);
  if (observer) observer(rec, 0, total);
  for (int n = 1; n <= total; ++n) {
    const double h = std::min(spec.march.dt, spec.march.t_end - state.time);
    const StepStatus st = integrator.step(state, h, data);
    if (!st.converged) {
      summary.message = st.message;
      break;
    }
    summary.steps = n;
    summary.time = state.time;
    summary.newton_iterations += st.iterations;
    summary.factorizations += st.factorizations;
    if (st.substeps > 1) ++summary.cut_steps;
    if (n % spec.march.output_every == 0 || n == total) {
      fill_record(*rotor, state, speed.omega(state.time), speed.azimuth(state.time), root_loads, rec);
      rec.newton_iterations = st.iterations;
      rec.factorizations = st.factorizations;
      rec.substeps = st.substeps;
      if (observer) observer(rec, n, total);
    }
  }
  fill_record(*rotor, state, speed.omega(state.time), speed.azimuth(state.time), root_loads,
              summary.last);
  summary.completed = summary.steps == total;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

std::string march_summary_json(const CaseSpec& spec, const MarchSummary& s) {
  nlohmann::json j;
  j["case"] = spec.path;
  j["analysis"] = "march";
  j["completed"] = s.completed;
  j["message"] = s.message;
  j["steps"] = s.steps;
  j["time"] = s.time;
  j["revolutions"] = s.last.azimuth / (2.0 * M_PI);
  j["newton_iterations"] = s.newton_iterations;
  j["factorizations"] = s.factorizations;
  j["cut_steps"] = s.cut_steps;
  j["seconds"] = s.seconds;
  nlohmann::json blades = nlohmann::json::array();
  for (Eigen::Index b = 0; b < s.last.tip_deflection.rows(); ++b) {
    nlohmann::json blade;
    blade["tip_deflection_m"] = {s.last.tip_deflection(b, 0), s.last.tip_deflection(b, 1),
                                 s.last.tip_deflection(b, 2)};
    std::vector<double> loads(6);
    for (int k = 0; k < 6; ++k) loads[static_cast<size_t>(k)] = s.last.root_loads(b, k);
    blade["root_loads"] = loads;
    blades.push_back(blade);
  }
  j["final"] = {{"omega_rad_s", s.last.omega}, {"blades", blades}};
  if (spec.aero.enabled)
    j["final"]["rotor"] = {{"thrust", s.last.thrust},
                           {"power", s.last.power},
                           {"inflow", s.last.inflow},
                           {"mach_out_of_range", s.last.mach_out_of_range},
                           {"bemt_unconverged", s.last.bemt_unconverged}};
  return j.dump(2) + "\n";
}

std::string march_summary_table(const CaseSpec& spec, const MarchSummary& s) {
  std::ostringstream os;
  os << "case: " << spec.path << "\nanalysis: march, " << (s.completed ? "completed" : "stopped")
     << " at t = " << s.time << " s (" << s.steps << " steps, " << s.last.azimuth / (2.0 * M_PI)
     << " revolutions)\n";
  if (!s.message.empty()) os << "  stopped: " << s.message << "\n";
  os << "  Newton: " << s.newton_iterations << " iterations ("
     << (s.steps ? static_cast<double>(s.newton_iterations) / s.steps : 0.0) << " per step), "
     << s.factorizations << " factorizations, " << s.cut_steps << " cut steps; " << s.seconds
     << " s compute (" << (s.steps ? 1e3 * s.seconds / s.steps : 0.0) << " ms per step)\n";
  os << "  final Omega " << s.last.omega << " rad/s\n";
  if (spec.aero.enabled)
    os << "  final rotor: thrust " << s.last.thrust << " N, power " << s.last.power << " W, inflow "
       << s.last.inflow << " m/s\n";
  os << "  blade   tip axial [m]   tip lag [m]    tip flap [m]   root force x/y/z [N]            "
        "root moment x/y/z [N m]\n";
  os << std::scientific << std::setprecision(4);
  for (Eigen::Index b = 0; b < s.last.tip_deflection.rows(); ++b) {
    os << "  " << std::setw(5) << b + 1;
    for (int k = 0; k < 3; ++k) os << "  " << std::setw(12) << s.last.tip_deflection(b, k);
    for (int k = 0; k < 6; ++k) os << "  " << std::setw(11) << s.last.root_loads(b, k);
    os << "\n";
  }
  if (s.last.root_loads.size() > 0 && s.last.root_loads.array().isNaN().all()) {
    os << "  (rigid blades: root loads are not computed; the generalized coordinates are)\n";
    os << std::defaultfloat << std::setprecision(6);
    for (Eigen::Index i = 0; i < s.last.coordinates.size(); ++i)
      os << "  " << s.coordinate_labels[static_cast<size_t>(i)] << " = " << s.last.coordinates[i]
         << "\n";
  }
  return os.str();
}

}  // namespace colibri
