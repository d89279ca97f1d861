// An independent reference for the periodic flap response and the wind-tunnel trim of a
// rigid articulated blade in forward flight (issue 13, acceptance: "the periodic orbit equals
// an independent solution of the blade's flap equation written in the test"). It uses no
// colibri code (the standard library and Eigen only): the same physical assumptions as
// colibri's rigid-blade strip aerodynamics, written again from the equations, and solved by
// another method (classical RK4 over one revolution plus Newton shooting on the RK4 map),
// so that only the time discretization differs from the product's generalized-alpha orbit.
//
// The blade (what colibri builds from `rotor.rigid_blade {hinge: flap, hinge_offset: 0,
// length: R, mass: m}`): a uniform rod on a flap hinge on the shaft (e = 0), second moment
// I = m R^2 / 3 about the hinge (RigidBladeProperties::uniform_rod,
// src/structure/hinged_rigid_blade.cpp), no spring, no damper, no gravity (the product has
// none). Lock number gamma = rho a c R^4 / I (tests/verification_rigid_blade_aero.cpp).
//
// Equation of motion (t time, beta the flap angle, positive tip up, ' = d/dt):
//   I beta'' + I Omega^2 sin(beta) cos(beta) = Q(psi, beta, beta').
// The inertia term is HingedRigidBlade::add (src/structure/hinged_rigid_blade.cpp) at e = 0,
// constant Omega and a fixed hub: r = I beta'' + (Omega . u')(Omega . I u) with
// u = (cos beta, 0, sin beta), u' = (-sin beta, 0, cos beta) in the blade's axes below.
//
// Axes (the blade's at azimuth psi): r_hat radial out, t = z x r_hat (the direction of
// rotation, "lead"), z up the shaft. The hub frame H turns at Omega = Omega z
// (hub_motion, src/rotor/rotor_model.hpp); the blade's azimuth psi is the frame azimuth
// plus the blade's place in H (2 pi k / blades for blade k, k = 0.., rigid_rotor_builder
// .cpp), measured from downstream (x of the non-rotating shaft frame F points downstream,
// model/state.hpp FlightCondition), psi = 90 deg on the advancing side.
//
// Freestream (FlightCondition::air_velocity_F, src/model/state.cpp, and hub_motion): the air
// moves past the hub at A_F = (V cos(alpha_s), 0, -V sin(alpha_s) - V_climb) in F (V =
// forward_velocity, alpha_s = shaft_tilt positive forward, V_climb = climb_velocity); in the
// blade's axes A = (Vx cos psi, -Vx sin psi, Az), Vx = V cos(alpha_s),
// Az = -V sin(alpha_s) - V_climb. Hence mu = Vx / (Omega R) and the inflow ratio (down
// through the hub plane) lambda = -Az / (Omega R). Inflow: none (aerodynamics.inflow: none):
// lambda comes from the freestream only.
//
// Strip aerodynamics (RigidBladeAerodynamics::evaluate, src/aero/rigid_blade_aerodynamics
// .cpp, and section_airloads, src/aero/section_airloads.hpp), at stations s (the Gauss-
// Legendre points of `stations` over [0, R], weights w: rigid_rotor_builder.cpp
// add_rigid_blade_aerodynamics, root cut-out 0):
//   p = s u,  V = Omega z x p + s beta' u',  w = A - V,
//   section axes t, n = u x t = u', pitched: c = cos(theta) t + sin(theta) n,
//   m = -sin(theta) t + cos(theta) n, theta = theta0 + theta1c cos psi + theta1s sin psi
//   (Controls::pitch, src/model/state.cpp),
//   u2 = c . w, u3 = m . w, U = |(u2, u3)|, alpha = atan2(u3, -u2) (full circle),
//   f = rho chord U / 2 ((cl u3 + cd u2) c + (-cl u2 + cd u3) m)   (cd = 0 here),
//   Q = sum w s u' . f,   blade thrust T_b = sum w z . f   (RigidBladeAerodynamics::loads).
// A station with U <= 1e-9 carries nothing (as in the product). The lift: cl(alpha) = a alpha
// for |alpha| <= 90 deg, a (+-pi - alpha) beyond (back to 0 at +-180 deg), the airfoil of
// tests/aero_support.hpp linear_airfoil(a, 0) that test::airfoil_file(0.0)
// (tests/hover_cases.hpp) writes as a C81 file; the product reads that file back through an
// Akima spline (lift slope rounded by the file's fields to ~3e-6, the corner at +-90 deg
// rounded within 2 deg): pass FlapRotor::lift to use the product's table in a comparison.
//
// Signs: theta1c is the pitch at psi = 0 (downstream) above the collective, theta1s at 90 deg
// (advancing side); beta = beta0 + beta1c cos psi + beta1s sin psi + higher harmonics:
// beta1c > 0 is the tip up downstream (tip-path plane tilted forward), beta1s > 0 up on the
// advancing side. In forward flight without cyclic, beta1c < 0 (tilted back) and beta1s < 0.
//
// Setting up the same case in colibri: flap_case_yaml() below writes it (analysis block
// given by the caller: a march, or the coming periodic analysis); the airfoil file is
// test::airfoil_file(0.0) from tests/hover_cases.hpp, its lift slope test::kLiftSlope = 5.9.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace colibri::test {

