#include "analysis/periodic_point.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "analysis/equilibrium.hpp"
#include "analysis/time_record.hpp"
#include "rotor/operating_point.hpp"

namespace colibri {

ShootingOptions shooting_options(const PeriodicSpec& spec) {
  ShootingOptions o;
  o.steps_per_revolution = spec.steps_per_revolution;
  o.rho_inf = spec.rho_inf;
  o.tolerance = spec.tolerance;
  o.max_iterations = spec.max_iterations;
  o.settle_revolutions = spec.settle_revolutions;
  o.step_tolerance = spec.step_tolerance;
  o.jacobian = spec.jacobian == "dense"    ? ShootingJacobian::dense
               : spec.jacobian == "krylov" ? ShootingJacobian::krylov
                                           : ShootingJacobian::automatic;
  return o;
}

bool orbit_guess(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                 const WarmStart& warm, PointWorkspace& workspace, OrbitStart& guess,
                 Equilibrium& frozen, std::string& message) {
  const Eigen::Index n = rotor.model.dof_count();
  if (warm.accelerations.size() == n && warm.algorithmic.size() == n) {
    guess.state = warm.state;
    set_controls(rotor, op.controls, guess.state);
    guess.accelerations = warm.accelerations;
    guess.algorithmic = warm.algorithmic;
    // The first guess is the previous point's orbit (a converged state, not an equilibrium).
    ContinuationStatus previous;
    previous.converged = true;
    frozen = record_equilibrium(rotor, guess.state, op.omega, previous);
    return true;
  }
  // The equilibrium in the axial part of the flight condition (its edgewise part removed):
  // a guess that a revolution or two settle. (Frozen at an azimuth in edgewise flight, a
  // blade of the retreating side can find a wrong equilibrium: at mu = 0.5 a rigid blade
  // frozen at 120 deg flaps over the top, beta = 4.9 rad.)
  FlightCondition axial;
  axial.climb_velocity =
      op.flight.forward_velocity * std::sin(op.flight.shaft_tilt) + op.flight.climb_velocity;
  guess.state = warm.state;
  guess.state.controls = op.controls;
  guess.state.flight = axial;
  const ContinuationStatus status =
      continue_equilibrium(rotor, workspace.newton, guess.state, warm.omega, op.omega, warm.load,
                           1.0, spec.equilibrium);
  frozen = record_equilibrium(rotor, guess.state, op.omega, status);
  guess.state.flight = op.flight;
  if (!status.converged) {
    message = "the equilibrium frozen at azimuth 0 (the orbit's first guess) did not converge: " +
              status.message;
    return false;
  }
  guess.accelerations.resize(0);
  guess.algorithmic.resize(0);
  return true;
}

namespace {

// The load of the rotor on the hub in the non-rotating shaft frame F: minus the sum of the
// loads the roots' supports exert on the blades, their moments taken about the hub centre
// (the origin of H), turned from H to F by the azimuth.
Vec6 hub_loads(const RotorModel& rotor, const State& s, RootLoads& root_loads) {
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (size_t b = 0; b < rotor.blades.size(); ++b) {
    const Vec6 support = root_loads.in_hub_frame(s, b);
    const Vec3& x = s.nodes[static_cast<size_t>(rotor.blades[b].root_node)].x;
    force -= support.head<3>();
    moment -= support.tail<3>() + x.cross(support.head<3>());
  }
  const Mat3 P = Eigen::AngleAxisd(s.frame.azimuth, Vec3::UnitZ()).toRotationMatrix();
  Vec6 out;
  out << P * force, P * moment;
  return out;
}

// Means and harmonics of the hub loads over the N distinct azimuths of the orbit.
void hub_harmonics(int blades, OrbitRecord& r) {
  const Eigen::Index N = r.hub_loads.rows() - 1;
  r.hub_mean = r.hub_loads.topRows(N).colwise().mean().transpose();
  r.hub_other_harmonics = 0.0;
  for (int h = 1; h <= blades && 2 * h < N; ++h) {
    Vec6 c = Vec6::Zero(), s = Vec6::Zero();
    for (Eigen::Index k = 0; k < N; ++k) {
      const double psi = h * r.azimuth[k];
      c += 2.0 / N * std::cos(psi) * r.hub_loads.row(k).transpose();
      s += 2.0 / N * std::sin(psi) * r.hub_loads.row(k).transpose();
    }
    const Vec6 amplitude = (c.array().square() + s.array().square()).sqrt();
    if (h == blades)
      r.hub_nrev = amplitude;
    else
      r.hub_other_harmonics = std::max(r.hub_other_harmonics, amplitude.maxCoeff());
  }
}

}  // namespace

OrbitRecord orbit_record(const RotorModel& rotor, const OperatingPoint& op,
                         const PeriodicOrbit& orbit) {
  OrbitRecord r;
  r.present = true;
  r.theta0 = op.controls.theta0;
  r.theta1c = op.controls.theta1c;
  r.theta1s = op.controls.theta1s;
  r.forward_velocity = op.flight.forward_velocity;
  r.shaft_tilt = op.flight.shaft_tilt;
  r.shaft_roll = op.flight.shaft_roll;
  const double tip_speed = op.omega * (rotor.aero ? rotor.aero->tip_radius : 1.0);
  r.advance_ratio = op.flight.forward_velocity * std::cos(op.flight.shaft_tilt) / tip_speed;
  r.iterations = orbit.iterations;
  r.revolutions = orbit.revolutions;
  r.transition_revolutions = orbit.transition_revolutions;
  r.krylov_iterations = orbit.krylov_iterations;
  r.residual = orbit.residual;
  const auto rows = static_cast<Eigen::Index>(orbit.states.size());
  const auto blades = static_cast<Eigen::Index>(rotor.blades.size());
  r.steps_per_revolution = static_cast<int>(rows) - 1;
  r.azimuth.resize(rows);
  r.flap.resize(rows, blades);
  r.tip_deflection.resize(rows, 3);
  r.root_loads.resize(rows, 6);
  r.thrust_history.resize(rows);
  r.power_history.resize(rows);
  RootLoads root_loads(rotor);
  TimeRecord rec;
  const bool rigid = !rotor.blades.empty() && rotor.blades[0].nodes.empty();
  if (!rigid) r.hub_loads.resize(rows, 6);
  for (Eigen::Index k = 0; k < rows; ++k) {
    const State& s = orbit.states[static_cast<size_t>(k)];
    const double psi = 2.0 * M_PI * static_cast<double>(k) / static_cast<double>(rows - 1);
    fill_record(rotor, s, op.omega, psi, root_loads, rec);
    r.azimuth[k] = psi;
    for (Eigen::Index b = 0; b < blades; ++b) {
      // The flap angle: of the stick from hinge to tip (rigid), of the tip seen from the
      // shaft (elastic), above the hub plane.
      const Vec3 tip = rigid ? Vec3(rec.positions.row(2 * b + 1) - rec.positions.row(2 * b))
                             : Vec3(rec.positions.row(rotor.blades[static_cast<size_t>(b)].nodes.back()));
      r.flap(k, b) = std::atan2(tip.z(), std::hypot(tip.x(), tip.y()));
    }
    if (!rigid) r.hub_loads.row(k) = hub_loads(rotor, s, root_loads).transpose();
    if (k + 1 < rows) {  // the record's air loads, turned from H to F
      const Mat3 P = Eigen::AngleAxisd(s.frame.azimuth, Vec3::UnitZ()).toRotationMatrix();
      r.air_force += P * rec.air_force;
      r.air_moment += P * rec.air_moment;
      r.induced_power += rec.induced_power;
      r.parasite_power += rec.parasite_power;
      r.profile_power += rec.profile_power;
    }
    r.tip_deflection.row(k) = rec.tip_deflection.row(0);
    r.root_loads.row(k) = rec.root_loads.row(0);
    if (k == 0) {
      r.airload_radius = rec.airload_radius;
      r.airload_m2cn.resize(rows, rec.airload_m2cn.size());
      r.airload_m2cm.resize(rows, rec.airload_m2cm.size());
    }
    if (rec.airload_m2cn.size() == r.airload_m2cn.cols()) {
      r.airload_m2cn.row(k) = rec.airload_m2cn.transpose();
      r.airload_m2cm.row(k) = rec.airload_m2cm.transpose();
    }
    r.thrust_history[k] = rec.thrust;  // the record's rotor performance
    r.power_history[k] = rec.power;
    if (k + 1 < rows) {  // means and harmonics over the N distinct azimuths
      r.thrust += rec.thrust;
      r.power += rec.power;
      const double psi1 = psi + rotor.blades[0].azimuth;
      r.flap0 += r.flap(k, 0);
      r.flap1c += 2.0 * r.flap(k, 0) * std::cos(psi1);
      r.flap1s += 2.0 * r.flap(k, 0) * std::sin(psi1);
    }
  }
  const double N = static_cast<double>(rows - 1);
  for (double* x : {&r.thrust, &r.power, &r.flap0, &r.flap1c, &r.flap1s, &r.induced_power,
                    &r.parasite_power, &r.profile_power})
    *x /= N;
  r.air_force /= N;
  r.air_moment /= N;
  if (!rigid) hub_harmonics(static_cast<int>(blades), r);
  if (rotor.aero) {  // coefficients of the means, as rotor_performance makes them
    const double R = rotor.aero->tip_radius, A = M_PI * R * R, V = op.omega * R;
    r.ct = r.thrust / (rotor.aero->density * A * V * V);
    r.cp = r.power / (rotor.aero->density * A * V * V * V);
    r.ch = r.hub_mean[0] / (rotor.aero->density * A * V * V);
    r.cy = r.hub_mean[1] / (rotor.aero->density * A * V * V);
  }
  return r;
}

PointOutcome periodic_point(const CaseSpec& spec, const RotorModel& rotor,
                            const OperatingPoint& op, const WarmStart& warm,
                            PointWorkspace& workspace) {
  PointOutcome out;
  out.point.omega = op.omega;
  out.point.collective = op.controls.theta0;
  OrbitStart guess;
  if (!orbit_guess(spec, rotor, op, warm, workspace, guess, out.point.equilibrium, out.message))
    return out;
  ShootingWorkspace shooting;
  const PeriodicOrbit orbit =
      solve_periodic_orbit(rotor, op, guess, shooting_options(spec.periodic), shooting);
  if (!orbit.converged) {
    out.message = "periodic orbit: " + orbit.message;
    return out;
  }
  out.point.orbit = orbit_record(rotor, op, orbit);
  out.state = orbit.start.state;
  out.accelerations = orbit.start.accelerations;
  out.algorithmic = orbit.start.algorithmic;
  out.status = PointStatus::converged;
  return out;
}

}  // namespace colibri
