// A rigid blade on a hinge, written in the rotating hub frame H, with the hinge angle as a
// second-order generalized coordinate (Model::add_scalar with second_order): for a rotor
// whose case needs no elastic blade modes (STYLE.md: model only what the case needs).
//
// The hinge sits at e r_hat (r_hat the blade's azimuth direction in H, e the hinge offset),
// its axis a is the shaft axis z (lag hinge, angle positive against the rotation... see
// below) or r_hat x z (flap hinge, angle positive tip up). A blade point at distance s from
// the hinge is at p = e r_hat + s u, u = exp(beta a) r_hat, u' = a x u, u'' = -u. With the
// blade's mass moments about the hinge m, S = int s dm, I = int s^2 dm, Lagrange's
// equation of the hinge angle in the frame H (angular velocity Omega, its rate Omega_dot,
// origin acceleration a_o) is
//   r = I beta'' + C beta' + K beta + S u'.a_o + Omega_dot . ((S e r_hat + I u) x u')
//       + (Omega . u')(Omega . (S e r_hat + I u)) - |Omega|^2 S e (u'. r_hat) = 0
// (the Coriolis term u'.(Omega x u') vanishes for a single hinge). Linearized: flap
// nu^2 = 1 + S e / I + K/(I Omega^2), lag nu^2 = S e / I + K/(I Omega^2), the classic
// rigid-blade results. For the lag hinge the angle is positive about +z (the direction of
// rotation: a lead); zeta = -beta is the lag angle.
//
// On a moving hub (HubSupport): the hub's in-plane displacement r (two second-order
// coordinates) adds to a_o, for r in H, a_hub = r'' + 2 Omega x r' + Omega x (Omega x r)
// + Omega_dot x r, and for r in the non-rotating frame F (rotated by the azimuth psi from
// H), a_hub = Rz(-psi) r'' (F is inertial); and the blade adds its inertial force
//   F = m a_o + Omega_dot x m1 + Omega x (Omega x m1) + 2 Omega x m1' + m1'',
//   m1 = m e r_hat + S u   (first moment about the hub centre),
// to the hub's two equations (x, y components in H, or F rotated back by Rz(psi)): the
// linear momentum of hub and blades together.
#pragma once

#include <string>

#include "model/element.hpp"

namespace colibri {

// Where the hub's displacement coordinates are written.
//   rotating: r in the rotating hub frame H (isotropic supports only: they are invariant
//             under the rotation, so the equations stay time-invariant in H);
//   fixed:    r in the non-rotating frame F (any supports; the blades see the hub through
//             the azimuth, the equations are periodic and the multiblade transform,
//             analysis/multiblade.hpp, makes them time-invariant for identical blades).
enum class HubFrame { rotating, fixed };

struct RigidBladeProperties {
  double mass = 0.0;           // m [kg]
  double first_moment = 0.0;   // S about the hinge [kg m]
  double second_moment = 0.0;  // I about the hinge [kg m^2]
  double hinge_offset = 0.0;   // e [m]
  double spring = 0.0;         // K [N m/rad]
  double damper = 0.0;         // C [N m s/rad]
  // Damper law: linear (moment C beta'), or piecewise linear in the rate: C beta' up to the
  // knee rate |beta'| = knee_rate [rad/s], then slope post_knee [N m s/rad] beyond (a
  // hydraulic damper's relief valve: post_knee << C; a saturating damper: post_knee = 0).
  bool piecewise = false;
  double knee_rate = 0.0;
  double post_knee = 0.0;
  // The damper moment at rate v and its slope dM/dv.
  double damper_moment(double v, double& slope) const;

  // A uniform rod of mass per length mu [kg/m] and length L [m] from the hinge.
  static RigidBladeProperties uniform_rod(double mu, double L, double e);
};

class HingedRigidBlade final : public Element {
 public:
  enum class Hinge { flap, lag };
  // coordinate: model scalar index of the hinge angle (a second-order coordinate);
  // azimuth: the blade's azimuth in H [rad]; hub_x, hub_y: the hub displacement
  // coordinates of a HubSupport, or -1 for a hub fixed to H.
  HingedRigidBlade(std::string label, int coordinate, double azimuth, Hinge hinge,
                   const RigidBladeProperties& properties, int hub_x = -1, int hub_y = -1,
                   HubFrame hub_frame = HubFrame::rotating);

  const std::string& label() const override { return label_; }
  int node_count() const override { return 0; }
  int node(int) const override { return -1; }
  int scalar_count() const override { return hub_x_ >= 0 ? 3 : 1; }
  int scalar(int i) const override { return i == 0 ? coordinate_ : i == 1 ? hub_x_ : hub_y_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;

 private:
  std::string label_;
  int coordinate_, hub_x_, hub_y_;
  Vec3 r_hat_, axis_;
  RigidBladeProperties p_;
  HubFrame hub_frame_;
};

// In-plane supports of the hub in the non-rotating frame: x, y values.
struct HubSupportProperties {
  double mass_x = 0.0, mass_y = 0.0;            // hub/airframe without the blades [kg]
  double stiffness_x = 0.0, stiffness_y = 0.0;  // [N/m]
  double damping_x = 0.0, damping_y = 0.0;      // [N s/m]
  bool isotropic() const {
    return mass_x == mass_y && stiffness_x == stiffness_y && damping_x == damping_y;
  }
};

// The hub (or airframe) on in-plane springs and dampers in the non-rotating frame, plus
// the blades' inertial forces (HingedRigidBlade):
//   rotating frame (isotropic): M a_hub + C (r' + Omega x r) + K r = 0 (x, y in H),
//   fixed frame:                diag(M) r'' + diag(C) r' + diag(K) r = 0 (x, y in F).
class HubSupport final : public Element {
 public:
  // Throws std::invalid_argument for anisotropic supports in the rotating frame.
  HubSupport(std::string label, int hub_x, int hub_y, const HubSupportProperties& properties,
             HubFrame frame);
  const std::string& label() const override { return label_; }
  int node_count() const override { return 0; }
  int node(int) const override { return -1; }
  int scalar_count() const override { return 2; }
  int scalar(int i) const override { return i == 0 ? hub_x_ : hub_y_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;

 private:
  std::string label_;
  int hub_x_, hub_y_;
  HubSupportProperties p_;
  HubFrame frame_;
};

}  // namespace colibri