// Gauss-Legendre points and weights on [a, b] (Newton on P_n, 1e-15), the station set of
// gsl_integration_glfixed (the product's builder) to rounding.
inline std::vector<std::pair<double, double>> gauss_legendre(int n, double a, double b) {
  std::vector<std::pair<double, double>> out;
  for (int i = 1; i <= n; ++i) {
    double x = std::cos(M_PI * (i - 0.25) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double p = n == 1 ? x : p1, pm = n == 1 ? 1.0 : p0;
      dp = n * (x * p - pm) / (x * x - 1.0);
      const double dx = p / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    out.emplace_back(0.5 * (a + b) + 0.5 * (b - a) * x, (b - a) / ((1.0 - x * x) * dp * dp));
  }
  return out;
}

// The rotor: `blades` uniform rods of mass `mass` and length `radius` on flap hinges on the
// shaft, constant chord, one airfoil.
struct FlapRotor {
  int blades = 3;
  double radius = 5.0;          // R, hinge to tip [m]
  double mass = 60.0;           // blade mass m [kg]
  double omega = 30.0;          // Omega [rad/s]
  double rho = 1.225;           // air density [kg/m^3]
  double speed_of_sound = 340.0;  // [m/s] (written to the case; the linear airfoil has no Mach)
  double lift_slope = 5.9;      // a [1/rad] (test::kLiftSlope)
  double chord = 0.3;           // c [m]
  int stations = 20;            // Gauss points over the blade
  // cl(alpha), alpha in (-pi, pi] [rad]; empty: the piecewise-linear airfoil above.
  std::function<double(double)> lift;

  double inertia() const { return mass * radius * radius / 3.0; }  // I [kg m^2]
  double lock_number() const { return rho * lift_slope * chord * std::pow(radius, 4) / inertia(); }
  // The chord that gives Lock number gamma.
  void set_lock_number(double gamma) {
    chord = gamma * inertia() / (rho * lift_slope * std::pow(radius, 4));
  }
  double cl(double alpha) const {
    if (lift) return lift(alpha);
    if (std::abs(alpha) <= M_PI / 2 + 1e-12) return lift_slope * alpha;
    return lift_slope * (alpha > 0 ? M_PI - alpha : -M_PI - alpha);
  }
};

// As colibri's FlightCondition (SI, radians).
struct FlapFlight {
  double forward_velocity = 0.0;  // V [m/s]
  double shaft_tilt = 0.0;        // alpha_s [rad], positive forward
  double climb_velocity = 0.0;    // [m/s]
  double shaft_roll = 0.0;        // phi_s [rad], the shaft's top towards the advancing side
  // The air past the hub in F: the flight path's freestream (V, 0, 0) in the wind axes seen
  // from the shaft turned by alpha_s about y and then by phi_s about its own x, plus the climb
  // along the shaft.
  Eigen::Vector3d air_F() const {
    const double V = forward_velocity, a = shaft_tilt, p = shaft_roll;
    return Eigen::Vector3d(V * std::cos(a), V * std::sin(a) * std::sin(p),
                           -V * std::sin(a) * std::cos(p) - climb_velocity);
  }
  double advance_ratio(const FlapRotor& r) const {
    return forward_velocity * std::cos(shaft_tilt) / (r.omega * r.radius);
  }
  double inflow_ratio(const FlapRotor& r) const {  // lambda, positive down through the disc
    return (forward_velocity * std::sin(shaft_tilt) + climb_velocity) / (r.omega * r.radius);
  }
  // mu and lambda given, made with the forward and climb velocities (no shaft tilt).
  static FlapFlight from_ratios(const FlapRotor& r, double mu, double lambda) {
    FlapFlight f;
    f.forward_velocity = mu * r.omega * r.radius;
    f.climb_velocity = lambda * r.omega * r.radius;
    return f;
  }
};

struct FlapControls {
  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;  // [rad]
  double pitch(double psi) const {
    return theta0 + theta1c * std::cos(psi) + theta1s * std::sin(psi);
  }
};

// The aerodynamic flap moment Q [N m] and the blade's thrust along the shaft T_b [N] at the
// blade azimuth psi, flap angle beta [rad] and rate beta_dot [rad/s].
struct FlapLoads {
  double moment = 0.0, thrust = 0.0;
  // The blade's resultant air force and its moment about the hub centre, in the blade's axes
  // (r_hat, t, z) [N, N m].
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), hub_moment = Eigen::Vector3d::Zero();
};

