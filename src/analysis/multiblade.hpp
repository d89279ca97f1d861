// Multiblade coordinates (the Coleman transform) of a rotor of N identical blades.
//
// The coordinate q_k of blade k (azimuth psi_k = psi + 2 pi k / N) is written as
//   q_k = q_0 + sum_n (q_nc cos n psi_k + q_ns sin n psi_k) [+ q_d (-1)^k for even N],
// n = 1 .. (N-1)/2 (N odd) or N/2 - 1 (N even): q = T(psi) z, with the fixed-frame
// coordinates (the hub, written in the non-rotating frame) kept as they are. With
// psi = Omega t (constant Omega), q' = T z' + Omega T_psi z and
// q'' = T z'' + 2 Omega T_psi z' + Omega^2 T_psi,psi z, so the linearized equations
// M q'' + G q' + K q = 0 become, premultiplied by T^-1 (the blade equations' collective,
// cyclic and differential parts),
//   M_z = T^-1 M T,  G_z = T^-1 (G T + 2 Omega M T_psi),
//   K_z = T^-1 (K T + Omega G T_psi + Omega^2 M T_psi,psi).
// For identical blades on any hub (N >= 3 on a moving hub) these do not depend on psi: the
// fixed-frame system is time-invariant and its eigenvalues are the rotor's modes seen from
// the fixed frame (regressing and advancing cyclic modes, hub modes). For dissimilar blades
// they do, and an eigen analysis of them would be wrong: `multiblade_modes` checks the
// invariance at a second azimuth and refuses (Floquet analysis is the right tool there).
#pragma once

#include <string>
#include <vector>

#include "analysis/eigen_analysis.hpp"

namespace colibri {

struct MultibladeCoordinates {
  int blades = 0;
  std::vector<int> fixed_dofs;               // model dofs in the fixed frame (hub x, y)
  std::vector<std::vector<int>> blade_dofs;  // [j][k]: dof of coordinate j of blade k
  std::vector<std::string> kinds;            // kind of blade coordinate j ("lag", "flap")
  // Harmonic of each multiblade coordinate of a blade coordinate: 0 collective, n for the
  // cosine and sine pair n, -1 differential; and whether it is the sine member.
  std::vector<int> harmonic;
  std::vector<bool> sine;
  int size() const;  // fixed dofs + all multiblade coordinates
  // Row/column of z: the fixed dofs first, then per blade coordinate j its
  // (collective, 1c, 1s, ..., differential).
  int z_index(int j, int m) const;
  // T(psi) (z -> q, model dof order) and its first two derivatives in psi.
  void transform(double psi, Eigen::MatrixXd& T, Eigen::MatrixXd& T1, Eigen::MatrixXd& T2) const;
  std::string label(int z) const;  // e.g. "hub.x", "lag collective", "lag cyclic 1c"
};

// The multiblade coordinates of a rigid-blade rotor (one hinge coordinate per blade, the hub
// in the fixed frame).
MultibladeCoordinates rigid_rotor_multiblade(const RotorModel& rotor);

// The fixed-frame matrices at azimuth psi from the model matrices linearized there.
LinearizedSystem to_multiblade(const MultibladeCoordinates& mbc, const LinearizedSystem& at_psi,
                               double omega, double psi);

// Linearizes the rotor about `state` (its hub frame motion at rotor speed omega) at two
// azimuths, transforms, checks that the fixed-frame matrices agree (throws
// std::runtime_error naming the difference otherwise) and returns the fixed-frame modes:
// frequencies are those seen from the non-rotating frame; a cyclic mode is labelled
// regressing or advancing from its whirl.
std::vector<Mode> multiblade_modes(const RotorModel& rotor, Assembler& assembler,
                                   const State& state, double omega, const EigenSpec& options);

}  // namespace colibri
