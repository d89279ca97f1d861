// The trim Jacobian from the orbit's sensitivity (analysis/trim_sensitivity.hpp) against
// central differences of converged periodic orbits (controls +- 1e-3 rad, each orbit shot to
// the periodicity tolerance 1e-9): the start's derivative dy_0/du (every fixed entry, scaled
// as the periodicity residual) and the derivative of thrust and mean hub moments de/du, for
// each control, on
// - the 4-blade elastic hingeless rotor (cases/hingeless_rotor_trim.yaml), whose controls act
//   through prescribed pitch bearings (constraint rows, multipliers): measured 4.6e-4 of
//   dy_0/du's largest entry (at a pitch bearing's multiplier) and 2.5e-5 of de/du;
// - 3 rigid flapping blades (cases/rigid_rotor_trim.yaml), whose controls act in the blade
//   aerodynamics: 1.9e-5 and 4.1e-5.
// The differences' own error dominates (the orbits' residual 1e-9 over the step 1e-3, and
// its truncation); the tolerances 2e-3 and 2e-4 leave a margin of 4 to 5 over it.
// Beneath both, one step's input columns (the derivative of y_{n+1} in the controls at
// fixed y_n, GeneralizedAlpha::set_input_perturbations) against central differences of the
// step (+- 1e-4 rad) from the orbit's start: within 1e-5 of the largest scaled entry
// (measured 1.7e-8 elastic, 1.0e-6 rigid).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/periodic_point.hpp"
#include "analysis/trim_sensitivity.hpp"
#include "io/case_reader.hpp"
#include "rotor/operating_point.hpp"
#include "solve/generalized_alpha.hpp"
#include "solve/newton.hpp"

using namespace colibri;

