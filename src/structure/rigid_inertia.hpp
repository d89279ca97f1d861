// Inertia of a rigid body attached to a node, in the moving hub frame H.
//
// The body has mass m, centre of mass at offset c (node frame) and inertia J about the
// node (node frame). The absolute acceleration of its centre of mass, in H components, is
//   a_c = a_H + dOmega x r + Omega x (Omega x r) + 2 Omega x dr/dt + d2r/dt2,  r = x + R c
// (DESIGN.md, rotating frame), and the absolute angular velocity is Omega + w. The residual
// is the inertial load at the node:
//   r_f = m a_c,   r_m = J_c alpha + omega x (J_c omega) + (R c) x (m a_c),
// alpha = dOmega + dw + Omega x w. Linearized, this gives the centrifugal softening and
// the Coriolis (gyroscopic) terms; centrifugal stiffening comes from the beam, not here.
#pragma once

#include "model/element.hpp"
#include "model/state.hpp"

namespace colibri {

struct RigidInertia {
  double mass = 0.0;            // [kg]
  Vec3 offset = Vec3::Zero();   // centre of mass in the node frame [m]
  Mat3 inertia = Mat3::Zero();  // about the node, node frame [kg m^2]
};

// Adds the inertial residual r (6) of a body on node `n`; when K is not null also the
// blocks dr/dq (K), dr/dv (C), dr/da (M), each scaled by the matching coefficient and
// added into *K (a single 6x6 sum, as the element interface asks).
void add_rigid_inertia(const RigidInertia& body, const NodeState& n, const HubFrameMotion& hub,
                       Eigen::Ref<Vec6> r, Mat6* J, double c_q, double c_v, double c_a);

// Adds the body's kinetic energy and momenta, in the inertial frame (the hub frame's
// rotation included; its translation velocity is not tracked and taken as zero).
void add_rigid_energy(const RigidInertia& body, const NodeState& n, const HubFrameMotion& hub,
                      EnergyBalance& balance);

}  // namespace colibri
