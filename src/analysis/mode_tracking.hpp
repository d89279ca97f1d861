// Modes followed from one sweep point to the next by the modal assurance criterion
//   MAC(a, b) = |a^H b|^2 / (|a|^2 |b|^2)
// of their eigenvectors (Mode::vector): each mode of a point takes the track number of the
// mode of the previous point it resembles most, pairs taken in order of decreasing MAC
// while MAC >= kMinMac; a mode matched by none starts a new track. Tracks keep a mode's
// identity through crossings and veerings of the frequencies (Coleman and fan plots).
#pragma once

#include "analysis/results.hpp"

namespace colibri {

constexpr double kMinMac = 0.3;

double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// Sets track and mac of every mode of `current` (previous == nullptr: the first point,
// tracks 0, 1, ... by frequency). next_track: the first unused track number, advanced.
void assign_tracks(const SweepPoint* previous, SweepPoint& current, int& next_track);

}  // namespace colibri
