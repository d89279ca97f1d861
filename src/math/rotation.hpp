// Rotations on SO(3): exponential and logarithmic maps and their tangent operators.
//
// Perturbation convention (used everywhere in colibri, documented in docs/formulation.md):
// orientations are updated on the LEFT, R <- exp([dphi x]) R, with dphi a rotation vector in
// the frame the orientation maps into (the hub frame H for node orientations). Rotations
// are never added; solvers, integrators and finite differences go through retract().
//
// T(psi) is the left Jacobian of exp: d(exp(psi)) exp(psi)^T = [ (T(psi) dpsi) x ].
// Formulas: Bauchau, Flexible Multibody Dynamics (2011), sec. 4.8; small-angle series keep
// every kernel smooth at psi = 0 (as in Pinocchio's explog.hpp).
#pragma once

#include "math/types.hpp"

namespace colibri {

Mat3 skew(const Vec3& a);                   // [a x]
Mat3 exp_so3(const Vec3& psi);              // rotation matrix of the rotation vector psi
Vec3 log_so3(const Mat3& R);                // rotation vector with |psi| <= pi
Mat3 tangent_so3(const Vec3& psi);          // T(psi), left Jacobian
Mat3 tangent_inverse_so3(const Vec3& psi);  // T(psi)^-1
// D_psi [T(psi) a]: derivative of T(psi) a with respect to psi, for a fixed vector a.
Mat3 tangent_derivative_so3(const Vec3& psi, const Vec3& a);
// The same derivative as a matrix in a, for a fixed direction c:
// D_psi[T(psi) a] c = tangent_directional_so3(psi, c) a.
Mat3 tangent_directional_so3(const Vec3& psi, const Vec3& c);
// Second derivative: D_psi[ D_psi[T(psi) a] c ] for fixed a and c, a matrix in the
// direction of the second derivative (the strain rates' linearization in the beam).
Mat3 tangent_second_derivative_so3(const Vec3& psi, const Vec3& a, const Vec3& c);

// The one retract for a node orientation: R <- exp(dphi) R.
inline Mat3 retract(const Mat3& R, const Vec3& dphi) { return exp_so3(dphi) * R; }
// The matching difference: dphi such that retract(R0, dphi) = R1.
inline Vec3 difference(const Mat3& R0, const Mat3& R1) { return log_so3(R1 * R0.transpose()); }

}  // namespace colibri
