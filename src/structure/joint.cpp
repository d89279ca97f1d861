#include "structure/joint.hpp"

#include "structure/piecewise_law.hpp"

#include <unsupported/Eigen/AutoDiff>
#include <cmath>

namespace colibri {

namespace {

constexpr int kDerivatives = 18;  // x_A, phi_A, x_B, phi_B, up to 6 multipliers
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kDerivatives, 1>>;
template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

// R v0 turned by the left perturbation phi (first order: exact for the derivative at 0).
template <class T>
V3<T> turn(const Mat3& R, const V3<T>& phi, const Vec3& v0) {
  const V3<T> v = (R * v0).cast<T>();
  return v + phi.cross(v);
}

// atan2 in T. Eigen's AutoDiff atan2 returns a dynamic-size derivative (a heap allocation
// per call): this one keeps the fixed size.
double angle_of(double s, double c) { return std::atan2(s, c); }
AD angle_of(const AD& s, const AD& c) {
  const double sv = s.value(), cv = c.value();
  const Eigen::Matrix<double, kDerivatives, 1> d =
      (cv * s.derivatives() - sv * c.derivatives()) / (sv * sv + cv * cv);
  return AD(std::atan2(sv, cv), d);
}

// A law's moment at x in T (the law's slope carries the derivative).
double moment_of(const PiecewiseLinearLaw& law, double x) {
  double slope = 0.0;
  return law.value(x, slope);
}
AD moment_of(const PiecewiseLinearLaw& law, const AD& x) {
  double slope = 0.0;
  const double m = law.value(x.value(), slope);
  return AD(m, slope * x.derivatives());
}

PiecewiseLinearLaw damper_law(const JointProperties& p) {
  return {p.damper, p.damper_piecewise, p.damper_knee_rate, p.damper_post_knee};
}
PiecewiseLinearLaw spring_law(const JointProperties& p) {
  return {p.spring, p.spring_piecewise, p.spring_knee, p.spring_post_knee};
}

Vec3 normal_to(const Vec3& e) {
  const Vec3 trial = std::abs(e.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
  return (trial - trial.dot(e) * e).normalized();
}

// The residual's configuration-dependent part (local layout x_A, phi_A, x_B, phi_B, then
// the constraint rows), in T = double or AD.
template <class T>
struct Configuration {
  V3<T> xA, phiA, xB, phiB;
  std::array<T, 6> lambda;
};

template <class T>
struct Evaluated {
  Eigen::Matrix<T, 12, 1> node_rows;  // G^T lambda + spring/damper moments
  std::array<T, 6> constraint;        // c (position level)
  T theta;
};

// Reaction of a row n . d (d = (x_B + r_B) - (x_A + r_A), n turning with A) on the nodes:
// its gradient times the multiplier.
template <class T>
void add_row_reaction(const V3<T>& n, const V3<T>& d, const V3<T>& rA, const V3<T>& rB,
                      const T& lambda, Eigen::Matrix<T, 12, 1>& rows) {
  rows.template segment<3>(0) -= lambda * n;
  rows.template segment<3>(3) += lambda * (n.cross(d) - rA.cross(n));
  rows.template segment<3>(6) += lambda * n;
  rows.template segment<3>(9) += lambda * rB.cross(n);
}

template <class T>
Evaluated<T> evaluate_joint(const Joint::Frames& f, const JointProperties& p, const NodeState& A,
                            const NodeState& B, const Configuration<T>& q, double theta_c) {
  Evaluated<T> out;
  out.node_rows.setZero();
  const JointKind kind = p.kind;
  const V3<T> ra = turn(A.R, q.phiA, f.a), rb = turn(B.R, q.phiB, f.b);
  const V3<T> c1 = (q.xB + rb) - (q.xA + ra);
  const V3<T> eH = turn(A.R, q.phiA, f.eA);
  int row = 0;  // next constraint row
  const bool sliding = kind == JointKind::in_plane || kind == JointKind::tilting;
  if (sliding) {
    // Only the component along the axis (the plane's normal).
    out.constraint[0] = eH.dot(c1);
    add_row_reaction(eH, c1, ra, rb, q.lambda[0], out.node_rows);
    row = 1;
  } else {
    const V3<T> l1(q.lambda[0], q.lambda[1], q.lambda[2]);
    for (int i = 0; i < 3; ++i) out.constraint[static_cast<size_t>(i)] = c1[i];
    out.node_rows.template segment<3>(0) -= l1;
    out.node_rows.template segment<3>(3) -= ra.cross(l1);
    out.node_rows.template segment<3>(6) += l1;
    out.node_rows.template segment<3>(9) += rb.cross(l1);
    row = 3;
  }
  out.theta = T(0.0);
  // A spherical joint has no axis rows; with a spring about its axis (a pitch link on a
  // spherical bearing) it still needs the angle below.
  if (kind == JointKind::spherical && p.spring == 0.0 && !p.spring_piecewise && p.damper == 0.0 &&
      !p.damper_piecewise)
    return out;
  const bool axis_rows = kind != JointKind::spherical && kind != JointKind::tilting;

  // Second point along the axis: the two components normal to it.
  const double l = p.length;
  const V3<T> ra2 = turn(A.R, q.phiA, Vec3(f.a + l * f.eA));
  const V3<T> rb2 = turn(B.R, q.phiB, Vec3(f.b + l * f.eB));
  const V3<T> d2 = (q.xB + rb2) - (q.xA + ra2);
  const std::array<V3<T>, 2> n = {turn(A.R, q.phiA, f.t1A), turn(A.R, q.phiA, f.t2A)};
  for (int i = 0; i < 2 && axis_rows; ++i, ++row) {
    const V3<T>& ni = n[static_cast<size_t>(i)];
    const T& li = q.lambda[static_cast<size_t>(row)];
    out.constraint[static_cast<size_t>(row)] = ni.dot(d2);
    add_row_reaction(ni, d2, ra2, rb2, li, out.node_rows);
    if (kind == JointKind::in_plane) {
      // Sliding in the plane is free: only the tilt, n . (d_2 - c_1) = l n . (e_B - e_A).
      out.constraint[static_cast<size_t>(row)] -= ni.dot(c1);
      add_row_reaction(ni, c1, ra, rb, T(-li), out.node_rows);
    }
  }

  // Hinge angle and its gradients with respect to phi_A, phi_B.
  const V3<T> uA = turn(A.R, q.phiA, f.t1A), uB = turn(B.R, q.phiB, f.t1B);
  const V3<T> axb = uA.cross(uB);
  const T s = axb.dot(eH), c = uA.dot(uB);
  out.theta = angle_of(s, c);
  const V3<T> sA = uA.cross(uB.cross(eH)) + eH.cross(axb);
  const V3<T> sB = uB.cross(eH.cross(uA));
  const T den = s * s + c * c;
  const V3<T> thetaA = (c * sA - s * axb) / den;
  const V3<T> thetaB = (c * sB + s * axb) / den;
  if (kind == JointKind::prescribed || sliding) {
    const T lr = q.lambda[static_cast<size_t>(row)];
    out.constraint[static_cast<size_t>(row)] = l * (out.theta - theta_c);
    out.node_rows.template segment<3>(3) += (lr * l) * thetaA;
    out.node_rows.template segment<3>(9) += (lr * l) * thetaB;
  }
  if ((kind == JointKind::revolute || kind == JointKind::spherical) &&
      (p.spring != 0.0 || p.spring_piecewise || p.damper != 0.0 || p.damper_piecewise)) {
    const V3<T> dw = (B.w - A.w).cast<T>();
    const T moment = moment_of(spring_law(p), T(out.theta - theta_c)) +
                     moment_of(damper_law(p), T(eH.dot(dw)));
    out.node_rows.template segment<3>(3) += moment * thetaA;
    out.node_rows.template segment<3>(9) += moment * thetaB;
  }
  return out;
}

// The configuration at the state's node positions, seeded for forward AD: derivatives 0..11
// with respect to (x_A, phi_A, x_B, phi_B), 12..17 to the multipliers (given values).
Configuration<AD> seeded(const NodeState& A, const NodeState& B,
                         const std::array<double, 6>& lambda) {
  Configuration<AD> q;
  for (int i = 0; i < 3; ++i) {
    q.xA[i] = AD(A.x[i], kDerivatives, i);
    q.phiA[i] = AD(0.0, kDerivatives, 3 + i);
    q.xB[i] = AD(B.x[i], kDerivatives, 6 + i);
    q.phiB[i] = AD(0.0, kDerivatives, 9 + i);
  }
  for (int i = 0; i < 6; ++i)
    q.lambda[static_cast<size_t>(i)] = AD(lambda[static_cast<size_t>(i)], kDerivatives, 12 + i);
  return q;
}

}  // namespace

Joint::Joint(std::string label, int node_a, int node_b, const Vec3& xa0, const Mat3& Ra0,
             const Vec3& xb0, const Mat3& Rb0, const JointProperties& properties,
             const std::array<int, 6>& multipliers)
    : label_(std::move(label)),
      node_a_(node_a),
      node_b_(node_b),
      props_(properties),
      multipliers_(multipliers) {
  f_.a = Ra0.transpose() * (props_.point - xa0);
  f_.b = Rb0.transpose() * (props_.point - xb0);
  const Vec3 e = props_.axis.normalized();
  f_.eA = Ra0.transpose() * e;
  f_.eB = Rb0.transpose() * e;
  f_.t1A = normal_to(f_.eA);
  f_.t2A = f_.eA.cross(f_.t1A);
  f_.t1B = Rb0.transpose() * (Ra0 * f_.t1A);
}

double Joint::command(const State& state) const {
  if (!props_.follows_controls) return 0.0;
  return state.controls.pitch(state.frame.azimuth + props_.command_azimuth);
}

double Joint::angle(const State& state) const {
  Configuration<double> q;
  q.xA = state.nodes[static_cast<size_t>(node_a_)].x;
  q.xB = state.nodes[static_cast<size_t>(node_b_)].x;
  q.phiA = q.phiB = Vec3::Zero();
  q.lambda.fill(0.0);
  return evaluate_joint(f_, props_, state.nodes[static_cast<size_t>(node_a_)],
                        state.nodes[static_cast<size_t>(node_b_)], q, command(state))
      .theta;
}

void Joint::add_energy(const State& state, EnergyBalance& balance) const {
  if (props_.spring == 0.0 && !props_.spring_piecewise) return;
  balance.strain += spring_law(props_).integral(angle(state) - command(state));
}

void Joint::add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
                const JacobianCoefficients& c) const {
  const NodeState& A = state.nodes[static_cast<size_t>(node_a_)];
  const NodeState& B = state.nodes[static_cast<size_t>(node_b_)];
  const int m = equations(props_.kind);
  // The angle row (prescribed, in_plane): the last one.
  const int angle_row = props_.kind == JointKind::prescribed || props_.kind == JointKind::in_plane ||
                                props_.kind == JointKind::tilting
                            ? m - 1
                            : -1;
  const double theta_c = command(state);
  // The command's second time derivative (acceleration-level angle row).
  const double psi = state.frame.azimuth + props_.command_azimuth;
  const double Omega = state.frame.omega.z(), Omega_dot = state.frame.omega_dot.z();
  const Controls& u = state.controls;
  const double cyclic = props_.follows_controls ? theta_c - u.theta0 : 0.0;
  const double slope =
      props_.follows_controls ? -u.theta1c * std::sin(psi) + u.theta1s * std::cos(psi) : 0.0;
  const double theta_c_dd = -Omega * Omega * cyclic + Omega_dot * slope;

  Eigen::Matrix<double, 12, 1> vdot;
  vdot << A.a, A.wd, B.a, B.wd;

  if (J == nullptr) {
    Configuration<double> q;
    q.xA = A.x;
    q.xB = B.x;
    q.phiA = q.phiB = Vec3::Zero();
    for (int i = 0; i < 6; ++i)
      q.lambda[static_cast<size_t>(i)] =
          i < m ? state.scalars[static_cast<size_t>(multipliers_[static_cast<size_t>(i)])].q : 0.0;
    const Evaluated<double> e = evaluate_joint(f_, props_, A, B, q, theta_c);
    r.head<12>() += e.node_rows;
    if (!c.acceleration_constraints) {
      for (int i = 0; i < m; ++i) r[12 + i] += e.constraint[static_cast<size_t>(i)];
      return;
    }
    // G vdot needs G: take the derivative path below.
  }

  std::array<double, 6> lambda{};
  for (int i = 0; i < m; ++i)
    lambda[static_cast<size_t>(i)] =
        state.scalars[static_cast<size_t>(multipliers_[static_cast<size_t>(i)])].q;
  const Evaluated<AD> e = evaluate_joint(f_, props_, A, B, seeded(A, B, lambda), theta_c);
  if (J == nullptr) {
    for (int i = 0; i < m; ++i) {
      const auto& d = e.constraint[static_cast<size_t>(i)].derivatives();
      double row = d.head<12>().dot(vdot);
      if (i == angle_row) row -= props_.length * theta_c_dd;
      r[12 + i] += row;
    }
    return;
  }
  for (int i = 0; i < 12; ++i) r[i] += e.node_rows[i].value();
  Eigen::Ref<Eigen::MatrixXd>& Jm = *J;
  // Multiplier columns: with the constraints on the accelerations (consistent start) the
  // multipliers are solved for with the accelerations, whatever the scalar coefficients.
  const double kq = c.stiffness, kl = c.acceleration_constraints ? 1.0 : c.scalar_value();
  for (int i = 0; i < 12; ++i) {
    const auto& d = e.node_rows[i].derivatives();
    if (kq != 0.0) Jm.block(i, 0, 1, 12) += kq * d.head<12>().transpose();
    if (kl != 0.0) Jm.block(i, 12, 1, m) += kl * d.segment(12, m).transpose();
  }
  for (int i = 0; i < m; ++i) {
    const auto& d = e.constraint[static_cast<size_t>(i)].derivatives();
    if (c.acceleration_constraints) {
      double row = d.head<12>().dot(vdot);
      if (i == angle_row) row -= props_.length * theta_c_dd;
      r[12 + i] += row;
      if (c.mass != 0.0) Jm.block(12 + i, 0, 1, 12) += c.mass * d.head<12>().transpose();
    } else {
      r[12 + i] += e.constraint[static_cast<size_t>(i)].value();
      if (kq != 0.0) Jm.block(12 + i, 0, 1, 12) += kq * d.head<12>().transpose();
    }
  }
  // Damping block: the damper moment c e_H . (w_B - w_A) on the angle's gradients.
  if (c.damping != 0.0 && (props_.damper != 0.0 || props_.damper_piecewise) &&
      (props_.kind == JointKind::revolute || props_.kind == JointKind::spherical)) {
    // d theta / d phi_A and d phi_B are the AD angle's derivatives.
    const auto& dth = e.theta.derivatives();
    const Vec3 thetaA = dth.segment<3>(3), thetaB = dth.segment<3>(9);
    const Vec3 eH = A.R * f_.eA;
    double slope = 0.0;
    damper_law(props_).value(eH.dot(B.w - A.w), slope);
    const double k = c.damping * slope;
    Jm.block<3, 3>(3, 9) += k * thetaA * eH.transpose();
    Jm.block<3, 3>(3, 3) -= k * thetaA * eH.transpose();
    Jm.block<3, 3>(9, 9) += k * thetaB * eH.transpose();
    Jm.block<3, 3>(9, 3) -= k * thetaB * eH.transpose();
  }
}

}  // namespace colibri

