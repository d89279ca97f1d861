// Three-node finite-volume beam (Ghiringhelli, Masarati and Mantegazza, AIAA J. 38(1),
// 2000; seed notes section 3.3), geometrically exact, written in the hub frame H.
//
// Nodes at xi = -1, 0, 1. Positions are interpolated with quadratic shape functions;
// orientations through the rotation vectors of the end nodes relative to the current
// orientation of the middle node (Crisfield and Jelenic, Proc. R. Soc. A 455, 1999):
//   psi_i = log(R_i R_2^T),  R(xi) = exp(sum N_i psi_i) R_2,
// which keeps the strains objective and path independent (they are total, never
// accumulated). At the evaluation points xi = -+1/sqrt(3) the strains are
//   nu = R^T p' - nu0,   kappa = R^T k - kappa0,   [k x] = R' R^T,  k = T(psi) psi'
// (nu0, kappa0 from the same interpolation of the reference configuration, so the
// reference state has zero residual) and the internal loads come from the 6x6 section law,
// (F, M) = R (D e + D_v e_dot), with the viscous (structural damping) part D_v on the
// exact material rates of the discrete strains, e_dot = B(q) (v, w) (beam_interpolation.hpp;
// objective: zero for any rigid velocity field, the hub frame's rotation included, since
// velocities are relative to H and the strains are invariant under rigid motions). Each
// node balances the internal loads at the boundaries of its node-centred volume: node 1
// owns [-1, xi_a], node 2 [xi_a, xi_b], node 3 [xi_b, 1].
// Inertia is lumped on the same volumes as a rigid body per node (structure/rigid_inertia).
#pragma once

#include <array>
#include <string>

#include "model/element.hpp"
#include "structure/rigid_inertia.hpp"

namespace colibri {

class FiniteVolumeBeam final : public Element {
 public:
  // nodes: model indices; x0, R0: their reference positions and orientations (H);
  // stiffness: section law at the two evaluation points (section frame of each point);
  // inertia: the rigid inertia of each node's volume (use volume_inertia());
  // damping: the viscous section law D_v at the two points (zero: no structural damping,
  // and then every result is bit for bit the undamped element's).
  FiniteVolumeBeam(std::string label, const std::array<int, 3>& nodes,
                   const std::array<Vec3, 3>& x0, const std::array<Mat3, 3>& R0,
                   const std::array<Mat6, 2>& stiffness, const std::array<RigidInertia, 3>& inertia,
                   const std::array<Mat6, 2>& damping = {Mat6::Zero(), Mat6::Zero()});

  const std::string& label() const override { return label_; }
  int node_count() const override { return 3; }
  int node(int i) const override { return nodes_[static_cast<size_t>(i)]; }
  void add(const State& state, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::MatrixXd>* J,
           const JacobianCoefficients& c) const override;
  // Not variational: its bending stiffness is slightly non-symmetric (docs/formulation.md,
  // "Energy" and "Spurious damping of the finite-volume beam").
  bool approximates_potential() const override { return true; }
  // Kinetic energy of the three node volumes; strain energy of the quadratic form whose
  // gradient the finite-volume equations are for a straight linear element (see .cpp).
  void add_energy(const State& state, EnergyBalance& balance) const override;
  // Unstressed and at rest: K = sum over the two cuts of A_g R_g D_g B_g (A_g: cut loads to
  // nodal loads with the arms, R_g: section to hub frame, B_g: strain increments), so
  // Q = [D_a B_a; D_b B_b], P = [(A_a R_a)^T; (A_b R_b)^T]. False when stressed or moving.
  int stiffness_factor_rows() const override { return 12; }
  bool stiffness_factor(const State& state, Eigen::Ref<Eigen::MatrixXd> P,
                        Eigen::Ref<Eigen::MatrixXd> Q) const override;

  // Strains (nu, kappa), their rates and internal loads (F, M in H, the viscous part
  // included) at evaluation point g (0 or 1).
  struct PointLoads {
    Vec6 strain;
    Vec6 strain_rate;
    Vec3 force;
    Vec3 moment;
    Vec3 position;
  };
  PointLoads evaluate(const State& state, int g) const;

  static constexpr double xi_eval = 0.57735026918962576451;  // 1/sqrt(3)
  // Quadratic shape functions and their derivatives at xi.
  static std::array<double, 3> shape(double xi);
  static std::array<double, 3> shape_derivative(double xi);

 private:
  std::string label_;
  std::array<int, 3> nodes_;
  std::array<Mat6, 2> stiffness_;
  std::array<Mat6, 2> damping_;
  bool damped_ = false;  // any nonzero entry in damping_
  std::array<RigidInertia, 3> inertia_;
  std::array<double, 2> jacobian_;  // ds/dxi at the evaluation points (reference)
  std::array<Vec6, 2> strain0_;     // (nu0, kappa0)
};

}  // namespace colibri
