// The discretization's spurious part of each root's real part (docs/formulation.md,
// "Spurious damping of the finite-volume beam").
//
// An element that approximates the gradient of a potential without being one
// (Element::approximates_potential: the finite-volume beam) has a stiffness whose
// non-symmetric part, less the connection term of the rotations, is a discretization
// error. With the left perturbation R <- exp(dphi) R the Jacobian of an exact gradient g is
// J = H - 1/2 [g_phi x] on each node's rotation block (H the symmetric Hessian), so
//   K_sp = sum_e [ (K_e - K_e^T) / 2 + 1/2 blockdiag_nodes [r_e,phi x] ]
// vanishes for an exact gradient at any state, equilibrium or not.
//
// A root s = sigma + i w (w != 0) of M s^2 + G s + K with its vector x satisfies
// x^H (M s^2 + G s + K) x = 0, whose imaginary part is, with M symmetric, linear in sigma:
//   sigma (2 w m + Im b) + w Re b + Im k = 0,   m = x^H M x, b = x^H G x, k = x^H K x.
// So sigma is a sum of shares, one per term of G and K; a skew gyroscopic G (Re b = 0) and a
// symmetric K (Im k = 0) contribute none, and the share of K_sp is
//   sigma_sp = - Im(x^H K_sp x) / Im(x^H (2 M s + G) x),
// the work the spurious stiffness does over a cycle of the mode. For a conservative
// structure it is all of sigma; a real mode (Im x parallel to Re x: every mode at Omega = 0,
// the straight blade's uncoupled ones) gets none.
//
// The slope Im x^H P'(s) x is, for a neutral mode of a conservative structure with K >= 0,
// (m w^2 + k) / w >= size / 3, size = 2 |s| |m| + |b|. Where two modes coalesce (the
// gyroscopic instabilities of ground resonance) it is 0: sigma is then set by the
// coalescence, not by the work of any term, and the share would be 0 / 0. So the slope is
// taken no smaller than size / 3 (kSlopeFloor): exact for neutral and lightly damped modes,
// and a rate of the spurious work, never a division by zero, at a coalescence.
#pragma once

#include <vector>

#include "analysis/eigen_analysis.hpp"
#include "model/model.hpp"

namespace colibri {

constexpr double kSlopeFloor = 1.0 / 3.0;

// One element's share of K_sp (local dofs, square): (J - J^T) / 2 + 1/2 [r_phi x] on each
// node's rotation block, J = dr/dq at `state`. Any element: zero (to rounding) for one whose
// loads are an exact gradient (a rigid body in the rotating frame, a spring).
void element_spurious_stiffness(const Element& element, const State& state, Eigen::MatrixXd& A);

// K_sp of the model at `state` (dof_count square; no entries when no element approximates
// a potential).
SparseMatrix spurious_stiffness(const Model& model, const State& state);

// Sets each pair's spurious_real to sigma_sp, from system.K_spurious and the pair's vector
// (in the system's coordinates); 0 for real roots and where K_spurious has no entries.
void spurious_real_parts(const LinearizedSystem& system, std::vector<EigenPair>& pairs);

}  // namespace colibri