class FlapReference {
 public:
  FlapReference(FlapRotor rotor, FlapFlight flight, FlapControls controls)
      : rotor_(std::move(rotor)), flight_(flight), controls_(controls) {
    stations_ = gauss_legendre(rotor_.stations, 0.0, rotor_.radius);
  }
  const FlapRotor& rotor() const { return rotor_; }
  const FlapFlight& flight() const { return flight_; }
  const FlapControls& controls() const { return controls_; }
  void set_controls(const FlapControls& c) { controls_ = c; }

  FlapLoads loads(double psi, double beta, double beta_dot) const {
    using V3 = Eigen::Vector3d;
    const double W = rotor_.omega;
    const V3 AF = flight_.air_F();
    const V3 A(AF.x() * std::cos(psi) + AF.y() * std::sin(psi),
               -AF.x() * std::sin(psi) + AF.y() * std::cos(psi), AF.z());  // blade axes
    const V3 z = V3::UnitZ(), t = V3::UnitY();
    const V3 u(std::cos(beta), 0.0, std::sin(beta)), du(-std::sin(beta), 0.0, std::cos(beta));
    const V3 n = u.cross(t);
    const double theta = controls_.pitch(psi), ct = std::cos(theta), st = std::sin(theta);
    const V3 c = ct * t + st * n, m = -st * t + ct * n;
    FlapLoads out;
    for (const auto& [s, weight] : stations_) {
      const V3 p = s * u;
      const V3 w = A - (W * z.cross(p) + s * beta_dot * du);
      const double u2 = c.dot(w), u3 = m.dot(w), U = std::sqrt(u2 * u2 + u3 * u3);
      if (!(U > 1e-9)) continue;
      const double cl = rotor_.cl(std::atan2(u3, -u2));
      const double k = 0.5 * rotor_.rho * rotor_.chord * U;
      const V3 f = k * (cl * u3) * c + k * (-cl * u2) * m;
      out.moment += weight * s * du.dot(f);
      out.thrust += weight * z.dot(f);
      out.force += weight * f;
      out.hub_moment += weight * p.cross(f);
    }
    return out;
  }

