// Quasi-steady strip aerodynamics on a rigid blade hinged at an offset (HingedRigidBlade),
// the same blade-element model as the beams' (aero/strip_aerodynamics.hpp) on the rigid
// blade's kinematics, for rotors whose case needs no elastic modes (Lock-number flap
// dynamics, aeromechanical stability with rigid blades).
//
// A station at distance s from the hinge (Gauss points over the aerodynamic span) is at
// p = e r_hat + s u, u = exp(beta a) r_hat, moving with V = Omega x p + s beta' u' (u' = a x u)
// in the hub frame H. Its section frame: span u, lead t and normal n (flap hinge: t = z x
// r_hat fixed, n = u x t; lag hinge: t = u', n = z), turned by the pitch theta about u,
// theta = theta_0 + theta_1c cos(psi_b) + theta_1s sin(psi_b) (the state's controls; psi_b
// the blade's azimuth from downstream, frame azimuth plus its place in H):
// chord c = cos(theta) t + sin(theta) n, normal m = -sin(theta) t + cos(theta) n. The air
// relative to the section, w = A + i - V (freestream A, induced i = -v_0 z), gives
// u2 = c . w, u3 = m . w, U = |(u2, u3)|, alpha = atan2(u3, -u2), Mach U / a, and the force
// per unit span f = rho U chord / 2 ((cl u3 + cd u2) c + (-cl u2 + cd u3) m). The hinge
// coordinate's generalized force is Q = sum_w s u' . f, subtracted from its residual; with
// uniform momentum inflow the element also subtracts its thrust z . sum_w f from v_0's row
// (aero/inflow.hpp). The Jacobian (beta, beta', v_0) is analytic.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "aero/airfoil_table.hpp"
#include "aero/strip_aerodynamics.hpp"

namespace colibri {

struct RigidBladeStation {
  double s = 0.0;       // distance from the hinge along the blade [m]
  double weight = 0.0;  // span it stands for [m]
  double chord = 0.0;   // [m]
  const AirfoilTable* airfoil = nullptr;
  const AirfoilTable* airfoil_outboard = nullptr;  // blended in with weight `blend`
  double blend = 0.0;
};

// The air loads of one blade at a state, in the hub frame H: their resultant force and
// moment about the hub centre, and the power they take from the rotor split by where it goes
// (the mean of the three over a periodic orbit is the shaft power: docs/formulation.md,
// "Power and its split"): induced -sum f . i (i the induced velocity), parasite -sum f . A
// (A the freestream: the work against the flight path), profile sum f . w (w the air relative
// to the section: the drag's work).
struct BladeAirloads {
  Vec3 force = Vec3::Zero();   // [N]
  Vec3 moment = Vec3::Zero();  // [N m]
  double induced_power = 0.0, parasite_power = 0.0, profile_power = 0.0;  // [W]
};

class RigidBladeAerodynamics final : public Element {
 public:
  enum class Hinge { flap, lag };
  // coordinate: model scalar of the hinge angle; inflow_state: v_0 (uniform inflow) or -1.
  RigidBladeAerodynamics(std::string label, int coordinate, double azimuth, Hinge hinge,
                         double hinge_offset, std::vector<RigidBladeStation> stations,
                         std::shared_ptr<const RotorAeroEnvironment> environment,
                         int inflow_state);

  const std::string& label() const override { return label_; }
  int node_count() const override { return 0; }
  int node(int) const override { return -1; }
  int scalar_count() const override { return inflow_state_ >= 0 ? 2 : 1; }
  int scalar(int i) const override { return i == 0 ? coordinate_ : inflow_state_; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;

  // d r / d theta (local rows) added times `scale`, theta the blade's pitch: the controls'
  // columns of the residual (rotor/control_derivative.hpp), analytic.
  void add_pitch_derivative(const State& state, double scale,
                            Eigen::Ref<Eigen::VectorXd> column) const;
  double azimuth() const { return azimuth_; }

  // The blade's air loads (their thrust is z . force, the torque the shaft supplies -z . moment).
  BladeAirloads loads(const State& state) const;

 private:
  std::string label_;
  int coordinate_, inflow_state_;
  Vec3 r_hat_, axis_;
  Hinge hinge_;
  double azimuth_, e_;
  // The blade's pitch at the frame azimuth of `state` (its controls).
  double pitch(const State& state) const;
  // The generalized force Q and the thrust T with their derivatives.
  struct Sums {
    double Q = 0.0, dQ_beta = 0.0, dQ_rate = 0.0, dQ_inflow = 0.0, dQ_pitch = 0.0;
    double T = 0.0, dT_beta = 0.0, dT_rate = 0.0, dT_inflow = 0.0, dT_pitch = 0.0;
  };
  Sums evaluate(const State& state) const;
  std::vector<RigidBladeStation> stations_;
  std::shared_ptr<const RotorAeroEnvironment> env_;
};

}  // namespace colibri
