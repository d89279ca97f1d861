// Joints between two nodes, with Lagrange multipliers (DESIGN.md: joints; STYLE.md).
//
// Node A (the parent; it may be clamped to the hub frame) and node B meet at a joint point,
// a_A in A's node frame and b_B in B's:
//   spherical:   c_1 = x_B + R_B b - x_A - R_A a = 0                          (3 equations)
//   revolute:    c_1 and, at a second point a length l along the axis e,
//                c_2,i = n_i . (x_B + R_B (b + l e_B) - x_A - R_A (a + l e_A)) = 0,
//                n_i = R_A t_i (t_1, t_2 normal to e_A)                        (5 equations)
//   prescribed:  revolute and l (theta - theta_c(t)) = 0: a pitch bearing driven rigidly by
//                the controls                                                 (6 equations)
//   in_plane:    e_H . c_1 = 0, the two normal rows c_2,i and l theta = 0: B slides in the
//                plane normal to e without turning (a hub on in-plane springs)  (4 equations)
//   tilting:     e_H . c_1 = 0 and l theta = 0: B slides in the plane and tilts freely but
//                does not turn about e (a hub that rolls and pitches with the airframe;
//                to first order in the tilt, theta is B's turn about e)      (2 equations)
// A spherical joint may carry a spring (and a damper) about its axis: the pitch link of a
// spherical bearing, flap and lag free, the pitch through the link.
// The hinge angle theta about e is atan2((u_A x u_B) . e_H, u_A . u_B), u_A = R_A t_1,
// u_B = R_B t_1B, e_H = R_A e_A (zero in the reference state). A revolute joint carries a
// spring and a damper about its axis, M = M_s(theta - theta_c) + M_d(theta_dot) with
// theta_dot = e_H . (w_B - w_A), each linear (k, c) or piecewise linear
// (structure/piecewise_law.hpp): hinge springs and lag dampers, and a pitch bearing with the
// pitch-link (control system) stiffness k towards the swashplate command
//   theta_c = theta_0 + theta_1c cos(psi + psi_k) + theta_1s sin(psi + psi_k),
// psi the rotor azimuth (state.frame), psi_k the blade's, the controls those of the state
// (State::controls: inputs, so one model serves every collective and cyclic); a joint that
// does not follow the controls (a weld, a hinge) has theta_c = 0.
//
// The multipliers are model scalars flagged Scalar::multiplier (reactions, in N: forces of
// c_1, c_2 and of the angle equation); the residual gets G^T lambda (G = dc/dq), and the
// constraint rows c, unscaled: the assembler multiplies the multipliers' rows (the dof
// map's constraint rows) by the solver's scale, 1 / (h^2 beta') in the time integrator,
// which keeps the iteration matrix [M + h^2 beta' K, G^T; G, 0] well conditioned as
// h shrinks (Bottasso, Bauchau and Cardona, SIAM J. Sci. Comput. 29, 2007). With
// acceleration_constraints (consistent initial accelerations) the rows are G vdot - l
// theta_c'' (the start is at rest relative to H, as every march here starts).
//
// The stiffness block (reactions, spring and damper moments through the moving axes) is
// differentiated exactly by forward-mode automatic differentiation (Eigen's AutoDiffScalar
// with a fixed 18-vector of derivatives: no allocation); the damping block is by hand.
#pragma once

#include <array>
#include <string>

#include "model/element.hpp"

namespace colibri {

enum class JointKind { spherical, revolute, prescribed, in_plane, tilting };

struct JointProperties {
  JointKind kind = JointKind::revolute;
  Vec3 point = Vec3::Zero();      // joint point in H, reference configuration [m]
  Vec3 axis = Vec3::UnitZ();      // hinge axis in H, reference (revolute, prescribed)
  double length = 1.0;            // l: second point along the axis; scales the angle row [m]
  double spring = 0.0;            // k about the axis [N m/rad] (revolute)
  double damper = 0.0;            // c about the axis [N m s/rad] (revolute)
  // The damper's law beyond linear (structure/piecewise_law.hpp): piecewise linear in the
  // rate, slope `damper` up to damper_knee_rate [rad/s], damper_post_knee [N m s/rad] beyond.
  bool damper_piecewise = false;
  double damper_knee_rate = 0.0;
  double damper_post_knee = 0.0;
  // The spring's law beyond linear: piecewise linear in theta - theta_c, slope `spring` up
  // to spring_knee [rad], spring_post_knee [N m/rad] beyond.
  bool spring_piecewise = false;
  double spring_knee = 0.0;
  double spring_post_knee = 0.0;
  bool follows_controls = false;  // theta_c from the state's controls (a pitch bearing)
  double command_azimuth = 0.0;   // psi_k: the blade's azimuth offset [rad]
};

class Joint final : public Element {
 public:
  // node_a, node_b: model nodes (reference positions and orientations x0/R0 given);
  // multipliers: the model scalars of its reactions (3, 5 or 6, in order).
  Joint(std::string label, int node_a, int node_b, const Vec3& xa0, const Mat3& Ra0,
        const Vec3& xb0, const Mat3& Rb0, const JointProperties& properties,
        const std::array<int, 6>& multipliers);

  static int equations(JointKind kind) {
    switch (kind) {
      case JointKind::spherical: return 3;
      case JointKind::revolute: return 5;
      case JointKind::prescribed: return 6;
      case JointKind::in_plane: return 4;
      case JointKind::tilting: return 2;
    }
    return 0;
  }

  const std::string& label() const override { return label_; }
  int node_count() const override { return 2; }
  int node(int i) const override { return i == 0 ? node_a_ : node_b_; }
  int scalar_count() const override { return equations(props_.kind); }
  int scalar(int i) const override { return multipliers_[static_cast<size_t>(i)]; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;
  void add_energy(const State& state, EnergyBalance& balance) const override;

  // Hinge angle theta [rad] and the command theta_c at the state's azimuth.
  double angle(const State& state) const;
  double command(const State& state) const;
  // d r / d theta_c (local rows, size local_dofs()) added times `scale`: a control's column
  // of the residual (rotor/control_derivative.hpp), constraint rows unscaled (as the
  // residual's). Zero for a joint that follows no controls.
  void add_command_derivative(const State& state, double scale,
                              Eigen::Ref<Eigen::VectorXd> column) const;
  bool follows_controls() const { return props_.follows_controls; }
  double command_azimuth() const { return props_.command_azimuth; }
  // The axis e_H = R_A e_A in H at the state.
  Vec3 axis_in_hub(const State& state) const {
    return state.nodes[static_cast<size_t>(node_a_)].R * f_.eA;
  }

  // The templated residual (public for the implementation file's helpers only).
  struct Frames {
    Vec3 a, b;          // joint point offsets in A's, B's node frames
    Vec3 eA, eB;        // axis in A's, B's node frames
    Vec3 t1A, t2A, t1B; // normals to the axis (A's frame), t_1 in B's
  };

 private:
  std::string label_;
  int node_a_, node_b_;
  JointProperties props_;
  std::array<int, 6> multipliers_;
  Frames f_;
};

}  // namespace colibri
