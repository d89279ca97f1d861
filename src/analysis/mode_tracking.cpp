#include "analysis/mode_tracking.hpp"

#include <algorithm>
#include <vector>

namespace colibri {

double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  if (a.size() != b.size() || a.size() == 0) return 0.0;
  const double na = a.squaredNorm(), nb = b.squaredNorm();
  if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
  return std::norm(a.dot(b)) / (na * nb);  // dot() conjugates a
}

void assign_tracks(const SweepPoint* previous, SweepPoint& current, int& next_track) {
  std::vector<Mode>& modes = current.modes;
  for (Mode& m : modes) {
    m.track = -1;
    m.mac = 0.0;
  }
  if (previous) {
    struct Pair {
      double mac;
      size_t i, j;
    };
    std::vector<Pair> pairs;
    for (size_t i = 0; i < previous->modes.size(); ++i)
      for (size_t j = 0; j < modes.size(); ++j) {
        // Also against the conjugate: a fixed-frame root crossing zero frequency is kept as
        // its conjugate (upper half plane), whose eigenvector is the conjugate one.
        const Eigen::VectorXcd& a = previous->modes[i].vector;
        const Eigen::VectorXcd& b = modes[j].vector;
        const double mac = std::max(modal_assurance(a, b), modal_assurance(a, b.conjugate()));
        if (mac >= kMinMac) pairs.push_back({mac, i, j});
      }
    // Best pairs first; ties in the order of the modes (deterministic).
    std::stable_sort(pairs.begin(), pairs.end(),
                     [](const Pair& a, const Pair& b) { return a.mac > b.mac; });
    std::vector<bool> used(previous->modes.size(), false);
    for (const Pair& p : pairs) {
      if (used[p.i] || modes[p.j].track >= 0) continue;
      used[p.i] = true;
      modes[p.j].track = previous->modes[p.i].track;
      modes[p.j].mac = p.mac;
    }
  }
  for (Mode& m : modes)
    if (m.track < 0) m.track = next_track++;
}

}  // namespace colibri