namespace {

// y_1 - y_0 in the tangent space at y_0 (as the shooting's residual).
Eigen::VectorXd start_difference(const Model& model, const OrbitStart& a, const OrbitStart& b) {
  const Eigen::Index n = model.dof_count();
  Eigen::VectorXd d(4 * n), dq(n);
  model.difference(a.state, b.state, dq);
  d.segment(0, n) = dq;
  for (size_t i = 0; i < model.nodes().size(); ++i) {
    const int k = model.first_dof(static_cast<int>(i));
    if (k < 0) continue;
    d.segment<3>(n + k) = b.state.nodes[i].v - a.state.nodes[i].v;
    d.segment<3>(n + k + 3) = b.state.nodes[i].w - a.state.nodes[i].w;
  }
  for (size_t i = 0; i < a.state.scalars.size(); ++i)
    d[n + model.scalar_dof(static_cast<int>(i))] = b.state.scalars[i].v - a.state.scalars[i].v;
  d.segment(2 * n, n) = b.accelerations - a.accelerations;
  d.segment(3 * n, n) = b.algorithmic - a.algorithmic;
  return d;
}

struct Check {
  double step_error = 0.0;      // of one step's input columns, relative
  double start_error = 0.0;     // largest scaled entry of dy_0/du's error, relative
  double jacobian_error = 0.0;  // of de/du, relative to its largest entry
};

Check check_case(const std::string& path, double delta) {
  CaseSpec spec = read_case(path);
  spec.analysis = "periodic";
  const std::unique_ptr<RotorModel> rotor = build_rotor_model(spec);
  const Model& model = rotor->model;
  const OperatingPoint op = case_operating_point(spec);
  NewtonSolver newton(model);
  PointWorkspace workspace{newton};
  const PointOutcome p =
      periodic_point(spec, *rotor, op, WarmStart{operating_state(*rotor, op), 0.0, 0.0}, workspace);
  if (p.status != PointStatus::converged) {
    ADD_FAILURE() << p.message;
    return {1.0, 1.0};
  }
  ShootingOptions options = shooting_options(spec.periodic);
  options.settle_revolutions = 0;
  ShootingWorkspace shooting;
  const PeriodicOrbit orbit = solve_periodic_orbit(
      *rotor, op, OrbitStart{p.state, p.accelerations, p.algorithmic}, options, shooting);
  EXPECT_TRUE(orbit.converged) << orbit.message;

  const Eigen::Vector3d u(op.controls.theta0, op.controls.theta1c, op.controls.theta1s);
  const TrimPointOf point_of = [&](const Eigen::VectorXd& v) {
    OperatingPoint o = op;
    o.controls.theta0 = v[0];
    o.controls.theta1c = v[1];
    o.controls.theta1s = v[2];
    return o;
  };
  const double R = rotor->aero->tip_radius;
  const TrimErrorsOf errors_of = [&](const OperatingPoint& o, const PeriodicOrbit& orb) {
    const OrbitRecord r = orbit_record(*rotor, o, orb);
    return Eigen::Vector3d(r.thrust / 1e4, r.air_moment.x() / (1e4 * R), r.air_moment.y() / (1e4 * R))
        .eval();
  };
  const OrbitSensitivity s =
      orbit_sensitivity(*rotor, u, point_of, errors_of, orbit, options, 1e-4, shooting);
  EXPECT_TRUE(s.ok) << s.message;

  const std::vector<int> kept = fixed_entries(model);
  const double h = 2.0 * M_PI / op.omega / options.steps_per_revolution;
  const Eigen::VectorXd scale = entry_scales(model, h);
  Check c;

  // One step's input columns (GeneralizedAlpha::set_input_perturbations) against central
  // differences (+- 1e-4 rad) of the step from the orbit's start.
  {
    GeneralizedAlphaOptions ga;
    ga.rho_inf = options.rho_inf;
    ga.tolerance = options.step_tolerance;
    ga.max_iterations = 40;
    ga.exact_rotation_tangent = true;
    auto step_at = [&](const Eigen::VectorXd& v, const std::vector<const InputSchedule*>* inputs,
                       StepTransition* transition) {
      GeneralizedAlpha g(model, ga);
      const SteadySchedule schedule(*rotor, point_of(v));
      OrbitStart end = orbit.start;
      schedule.set(0.0, end.state);
      g.set_algorithmic_state(orbit.start.accelerations, orbit.start.algorithmic);
      g.set_input_perturbations(inputs, 1e-6);
      const StepStatus st = g.step(end.state, h, schedule);
      EXPECT_TRUE(st.converged) << st.message;
      if (transition) {
        EXPECT_TRUE(g.capture_last_step_transition(end.state, *transition));
      }
      end.accelerations = g.accelerations();
      end.algorithmic = g.algorithmic_accelerations();
      return end;
    };
    std::vector<SteadySchedule> perturbed;
    for (int j = 0; j < 3; ++j) {
      Eigen::VectorXd v = u;
      v[j] += 1e-6;
      perturbed.emplace_back(*rotor, point_of(v));
    }
    std::vector<const InputSchedule*> inputs;
    for (const SteadySchedule& s : perturbed) inputs.push_back(&s);
    StepTransition transition;
    const OrbitStart end = step_at(u, &inputs, &transition);
    const Eigen::MatrixXd& G = transition.input_columns();
    EXPECT_EQ(G.cols(), 3);
    for (int j = 0; j < 3 && G.cols() == 3; ++j) {
      Eigen::VectorXd up = u, down = u;
      up[j] += 1e-4;
      down[j] -= 1e-4;
      const Eigen::VectorXd fd = (start_difference(model, end, step_at(up, nullptr, nullptr)) -
                                  start_difference(model, end, step_at(down, nullptr, nullptr))) /
                                 2e-4;
      const Eigen::VectorXd err = ((fd - G.col(j)).cwiseQuotient(scale))(kept);
      const double ref = (fd.cwiseQuotient(scale))(kept).cwiseAbs().maxCoeff();
      std::printf("control %d, one step: input column error %.2e of %.3e\n", j,
                  err.cwiseAbs().maxCoeff(), ref);
      c.step_error = std::max(c.step_error, err.cwiseAbs().maxCoeff() / ref);
    }
  }
  std::printf("%s\n", path.c_str());
  for (int j = 0; j < 3; ++j) {
    // Central differences of orbits converged to the periodicity tolerance 1e-9 (the map's
    // own noise floor is near 1e-10: the step's Newton tolerance).
    PeriodicOrbit moved[2];
    Eigen::VectorXd v[2] = {u, u};
    for (int side = 0; side < 2; ++side) {
      v[side][j] += side == 0 ? delta : -delta;
      ShootingWorkspace w;
      moved[side] = solve_periodic_orbit(*rotor, point_of(v[side]), orbit.start, options, w);
      EXPECT_TRUE(moved[side].converged) << moved[side].message;
    }
    const Eigen::VectorXd fd = (start_difference(model, orbit.start, moved[0].start) -
                                start_difference(model, orbit.start, moved[1].start)) /
                               (2.0 * delta);
    const Eigen::VectorXd err = ((fd - s.start.col(j)).cwiseQuotient(scale))(kept);
    const Eigen::VectorXd ref = (fd.cwiseQuotient(scale))(kept);
    Eigen::Index worst = 0;
    err.cwiseAbs().maxCoeff(&worst);
    const int e = kept[static_cast<size_t>(worst)], n = static_cast<int>(model.dof_count());
    std::printf("control %d: dy0/du error %.3e of %.3e (worst: part %d, dof %d, kind %d)\n", j,
                err.cwiseAbs().maxCoeff(), ref.cwiseAbs().maxCoeff(), e / n, e % n,
                static_cast<int>(model.dof_map().kind(e % n)));
    c.start_error = std::max(c.start_error, err.cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff());
    const Eigen::VectorXd dj =
        (errors_of(point_of(v[0]), moved[0]) - errors_of(point_of(v[1]), moved[1])) / (2.0 * delta);
    std::printf("  de/du: sensitivity %.6e %.6e %.6e, differences %.6e %.6e %.6e\n",
                s.jacobian(0, j), s.jacobian(1, j), s.jacobian(2, j), dj[0], dj[1], dj[2]);
    std::printf("  relative errors: dy0/du %.2e, de/du %.2e\n",
                err.cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff(),
                (dj - s.jacobian.col(j)).cwiseAbs().maxCoeff() / dj.cwiseAbs().maxCoeff());
    c.jacobian_error = std::max(c.jacobian_error, (dj - s.jacobian.col(j)).cwiseAbs().maxCoeff() /
                                                      dj.cwiseAbs().maxCoeff());
  }
  return c;
}

}  // namespace

TEST(TrimSensitivity, ElasticRotorWithPrescribedPitchBearings) {
  const Check c = check_case("cases/hingeless_rotor_trim.yaml", 1e-3);
  EXPECT_LE(c.step_error, 1e-5);
  EXPECT_LE(c.start_error, 2e-3);
  EXPECT_LE(c.jacobian_error, 2e-4);
}

TEST(TrimSensitivity, RigidBladesWithControlsInTheAerodynamics) {
  const Check c = check_case("cases/rigid_rotor_trim.yaml", 1e-3);
  EXPECT_LE(c.step_error, 1e-5);
  EXPECT_LE(c.start_error, 2e-3);
  EXPECT_LE(c.jacobian_error, 2e-4);
}