  // How many stations see the air from behind (|alpha| > 90 deg: reverse flow).
  int reverse_flow_stations(double psi, double beta, double beta_dot) const {
    int count = 0;
    const double theta = controls_.pitch(psi);
    for (const auto& [s, weight] : stations_) {
      (void)weight;
      // u2 = c . w with c = cos(theta) t + sin(theta) n (as in loads()).
      const Eigen::Vector3d AF = flight_.air_F();
      const double Ar = AF.x() * std::cos(psi) + AF.y() * std::sin(psi);
      const double At = -AF.x() * std::sin(psi) + AF.y() * std::cos(psi);
      const double wt = At - rotor_.omega * s * std::cos(beta);
      const double wn = -std::sin(beta) * Ar + std::cos(beta) * AF.z() - s * beta_dot;
      if (std::cos(theta) * wt + std::sin(theta) * wn > 0.0) ++count;
    }
    return count;
  }

  // d/dt (beta, beta_dot) at time t (blade azimuth psi = psi_start + Omega t).
  Eigen::Vector2d rate(double psi, const Eigen::Vector2d& x) const {
    const double W = rotor_.omega, I = rotor_.inertia();
    const double Q = loads(psi, x[0], x[1]).moment;
    return Eigen::Vector2d(x[1], Q / I - W * W * std::sin(x[0]) * std::cos(x[0]));
  }

