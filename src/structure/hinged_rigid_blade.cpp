#include "structure/hinged_rigid_blade.hpp"

#include "structure/piecewise_law.hpp"

#include <cmath>
#include <stdexcept>

#include "math/rotation.hpp"

namespace colibri {

RigidBladeProperties RigidBladeProperties::uniform_rod(double mu, double L, double e) {
  RigidBladeProperties p;
  p.mass = mu * L;
  p.first_moment = mu * L * L / 2.0;
  p.second_moment = mu * L * L * L / 3.0;
  p.hinge_offset = e;
  return p;
}

double RigidBladeProperties::damper_moment(double v, double& slope) const {
  return PiecewiseLinearLaw{damper, piecewise, knee_rate, post_knee}.value(v, slope);
}

namespace {

// Hub displacement (H components, z = 0) and its H-frame rates from coordinates x, y.
struct HubMotion {
  Vec3 r = Vec3::Zero(), rd = Vec3::Zero(), rdd = Vec3::Zero();
};

HubMotion hub_motion_of(const State& state, int x, int y) {
  HubMotion h;
  if (x < 0) return h;
  const ScalarState& sx = state.scalars[static_cast<size_t>(x)];
  const ScalarState& sy = state.scalars[static_cast<size_t>(y)];
  h.r = Vec3(sx.q, sy.q, 0.0);
  h.rd = Vec3(sx.v, sy.v, 0.0);
  h.rdd = Vec3(sx.a, sy.a, 0.0);
  return h;
}

// The hub acceleration in H and its derivatives, d a_hub = A_q dr + A_v dr' + P dr'':
//   rotating: a_hub = r'' + 2 Omega x r' + Omega x (Omega x r) + Omega_dot x r, P = I;
//   fixed:    a_hub = P r'', P = Rz(-psi) (F components to H), A_q = A_v = 0.
struct HubAcceleration {
  Vec3 a = Vec3::Zero();
  Mat3 A_q = Mat3::Zero(), A_v = Mat3::Zero(), P = Mat3::Identity();
};

HubAcceleration hub_acceleration(const HubFrameMotion& f, const HubMotion& h, HubFrame frame) {
  HubAcceleration out;
  if (frame == HubFrame::fixed) {
    out.P = exp_so3(-f.azimuth * Vec3::UnitZ());
    out.a = out.P * h.rdd;
    return out;
  }
  out.A_q = skew(f.omega) * skew(f.omega) + skew(f.omega_dot);
  out.A_v = 2.0 * skew(f.omega);
  out.a = h.rdd + out.A_v * h.rd + out.A_q * h.r;
  return out;
}

}  // namespace

HingedRigidBlade::HingedRigidBlade(std::string label, int coordinate, double azimuth, Hinge hinge,
                                   const RigidBladeProperties& properties, int hub_x, int hub_y,
                                   HubFrame hub_frame)
    : label_(std::move(label)),
      coordinate_(coordinate),
      hub_x_(hub_x),
      hub_y_(hub_y),
      p_(properties),
      hub_frame_(hub_frame) {
  r_hat_ = Vec3(std::cos(azimuth), std::sin(azimuth), 0.0);
  axis_ = hinge == Hinge::lag ? Vec3::UnitZ() : Vec3(r_hat_.cross(Vec3::UnitZ()));
}

void HingedRigidBlade::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                           Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const ScalarState& q = state.scalars[static_cast<size_t>(coordinate_)];
  const HubFrameMotion& f = state.frame;
  const double m = p_.mass, S = p_.first_moment, I = p_.second_moment, e = p_.hinge_offset;
  const Vec3 u = exp_so3(q.q * axis_) * r_hat_;
  const Vec3 du = axis_.cross(u);          // u'; u'' = -u
  const Vec3 m1 = S * e * r_hat_ + I * u;  // int s p dm (s from the hinge)
  const double W2 = f.omega.squaredNorm();
  const HubMotion hub = hub_motion_of(state, hub_x_, hub_y_);
  const HubAcceleration ha = hub_acceleration(f, hub, hub_frame_);
  const Vec3 a_o = f.acceleration + ha.a;
  double damper_slope = 0.0;
  const double damper_moment = p_.damper_moment(q.v, damper_slope);
  r[0] += I * q.a + damper_moment + p_.spring * q.q + S * du.dot(a_o) +
          f.omega_dot.dot(m1.cross(du)) + f.omega.dot(du) * f.omega.dot(m1) -
          W2 * S * e * du.dot(r_hat_);
  const bool hub_on = hub_x_ >= 0;
  // The blade's inertial force on the hub's equations.
  const Vec3 c1 = m * e * r_hat_ + S * u;  // first moment about the hub centre
  const Vec3 c1d = S * du * q.v;           // its rate in H
  const Vec3 c1dd = S * (du * q.a - u * q.v * q.v);
  if (hub_on) {
    const Vec3 F = m * a_o + f.omega_dot.cross(c1) + f.omega.cross(f.omega.cross(c1)) +
                   2.0 * f.omega.cross(c1d) + c1dd;
    const Vec3 F_hub = ha.P.transpose() * F;  // in the hub coordinates' frame
    r[1] += F_hub.x();
    r[2] += F_hub.y();
  }
  if (!J) return;
  // d/d beta with du/d beta = u' -> u'' = -u, d m1 = I u'.
  const double dr_q = p_.spring - S * u.dot(a_o) + f.omega_dot.dot(I * du.cross(du) - m1.cross(u)) -
                      f.omega.dot(u) * f.omega.dot(m1) + f.omega.dot(du) * I * f.omega.dot(du) +
                      W2 * S * e * u.dot(r_hat_);
  (*J)(0, 0) += c.stiffness * dr_q + c.damping * damper_slope + c.mass * I;
  if (!hub_on) return;
  // Hinge row against the hub coordinates: S u' . (A_q dr + A_v dr' + P dr'').
  for (int k = 0; k < 2; ++k) {
    (*J)(0, 1 + k) += S * (c.stiffness * du.dot(ha.A_q.col(k)) + c.damping * du.dot(ha.A_v.col(k)) +
                           c.mass * du.dot(ha.P.col(k)));
  }
  // Hub rows P^T F: d F = m (A_q dr + A_v dr' + P dr'') + (dF/dbeta) dbeta + ...
  const Vec3 dF_q = ha.P.transpose() * (S * (f.omega_dot.cross(du) +
                                             f.omega.cross(f.omega.cross(du)) -
                                             2.0 * f.omega.cross(u) * q.v - u * q.a - du * q.v * q.v));
  const Vec3 dF_v = ha.P.transpose() * (S * (2.0 * f.omega.cross(du) - 2.0 * u * q.v));
  const Vec3 dF_a = ha.P.transpose() * (S * du);
  const Mat3 H_q = m * ha.P.transpose() * ha.A_q, H_v = m * ha.P.transpose() * ha.A_v;
  for (int i = 0; i < 2; ++i) {
    (*J)(1 + i, 0) += c.stiffness * dF_q[i] + c.damping * dF_v[i] + c.mass * dF_a[i];
    for (int k = 0; k < 2; ++k)
      (*J)(1 + i, 1 + k) +=
          c.stiffness * H_q(i, k) + c.damping * H_v(i, k) + c.mass * m * (i == k ? 1.0 : 0.0);
  }
}

