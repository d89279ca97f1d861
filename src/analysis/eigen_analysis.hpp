// Linearization about an equilibrium into M, G (gyroscopic + damping), K, and the modes of
//   M s^2 + G s + K = 0
// from SLEPc on the first-order pencil A z = s B z, z = (q, s q / w_ref),
//   A = [0, w_ref I; -K / w_ref, -G],  B = [I, 0; 0, M]
// (w_ref balances the blocks), with shift-invert about a real shift and UMFPACK for the LU
// (PETSc's own LU does not pivot: deps.md, pitfall 6).
#pragma once

#include <complex>
#include <vector>

#include "analysis/results.hpp"
#include "model/assembly.hpp"
#include "rotor/rotor_model.hpp"
#include "spec/case_spec.hpp"

namespace colibri {

struct LinearizedSystem {
  SparseMatrix M, G, K;
  // The spurious (discretization) part of K: the non-symmetric part of the stiffness of the
  // elements that approximate a potential, less the rotations' connection term
  // (analysis/spurious_damping.hpp); no entries when there are none (or not assembled).
  SparseMatrix K_spurious;
};

// K, G, M at `state`, and K_spurious.
LinearizedSystem linearize(Assembler& assembler, const State& state);

// A root s of M s^2 + G s + K = 0 and its eigenvector q (displacement part).
struct EigenPair {
  std::complex<double> s;
  Eigen::VectorXcd q;
  // The share of Re s that K_spurious makes (analysis/spurious_damping.hpp) [1/s].
  double spurious_real = 0.0;
};

// The roots nearest the target, upper half plane only (one per conjugate pair), sorted by
// |s|, at most options.modes of them. Throws std::runtime_error with SLEPc's reason when the
// eigen solver fails.
std::vector<EigenPair> eigen_pairs(const LinearizedSystem& system, const EigenSpec& options);

// A mode's root, frequency, damping ratio and unit eigenvector from an eigenpair (its
// label and shares are the classifier's).
Mode mode_of(const EigenPair& pair);

// The same, as modes of the rotor classified by their content (flap, lag, torsion, axial,
// inflow, hub).
std::vector<Mode> eigen_modes(const RotorModel& rotor, const State& state,
                              const LinearizedSystem& system, const EigenSpec& options);

}  // namespace colibri
