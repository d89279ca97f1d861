#include "structure/rigid_inertia.hpp"

#include "math/rotation.hpp"

namespace colibri {

void add_rigid_inertia(const RigidInertia& body, const NodeState& n, const HubFrameMotion& hub,
                       Eigen::Ref<Vec6> r, Mat6* J, double c_q, double c_v, double c_a) {
  const double m = body.mass;
  const Vec3 b = n.R * body.offset;
  const Mat3 Jn = n.R * body.inertia * n.R.transpose();  // about the node, H
  const Mat3 bx = skew(b);
  const Mat3 Jc = Jn + m * bx * bx;  // about the centre of mass
  const Vec3& W = hub.omega;
  const Vec3 omega = W + n.w;
  const Vec3 alpha = hub.omega_dot + n.wd + W.cross(n.w);
  const Vec3 rc = n.x + b;
  const Vec3 wb = n.w.cross(b);
  const Vec3 ac = hub.acceleration + hub.omega_dot.cross(rc) + W.cross(W.cross(rc)) +
                  2.0 * W.cross(n.v + wb) + n.a + n.wd.cross(b) + n.w.cross(wb);
  const Vec3 Jw = Jc * omega;
  const Vec3 Ja = Jc * alpha;
  r.head<3>() += m * ac;
  r.tail<3>() += Ja + omega.cross(Jw) + b.cross(m * ac);
  if (!J) return;

  const Mat3 Wx = skew(W), wx = skew(n.w), omx = skew(omega);
  const Mat3 centripetal = skew(hub.omega_dot) + Wx * Wx;
  // d a_c / d(each)
  const Mat3 dac_dw = -2.0 * Wx * bx - skew(wb) - wx * bx;
  const Mat3 L = centripetal + 2.0 * Wx * wx + skew(n.wd) + wx * wx;
  const Mat3 dac_dphi = -L * bx;

  Mat6& A = *J;
  if (c_a != 0.0) {
    A.block<3, 3>(0, 0).diagonal().array() += c_a * m;
    A.block<3, 3>(0, 3) += c_a * (-m * bx);
    A.block<3, 3>(3, 0) += c_a * (m * bx);
    A.block<3, 3>(3, 3) += c_a * (Jc - m * bx * bx);
  }
  if (c_v != 0.0) {
    A.block<3, 3>(0, 0) += c_v * (2.0 * m * Wx);
    A.block<3, 3>(0, 3) += c_v * (m * dac_dw);
    A.block<3, 3>(3, 0) += c_v * (2.0 * m * bx * Wx);
    A.block<3, 3>(3, 3) += c_v * (Jc * Wx + omx * Jc - skew(Jw) + m * bx * dac_dw);
  }
  if (c_q != 0.0) {
    A.block<3, 3>(0, 0) += c_q * (m * centripetal);
    A.block<3, 3>(0, 3) += c_q * (m * dac_dphi);
    A.block<3, 3>(3, 0) += c_q * (m * bx * centripetal);
    A.block<3, 3>(3, 3) += c_q * (-skew(Ja) + Jc * skew(alpha) + omx * (Jc * omx - skew(Jw)) +
                                  skew(m * ac) * bx + m * bx * dac_dphi);
  }
}

void add_rigid_energy(const RigidInertia& body, const NodeState& n, const HubFrameMotion& hub,
                      EnergyBalance& balance) {
  const double m = body.mass;
  const Vec3 b = n.R * body.offset;
  const Mat3 bx = skew(b);
  const Mat3 Jc = n.R * body.inertia * n.R.transpose() + m * bx * bx;
  const Vec3 rc = n.x + b;
  const Vec3 omega = hub.omega + n.w;
  const Vec3 vc = n.v + n.w.cross(b) + hub.omega.cross(rc);  // absolute, H components
  balance.kinetic += 0.5 * m * vc.squaredNorm() + 0.5 * omega.dot(Jc * omega);
  balance.linear_momentum += m * vc;
  balance.angular_momentum += rc.cross(m * vc) + Jc * omega;
}

}  // namespace colibri