  // One classical RK4 step of azimuth dpsi from psi.
  Eigen::Vector2d rk4_step(double psi, const Eigen::Vector2d& x, double dpsi) const {
    const double h = dpsi / rotor_.omega;
    const Eigen::Vector2d k1 = rate(psi, x);
    const Eigen::Vector2d k2 = rate(psi + 0.5 * dpsi, x + 0.5 * h * k1);
    const Eigen::Vector2d k3 = rate(psi + 0.5 * dpsi, x + 0.5 * h * k2);
    const Eigen::Vector2d k4 = rate(psi + dpsi, x + h * k3);
    return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  // The RK4 map over one revolution from psi = 0 in `steps` steps.
  Eigen::Vector2d revolution(const Eigen::Vector2d& x0, int steps) const {
    Eigen::Vector2d x = x0;
    const double dpsi = 2.0 * M_PI / steps;
    for (int i = 0; i < steps; ++i) x = rk4_step(i * dpsi, x, dpsi);
    return x;
  }

 private:
  FlapRotor rotor_;
  FlapFlight flight_;
  FlapControls controls_;
  std::vector<std::pair<double, double>> stations_;  // (s [m], weight [m])
};

// The periodic orbit of one blade (blade azimuth psi from 0 to 2 pi; blade k of the rotor
// follows the same orbit shifted by its place, beta_k(psi_frame) = beta(psi_frame + 2 pi k /
// blades)).
struct FlapOrbit {
  int steps = 0;                   // RK4 steps per revolution
  int newton_iterations = 0;
  double periodicity = 0.0;        // |x(2 pi) - x(0)| at the end, beta [rad], beta_dot/Omega
  std::vector<double> psi;         // [rad], psi_i = 2 pi i / steps, i = 0..steps-1
  std::vector<double> beta;        // [rad]
  std::vector<double> beta_dot;    // [rad/s]
  std::vector<double> blade_thrust;  // T_b along the shaft [N]
  double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;  // Fourier over the revolution [rad]
  double thrust = 0.0;             // rotor thrust: blades x mean T_b over the revolution [N]
  // The rotor's mean air force and moment about the hub in F (blades x the mean of one
  // blade's, turned from its axes to F at its azimuth) [N, N m].
  Eigen::Vector3d force_F = Eigen::Vector3d::Zero(), moment_F = Eigen::Vector3d::Zero();
  // (beta, beta_dot) at any blade azimuth: one RK4 step from the sample before it.
  Eigen::Vector2d state_at(const FlapReference& ref, double psi_b) const {
    double p = std::fmod(psi_b, 2.0 * M_PI);
    if (p < 0) p += 2.0 * M_PI;
    const double dpsi = 2.0 * M_PI / steps;
    const int i = std::min(steps - 1, static_cast<int>(std::floor(p / dpsi)));
    const Eigen::Vector2d x(beta[static_cast<size_t>(i)], beta_dot[static_cast<size_t>(i)]);
    const double rest = p - i * dpsi;
    return rest > 0.0 ? ref.rk4_step(i * dpsi, x, rest) : x;
  }
  // cos and sin Fourier coefficients of beta of harmonic n >= 1 [rad].
  std::pair<double, double> harmonic(int n) const {
    double a = 0.0, b = 0.0;
    for (int i = 0; i < steps; ++i) {
      a += beta[static_cast<size_t>(i)] * std::cos(n * psi[static_cast<size_t>(i)]);
      b += beta[static_cast<size_t>(i)] * std::sin(n * psi[static_cast<size_t>(i)]);
    }
    return {2.0 * a / steps, 2.0 * b / steps};
  }
};

// The periodic orbit by Newton shooting on the RK4 map (unknown (beta, beta_dot / Omega) at
// psi = 0, residual the map minus the start, 2x2 Jacobian by central differences), from
// `start` (or the hover coning if start is empty), to |residual| <= tolerance.
// Throws std::runtime_error if Newton does not converge in 30 iterations.
inline FlapOrbit flap_orbit(const FlapReference& ref, int steps = 4000, double tolerance = 1e-12,
                            const Eigen::Vector2d* start = nullptr);

// The hover (mu = 0) equilibrium coning: the root of I Omega^2 sin(beta) cos(beta) = Q(beta, 0)
// (Newton with a central-difference slope on the same loads), [rad].
inline double hover_coning(const FlapReference& ref) {
  const double W2I = ref.rotor().omega * ref.rotor().omega * ref.rotor().inertia();
  auto g = [&](double b) { return W2I * std::sin(b) * std::cos(b) - ref.loads(0.0, b, 0.0).moment; };
  double b = ref.rotor().lock_number() * ref.controls().theta0 / 8.0;
  for (int it = 0; it < 50; ++it) {
    const double h = 1e-6, slope = (g(b + h) - g(b - h)) / (2 * h), db = g(b) / slope;
    b -= db;
    if (std::abs(db) < 1e-15) return b;
  }
  throw std::runtime_error("hover_coning: Newton did not converge");
}

inline FlapOrbit flap_orbit(const FlapReference& ref, int steps, double tolerance,
                            const Eigen::Vector2d* start) {
  const double W = ref.rotor().omega;
  // Unknown y = (beta, beta_dot / Omega): both in radians.
  auto map = [&](const Eigen::Vector2d& y) {
    const Eigen::Vector2d x = ref.revolution(Eigen::Vector2d(y[0], y[1] * W), steps);
    return Eigen::Vector2d(x[0] - y[0], x[1] / W - y[1]);
  };
  Eigen::Vector2d y = start ? Eigen::Vector2d((*start)[0], (*start)[1] / W)
                            : Eigen::Vector2d(ref.rotor().lock_number() * ref.controls().theta0 / 8.0, 0.0);
  FlapOrbit o;
  o.steps = steps;
  Eigen::Vector2d F = map(y);
  int it = 0;
  for (; it < 30 && F.norm() > tolerance; ++it) {
    Eigen::Matrix2d J;
    const double h = 1e-6;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      e[j] = h;
      J.col(j) = (map(y + e) - map(y - e)) / (2 * h);
    }
    y -= J.partialPivLu().solve(F);
    F = map(y);
  }
  if (F.norm() > tolerance)
    throw std::runtime_error("flap_orbit: shooting did not converge, residual " +
                             std::to_string(F.norm()));
  o.newton_iterations = it;
  o.periodicity = F.norm();
  // Sample the converged revolution.
  const double dpsi = 2.0 * M_PI / steps;
  Eigen::Vector2d x(y[0], y[1] * W);
  double T = 0.0;
  for (int i = 0; i < steps; ++i) {
    const double p = i * dpsi;
    o.psi.push_back(p);
    o.beta.push_back(x[0]);
    o.beta_dot.push_back(x[1]);
    const FlapLoads L = ref.loads(p, x[0], x[1]);
    const double Tb = L.thrust;
    o.blade_thrust.push_back(Tb);
    const Eigen::Vector3d r_hat(std::cos(p), std::sin(p), 0.0), t(-std::sin(p), std::cos(p), 0.0);
    o.force_F += L.force.x() * r_hat + L.force.y() * t + L.force.z() * Eigen::Vector3d::UnitZ();
    o.moment_F += L.hub_moment.x() * r_hat + L.hub_moment.y() * t +
                  L.hub_moment.z() * Eigen::Vector3d::UnitZ();
    T += Tb;
    o.beta0 += x[0];
    o.beta1c += x[0] * std::cos(p);
    o.beta1s += x[0] * std::sin(p);
    x = ref.rk4_step(p, x, dpsi);
  }
  o.beta0 /= steps;
  o.beta1c *= 2.0 / steps;
  o.beta1s *= 2.0 / steps;
  o.thrust = ref.rotor().blades * T / steps;
  o.force_F *= static_cast<double>(ref.rotor().blades) / steps;
  o.moment_F *= static_cast<double>(ref.rotor().blades) / steps;
  return o;
}

