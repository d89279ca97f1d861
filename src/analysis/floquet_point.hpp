// Analysis "floquet": the stability of the periodic orbit (issue 18). The orbit by shooting
// (analysis/periodic_orbit.hpp), then the monodromy Phi of the integrator's own map over one
// revolution at the converged orbit (the stored step transitions, analysis/
// linearized_revolution.hpp), its eigenvalues z (Floquet multipliers) and the
// characteristic exponents eta = ln(z) / T: all of them from the dense Phi (the scaled
// S^-1 Phi S on the fixed entries), or the largest by Krylov-Schur on the stored transitions
// (floquet.method; analysis/monodromy_krylov.hpp).
//
// - Parasitic multipliers: the generalized-alpha scheme adds two algorithmic roots per
//   degree of freedom whose multipliers over a revolution are below rho^N (about 1e-8 at
//   rho_inf 0.9 and 180 steps) and the rates of algebraic states add none (they are not
//   among the fixed entries); multipliers with |z| < 1e-6 are dropped (a physical mode
//   that small decays by e^-14 per revolution).
// - Frequency: ln(z) gives Im(eta) modulo Omega. The periodic part of the Floquet solution,
//   p(t) = e^(-eta t) Phi(t) v (v the eigenvector), is propagated over the revolution, and
//   the harmonic k with the largest amplitude of p in the positions (hub-frame
//   coordinates, each relative to its scale) is taken: frequency Im(eta) + k Omega, the
//   pair's member with frequency >= 0 reported. For a time-invariant system this is
//   exactly the eigenvalue (hover: the eigen analysis, tested).
// - Unresolved modes: a resolved frequency w with w h > 2 pi / 8 (fewer than 8 steps per
//   period) is set apart and counted (FloquetRecord), not reported: the scheme damps such
//   modes numerically (the elastic blades' high modes), so their multipliers are not the
//   physics.
// The floquet.modes least-damped resolved multipliers become Modes (real = Re(eta), imag =
// the resolved frequency [rad/s], damping ratio from them, label "floquet"), so the
// summaries, the stability verdict and mode tracking are the eigen analysis'.
#pragma once

#include "analysis/point_analysis.hpp"

namespace colibri {

PointOutcome floquet_point(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                           const WarmStart& warm, PointWorkspace& workspace);

}  // namespace colibri
