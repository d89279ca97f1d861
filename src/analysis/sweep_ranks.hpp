// Sweep points spread over MPI ranks (PETSc's MPI, PETSC_COMM_WORLD): each rank takes a
// contiguous block of the points, the results are gathered on every rank in sweep order.
// A process not launched by mpirun runs everything on rank 0 of 1, without MPI.
#pragma once

#include <string>
#include <vector>

#include "analysis/results.hpp"

namespace colibri {

struct Ranks {
  int rank = 0;
  int size = 1;
  // PETSC_COMM_WORLD under mpirun (started here if not yet: analysis/solver_runtime.hpp),
  // else {0, 1}.
  static Ranks world();
  // The block [begin, end) of `count` points that this rank computes (the first
  // count % size ranks take one more).
  void block(int count, int& begin, int& end) const;
};

// What one rank computed of a sweep: its points in order and, if it stopped early, the
// global index of the point that failed and why.
struct RankSweep {
  std::vector<SweepPoint> points;
  std::vector<int> indices;  // each point's global index in the sweep
  int failed_point = -1;
  std::string error;
};

// Every rank's points, gathered on every rank in sweep order (ranks in order), and the
// first failure over all ranks (the lowest failed point; -1 when none).
RankSweep gather_sweep(const Ranks& ranks, const RankSweep& mine);

// Every rank's boundaries, gathered on every rank in sweep order; `error` in: this
// rank's failure ("" for none), out: the first rank's failure.
std::vector<StabilityBoundary> gather_boundaries(const Ranks& ranks,
                                                 const std::vector<StabilityBoundary>& mine,
                                                 std::string& error);

// Byte encodings of the results (exposed for the tests): exact round trips.
std::string pack_point(const SweepPoint& point);
SweepPoint unpack_point(const std::string& bytes, size_t& offset);

}  // namespace colibri