// Wind-tunnel trim: the controls that give the rotor thrust `thrust` [N] with beta1c =
// beta1s = 0 (tip-path plane normal to the shaft), by Newton on (T / thrust - 1, beta1c,
// beta1s) with a forward-difference 3x3 Jacobian (control steps 1e-6 rad), each orbit warm
// started from the last, to |control update| <= 1e-11 rad.
struct FlapTrim {
  FlapControls controls;  // [rad]
  FlapOrbit orbit;        // at the trimmed controls
  int iterations = 0;
};

inline FlapTrim flap_trim(const FlapRotor& rotor, const FlapFlight& flight, double thrust,
                          FlapControls guess, int steps = 4000) {
  FlapReference ref(rotor, flight, guess);
  Eigen::Vector2d x0(rotor.lock_number() * guess.theta0 / 8.0, 0.0);
  auto evaluate = [&](const FlapControls& c, FlapOrbit& orbit) {
    ref.set_controls(c);
    orbit = flap_orbit(ref, steps, 1e-13, &x0);
    return Eigen::Vector3d(orbit.thrust / thrust - 1.0, orbit.beta1c, orbit.beta1s);
  };
  auto vec = [](const FlapControls& c) { return Eigen::Vector3d(c.theta0, c.theta1c, c.theta1s); };
  auto controls = [](const Eigen::Vector3d& v) { return FlapControls{v[0], v[1], v[2]}; };
  FlapTrim out;
  Eigen::Vector3d th = vec(guess);
  for (int it = 1; it <= 30; ++it) {
    FlapOrbit o;
    const Eigen::Vector3d F = evaluate(controls(th), o);
    x0 = Eigen::Vector2d(o.beta[0], o.beta_dot[0]);
    Eigen::Matrix3d J;
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[j] = h;
      FlapOrbit oj;
      J.col(j) = (evaluate(controls(th + e), oj) - F) / h;
    }
    const Eigen::Vector3d d = J.partialPivLu().solve(F);
    th -= d;
    if (d.norm() <= 1e-11) {
      out.iterations = it;
      out.controls = controls(th);
      evaluate(out.controls, out.orbit);
      return out;
    }
  }
  throw std::runtime_error("flap_trim: Newton did not converge");
}

// Free-flight (propulsive) trim of the rotor on a point airframe: weight W, flat-plate drag
// D = 1/2 rho V^2 f along the flight path, both at the centre of mass a height h below the
// hub on the shaft, and a fuselage pitching moment M_f (nose up, about F's y). Written from
// the statics of the airframe in the shaft frame F: the wind axes' down (0, 0, -1) and
// downstream (1, 0, 0) seen in F (the shaft turned by alpha_s about y, then by phi_s about
// its own x) are g = (-sin a, sin p cos a, -cos p cos a) and d = (cos a, sin p sin a,
// -cos p sin a); the rotor's mean force F_r and moment M_r (about the hub, FlapOrbit) act on
// the hub, at h e_z from the centre of mass. Balance: F_r + W g + D d = 0 and the pitch and
// roll parts of M_r + h e_z x F_r + M_f e_y = 0 (the torque about the shaft is a tail rotor's).
// Unknowns (theta0, theta1c, theta1s, alpha_s, phi_s) by Newton with a forward-difference
// 5x5 Jacobian (steps 1e-6 rad), to |update| <= 1e-11 rad.
struct FlapAirframe {
  double weight = 0.0, drag_area = 0.0, cg_below_hub = 0.0, pitching_moment = 0.0;
};
struct FlapFreeFlightTrim {
  FlapControls controls;
  double shaft_tilt = 0.0, shaft_roll = 0.0;  // [rad]
  FlapOrbit orbit;
  int iterations = 0;
};

