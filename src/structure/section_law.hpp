// Sectional stiffness of a beam: the 6x6 matrix D relating the generalized strains
// e = (nu1, nu2, nu3, kappa1, kappa2, kappa3) about the blade reference line to the internal
// force and moment (N1, N2, N3, M1, M2, M3) = D e, in the section frame S
// (axis 1 along the span, 2 in the rotor plane towards the leading edge (lag), 3 flap).
//
// From engineering properties with offsets (see docs/case_schema.md, "Section stiffness"):
// the strains at a point d = (0, d_lag, d_flap) of the section plane are T_d e with
//   T_d = [[I, -skew(d)], [0, I]]          (3x3 blocks; nu_d = nu - d x kappa),
// so the axial strain at d is nu1 + d_flap kappa2 - d_lag kappa3. The tension and bending
// stiffnesses act at the elastic axis e, the shear and torsion stiffnesses at the shear
// centre s:
//   D = T_e^T diag(EA, 0, 0, 0, EI_flap, EI_lag) T_e
//     + T_s^T diag(0, GA_lag, GA_flap, GJ, 0, 0) T_s.
// It follows from the strain energy of a rigid section: 2U = EA (nu1 + e_f k2 - e_l k3)^2
// + EI_flap k2^2 + EI_lag k3^2 + GA_lag (nu2 - s_f k1)^2 + GA_flap (nu3 + s_l k1)^2 + GJ k1^2.
#pragma once

#include <string>

#include "math/types.hpp"

namespace colibri {

// D about the reference line. Units: EA, GA_* [N]; GJ, EI_* [N m^2]; offsets [m], given as
// (lag, flap) components along section axes 2 and 3: ea_* the elastic axis (tension and
// bending centre), sc_* the shear centre.
Mat6 stiffness_from_engineering(double EA, double GA_lag, double GA_flap, double GJ, double EI_flap,
                                double EI_lag, double ea_lag, double ea_flap, double sc_lag,
                                double sc_flap);

// Throws InputError(where, key, ...) unless D is finite, symmetric
// (max|D - D^T| <= 1e-12 max|D|) and positive definite (Cholesky of the 6x6 succeeds).
// The message says which test failed and by how much.
void check_section_stiffness(const Mat6& D, const std::string& where, const std::string& key);

// Throws InputError(where, key, ...) unless the viscous section law D_v is finite,
// symmetric (as above) and positive semi-definite (smallest eigenvalue >= -1e-12 max|D_v|:
// a negative one would feed energy into the structure).
void check_section_damping(const Mat6& Dv, const std::string& where, const std::string& key);

}  // namespace colibri