namespace colibri {

void Joint::add_command_derivative(const State& state, double scale,
                                   Eigen::Ref<Eigen::VectorXd> column) const {
  if (!props_.follows_controls) return;
  const int m = equations(props_.kind);
  if (props_.kind == JointKind::prescribed) {
    // The angle row l (theta - theta_c), unscaled like the residual's constraint rows.
    column[12 + m - 1] -= scale * props_.length;
    return;
  }
  if (props_.spring == 0.0 && !props_.spring_piecewise) return;
  // The spring moment M_s(theta - theta_c) on the angle's gradients (evaluate_joint):
  // d/d theta_c = -M_s' (thetaA, thetaB).
  const NodeState& A = state.nodes[static_cast<size_t>(node_a_)];
  const NodeState& B = state.nodes[static_cast<size_t>(node_b_)];
  const double theta_c = command(state);
  const Evaluated<AD> e = evaluate_joint(f_, props_, A, B, seeded(A, B, {}), theta_c);
  double slope = 0.0;
  spring_law(props_).value(e.theta.value() - theta_c, slope);
  const auto& dth = e.theta.derivatives();
  column.segment<3>(3) -= (scale * slope) * dth.segment<3>(3);
  column.segment<3>(9) -= (scale * slope) * dth.segment<3>(9);
}

}  // namespace colibri