inline FlapFreeFlightTrim flap_free_flight_trim(const FlapRotor& rotor, double forward_velocity,
                                                const FlapAirframe& airframe,
                                                FlapControls guess, double tilt_guess,
                                                int steps = 1000) {
  using V5 = Eigen::Matrix<double, 5, 1>;
  FlapFlight flight;
  flight.forward_velocity = forward_velocity;
  FlapReference ref(rotor, flight, guess);
  Eigen::Vector2d x0(rotor.lock_number() * guess.theta0 / 8.0, 0.0);
  const double W = airframe.weight, h = airframe.cg_below_hub, R = rotor.radius;
  const double D = 0.5 * rotor.rho * forward_velocity * forward_velocity * airframe.drag_area;
  auto evaluate = [&](const V5& u, FlapOrbit& orbit) {
    FlapFlight f = flight;
    f.shaft_tilt = u[3];
    f.shaft_roll = u[4];
    FlapReference r(rotor, f, FlapControls{u[0], u[1], u[2]});
    orbit = flap_orbit(r, steps, 1e-13, &x0);
    const double a = u[3], p = u[4];
    const Eigen::Vector3d g(-std::sin(a), std::sin(p) * std::cos(a), -std::cos(p) * std::cos(a));
    const Eigen::Vector3d d(std::cos(a), std::sin(p) * std::sin(a), -std::cos(p) * std::sin(a));
    const Eigen::Vector3d F = orbit.force_F, M = orbit.moment_F;
    V5 e;
    e.head<3>() = (F + W * g + D * d) / W;
    e[3] = (M.x() - h * F.y()) / (W * R);
    e[4] = (M.y() + h * F.x() + airframe.pitching_moment) / (W * R);
    return e;
  };
  V5 u;
  u << guess.theta0, guess.theta1c, guess.theta1s, tilt_guess, 0.0;
  FlapFreeFlightTrim out;
  for (int it = 1; it <= 30; ++it) {
    FlapOrbit o;
    const V5 e = evaluate(u, o);
    x0 = Eigen::Vector2d(o.beta[0], o.beta_dot[0]);
    Eigen::Matrix<double, 5, 5> J;
    for (int j = 0; j < 5; ++j) {
      V5 du = V5::Zero();
      du[j] = 1e-6;
      FlapOrbit oj;
      J.col(j) = (evaluate(u + du, oj) - e) / 1e-6;
    }
    const V5 step = J.partialPivLu().solve(e);
    u -= step;
    if (step.norm() <= 1e-11) {
      out.iterations = it;
      out.controls = FlapControls{u[0], u[1], u[2]};
      out.shaft_tilt = u[3];
      out.shaft_roll = u[4];
      evaluate(u, out.orbit);
      return out;
    }
  }
  throw std::runtime_error("flap_free_flight_trim: Newton did not converge");
}

// The classical first-harmonic flap solution of the articulated rotor: e = 0 (nu = 1), no
// twist, linear lift, uniform inflow lambda through the hub (shaft) plane, small angles,
// u_T = x + mu sin psi, u_P = lambda + x beta' + mu beta cos psi, no reverse flow, the flap
// equation beta'' + beta = gamma int_0^1 x (u_T^2 theta - u_T u_P) / 2 dx balanced in its
// mean, cos psi and sin psi parts with the second and higher harmonics dropped (Johnson,
// Helicopter Theory, 1980, sec. 5.3 (articulated rotor flap motion in forward flight);
// the same in Leishman, Principles of Helicopter Aerodynamics, 2nd ed., ch. 4; re-derived
// for this header by a symbolic harmonic balance of that equation):
//   beta0 = gamma [theta0 (1 + mu^2) / 8 + mu theta1s / 6 - lambda / 6],
//   beta1c = -[(8/3) mu (theta0 - (3/4) lambda) + (1 + (3/2) mu^2) theta1s] / (1 - mu^2 / 2),
//   beta1s = theta1c - (4/3) mu beta0 / (1 + mu^2 / 2)
// (beta1c + theta1s = -(8/3) mu (theta0 - 3/4 lambda + 3/4 mu theta1s) / (1 - mu^2/2),
// Johnson's form).
struct FlapHarmonics {
  double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;  // [rad]
};

