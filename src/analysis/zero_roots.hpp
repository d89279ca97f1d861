// Rigid-body (zero) roots of a free structure, refined.
//
// A free body's zero roots are defective pairs of M s^2 + K: rounding in the assembled K
// (entries of size |K| that cancel on a rigid motion to eps |K|) splits them into pairs of
// size sqrt(eps |K| / |M|), which for a slender beam with 32 elements is 1e-5 of its first
// elastic frequency. The same roots from the stiffness in factored form, K = P^T Q
// (Element::stiffness_factor: P and Q both map a rigid motion to rounding-level strains,
// and their product cancels nothing), lose only eps: a Rayleigh-Ritz step on the near-zero
// cluster's subspace, refined by two steps of inverse iteration, with K_c = (P U)^T (Q U)
// and M_c = U^T M U.
//
// Applied only where it is exact: every element gives its factor (an unstressed structure
// at rest in a frame at rest), the cluster has no damping, and the factored K_c equals the
// assembled U^T K U to within the latter's rounding. Otherwise the roots are left as found.
#pragma once

#include <vector>

#include "analysis/eigen_analysis.hpp"
#include "model/model.hpp"

namespace colibri {

struct ZeroRootRefinement {
  bool applied = false;
  int cluster = 0;          // roots in the near-zero cluster found by the eigen solver
  int rank = 0;             // refined roots kept, those left in the cluster (6: a free body)
  double mismatch = 0.0;    // max |U^T K U - K_c| / max |K_ii|, the consistency check
};

// pairs: sorted by |s| (eigen_pairs). Replaces the near-zero cluster (|s| below 1e-5 of
// sqrt(max K_ii / max M_ii), the pencil's size) by its refined roots and vectors.
ZeroRootRefinement refine_zero_roots(const Model& model, const State& state,
                                     const LinearizedSystem& system,
                                     std::vector<EigenPair>& pairs);

}  // namespace colibri