HubSupport::HubSupport(std::string label, int hub_x, int hub_y,
                       const HubSupportProperties& properties, HubFrame frame)
    : label_(std::move(label)), hub_x_(hub_x), hub_y_(hub_y), p_(properties), frame_(frame) {
  if (frame == HubFrame::rotating && !properties.isotropic())
    throw std::invalid_argument(
        "HubSupport: anisotropic supports are periodic in the rotating frame; write the hub in "
        "the fixed frame");
}

void HubSupport::add(const State& state, Eigen::Ref<Eigen::VectorXd> r,
                     Eigen::Ref<Eigen::MatrixXd>* J, const JacobianCoefficients& c) const {
  const HubFrameMotion& f = state.frame;
  const HubMotion hub = hub_motion_of(state, hub_x_, hub_y_);
  if (frame_ == HubFrame::fixed) {
    const double M[2] = {p_.mass_x, p_.mass_y}, C[2] = {p_.damping_x, p_.damping_y},
                 K[2] = {p_.stiffness_x, p_.stiffness_y};
    // The hub frame's own origin acceleration, in F.
    const Vec3 a_frame = exp_so3(f.azimuth * Vec3::UnitZ()) * f.acceleration;
    for (int i = 0; i < 2; ++i) {
      r[i] += M[i] * (hub.rdd[i] + a_frame[i]) + C[i] * hub.rd[i] + K[i] * hub.r[i];
      if (J) (*J)(i, i) += c.stiffness * K[i] + c.damping * C[i] + c.mass * M[i];
    }
    return;
  }
  const double mass = p_.mass_x, damping = p_.damping_x, stiffness = p_.stiffness_x;
  const HubAcceleration ha = hub_acceleration(f, hub, frame_);
  const Vec3 a = f.acceleration + ha.a;
  // Damping on the velocity in the non-rotating frame: r' + Omega x r (H components).
  const Vec3 v_fixed = hub.rd + f.omega.cross(hub.r);
  const Vec3 F = mass * a + damping * v_fixed + stiffness * hub.r;
  r[0] += F.x();
  r[1] += F.y();
  if (!J) return;
  const Mat3 Wx = skew(f.omega);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 2; ++k) {
      const double id = i == k ? 1.0 : 0.0;
      (*J)(i, k) += c.stiffness * (mass * ha.A_q(i, k) + damping * Wx(i, k) + stiffness * id) +
                    c.damping * (mass * ha.A_v(i, k) + damping * id) + c.mass * mass * id;
    }
}

}  // namespace colibri