inline FlapHarmonics classical_first_harmonics(double gamma, double mu, double lambda,
                                               const FlapControls& c) {
  FlapHarmonics h;
  h.beta0 = gamma * (c.theta0 * (1.0 + mu * mu) / 8.0 + mu * c.theta1s / 6.0 - lambda / 6.0);
  h.beta1c = -((8.0 / 3.0) * mu * (c.theta0 - 0.75 * lambda) + (1.0 + 1.5 * mu * mu) * c.theta1s) /
             (1.0 - 0.5 * mu * mu);
  h.beta1s = c.theta1c - (4.0 / 3.0) * mu * h.beta0 / (1.0 + 0.5 * mu * mu);
  return h;
}

// The same rotor as a colibri case file (YAML text), with the numbers written to 17 digits:
// `analysis_block` is the analysis's part, e.g.
//   "analysis: march\nspeed: {profile: constant, omega: 30}\nmarch: {t_end: ..., dt: ...}\n"
// (the speed/omega key is the caller's, so that it matches the analysis); `airfoil_path`
// the C81 file of test::airfoil_file(0.0) (tests/hover_cases.hpp), whose lift slope must be
// rotor.lift_slope (test::kLiftSlope).
// Cross-check made when this was written (not a test): colibri's march of the mu = 0.3 case
// (theta0 = 8 deg, lambda = 0.04, gamma = 8), rho_inf 0.9, 20 revolutions, last revolution
// against flap_orbit: 9.8e-7 rad at 1000 steps per revolution, 2.45e-7 at 2000 (second order
// in the step: only the time discretization differs); mu = 0.1: 2.6e-7, mu = 0.5: 2.3e-6 at
// 1000 steps. Two things to know when comparing: at mu = 0.5 the march's `start:
// equilibrium` (frozen azimuth) put blade 2 at beta = 4.91 rad and it settled 2 pi above the
// orbit (compare angles modulo 2 pi, or start from rest; the periodic analysis starts from
// the axial-flight equilibrium instead); and a rigid-blade march recorded no rotor thrust
// then (fixed since: analysis/time_record.cpp).
inline std::string flap_case_yaml(const FlapRotor& rotor, const FlapFlight& flight,
                                  const FlapControls& c, const std::string& airfoil_path,
                                  const std::string& analysis_block) {
  constexpr double deg = 180.0 / M_PI;
  std::ostringstream out;
  out << std::setprecision(17);
  out << analysis_block << "rotor:\n  blades: " << rotor.blades << "\n  collective_deg: "
      << c.theta0 * deg << "\n  cyclic_cos_deg: " << c.theta1c * deg
      << "\n  cyclic_sin_deg: " << c.theta1s * deg << "\n"
      << "  rigid_blade: {hinge: flap, hinge_offset: 0.0, length: " << rotor.radius
      << ", mass: " << rotor.mass << "}\n"
      << "aerodynamics:\n  inflow: none\n  stations: " << rotor.stations << "\n"
      << "  air: {density: " << rotor.rho << ", speed_of_sound: " << rotor.speed_of_sound << "}\n"
      << "  flight: {forward_velocity: " << flight.forward_velocity
      << ", shaft_tilt_deg: " << flight.shaft_tilt * deg
      << ", climb_velocity: " << flight.climb_velocity << "}\n"
      << "  sections:\n    - {r: 0.0, chord: " << rotor.chord << ", airfoil: " << airfoil_path
      << "}\n";
  return out.str();
}

}  // namespace colibri::test
