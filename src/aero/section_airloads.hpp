// The quasi-steady section loads of strip theory, shared by the beams' strips
// (aero/strip_aerodynamics.cpp) and the rigid blades' (aero/rigid_blade_aerodynamics.cpp):
// one kernel, so that the two routes cannot drift apart.
//
// In the airfoil's plane, the air relative to the section has a chordwise component u2
// (along the chord towards the leading edge, so that -u2 is the oncoming flow) and a normal
// one u3; U = |(u2, u3)|, alpha = atan2(u3, -u2) over the full circle (reverse flow), Mach
// U / a. With k = rho c w / 2 (w the span the section stands for), the force along the
// chord and normal axes and the pitching moment about the a.c. are
//   f2 = k U (cl u3 + cd u2),   f3 = k U (-cl u2 + cd u3),   m = k c U^2 cm,
// and their partials in (u2, u3) are exact, through the table's derivatives in alpha and
// Mach (da/du2 = u3/U^2, da/du3 = -u2/U^2, dU/du_i = u_i/U).
#pragma once

#include <cmath>

#include "aero/airfoil_table.hpp"

namespace colibri {

struct SectionAirloads {
  double f2 = 0.0, f3 = 0.0, m = 0.0;          // [N, N m] (per unit span when k has no w)
  double f2_2 = 0.0, f2_3 = 0.0, f3_2 = 0.0, f3_3 = 0.0;  // d f_i / d u_j
  double m_2 = 0.0, m_3 = 0.0;                 // d m / d u_j
};

// The airspeed must not vanish (a section with no relative air carries no load: the caller
// skips it).
inline SectionAirloads section_airloads(const AirfoilCoefficients& a, double u2, double u3,
                                        double k, double chord, double speed_of_sound,
                                        bool linearize) {
  SectionAirloads s;
  const double U2 = u2 * u2 + u3 * u3, U = std::sqrt(U2);
  const double g2 = a.cl * u3 + a.cd * u2, g3 = -a.cl * u2 + a.cd * u3;
  s.f2 = k * U * g2;
  s.f3 = k * U * g3;
  s.m = k * chord * U2 * a.cm;
  if (!linearize) return s;
  const double dU2 = u2 / U, dU3 = u3 / U;
  const double da2 = u3 / U2, da3 = -u2 / U2;
  const double dM2 = dU2 / speed_of_sound, dM3 = dU3 / speed_of_sound;
  const double dcl2 = a.dcl_dalpha * da2 + a.dcl_dmach * dM2;
  const double dcl3 = a.dcl_dalpha * da3 + a.dcl_dmach * dM3;
  const double dcd2 = a.dcd_dalpha * da2 + a.dcd_dmach * dM2;
  const double dcd3 = a.dcd_dalpha * da3 + a.dcd_dmach * dM3;
  const double dcm2 = a.dcm_dalpha * da2 + a.dcm_dmach * dM2;
  const double dcm3 = a.dcm_dalpha * da3 + a.dcm_dmach * dM3;
  s.f2_2 = k * (dU2 * g2 + U * (dcl2 * u3 + dcd2 * u2 + a.cd));
  s.f2_3 = k * (dU3 * g2 + U * (dcl3 * u3 + dcd3 * u2 + a.cl));
  s.f3_2 = k * (dU2 * g3 + U * (-dcl2 * u2 + dcd2 * u3 - a.cl));
  s.f3_3 = k * (dU3 * g3 + U * (-dcl3 * u2 + dcd3 * u3 + a.cd));
  s.m_2 = k * chord * (2.0 * U * dU2 * a.cm + U2 * dcm2);
  s.m_3 = k * chord * (2.0 * U * dU3 * a.cm + U2 * dcm3);
  return s;
}

}  // namespace colibri
