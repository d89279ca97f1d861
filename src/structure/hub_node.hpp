// The hub of elastic blades as a node on isotropic springs and dampers to the ground,
// written in the rotating hub frame H (rotor/rotor_model.cpp joins the blade roots to it;
// a joint keeps it from spinning about the shaft or moving along it: in_plane when it only
// translates, tilting when the airframe rolls and pitches; structure/joint.hpp).
//
// The ground point is H's origin. The in-plane support acts on the hub's displacement x
// (H components) and on its velocity relative to the ground, v + Omega x x (the damper does
// not turn with the rotor), in the plane normal to the shaft e_z (P = I - e_z e_z^T):
//   r_f = m a_c + k P x + c P (v + Omega x x),
// with the airframe's mass m at its centre of mass, a height h below the hub on the tilted
// shaft (x + R (-h e_z); h = 0 without tilt), as a point mass in the moving frame
// (structure/rigid_inertia).
//
// Roll and pitch (air resonance; the hub with the airframe tilting about the hub's centre).
// The frame H turns about the shaft (its angular velocity Omega along e_z, as every
// analysis here prescribes), so that R Omega is the rotor's spin carried by the tilt:
// the hub node turns with R; the airframe is the hub without the rotor's spin, so its
// absolute angular velocity in H components is omega_a = Omega + w - R Omega (w + Omega x a
// for a small tilt a). With the airframe's tilt inertia I (about its centre of mass, the
// same about both in-plane axes), a tilt spring and a ground-relative tilt damper:
//   r_m += I (omega_a' + Omega x omega_a) + k_t e_z x n + c_t P omega_a,   n = R e_z,
// omega_a' = Omega' + w' - w x (R Omega) - R Omega'. The spring moment is the gradient of
// k_t (1 - e_z . n) (k_t a for a small tilt). The spin about the shaft is the joint's: the
// airframe's inertia about the shaft does not enter. With equal values in every in-plane
// direction the equations are the same at every azimuth: time-invariant in H (anisotropic
// supports are periodic in H: the rigid rotor's multiblade route handles those).
#pragma once

#include <string>

#include "model/element.hpp"
#include "structure/rigid_inertia.hpp"

namespace colibri {

struct HubNodeProperties {
  double mass = 0.0;          // airframe mass without the blades [kg]
  double stiffness = 0.0;     // in-plane, at the hub [N/m]
  double damping = 0.0;       // in-plane, at the hub [N s/m]
  bool tilts = false;         // roll and pitch
  double tilt_inertia = 0.0;  // about the centre of mass [kg m^2]
  double tilt_stiffness = 0.0;  // [N m/rad]
  double tilt_damping = 0.0;    // [N m s/rad]
  double centre_below_hub = 0.0;  // h [m]
};

class HubNode final : public Element {
 public:
  // node: the hub's node (reference at H's origin, unturned); shaft: e_z in H.
  HubNode(std::string label, int node, const HubNodeProperties& properties, const Vec3& shaft);

  const std::string& label() const override { return label_; }
  int node_count() const override { return 1; }
  int node(int) const override { return node_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;
  void add_energy(const State& state, EnergyBalance& balance) const override;

 private:
  std::string label_;
  int node_;
  HubNodeProperties p_;
  Vec3 ez_;
  Mat3 P_;                 // projection on the hub plane
  RigidInertia airframe_;  // the airframe's mass at its centre of mass
};

}  // namespace colibri
