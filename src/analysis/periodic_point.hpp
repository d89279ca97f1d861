// Analysis "periodic": the periodic steady state of the rotor at the case's controls and
// flight condition (a point analysis, analysis/point_analysis.hpp): the equilibrium frozen
// at azimuth 0 (or the previous point's orbit) as the first guess, then Newton shooting
// (analysis/periodic_orbit.hpp); the orbit's blade response, loads and harmonics recorded.
#pragma once

#include "analysis/periodic_orbit.hpp"
#include "analysis/point_analysis.hpp"

namespace colibri {

ShootingOptions shooting_options(const PeriodicSpec& spec);

// The orbit's first guess at `op`: the warm start's orbit when it has one (recorded in
// `frozen` as converged), else the equilibrium in the axial part of the flight condition
// continued from the warm start. False (with `message`) when that equilibrium does not
// converge.
bool orbit_guess(const CaseSpec& spec, const RotorModel& rotor, const OperatingPoint& op,
                 const WarmStart& warm, PointWorkspace& workspace, OrbitStart& guess,
                 Equilibrium& frozen, std::string& message);

// The record of a converged orbit: controls, flight condition, means, harmonics and the
// blade response against azimuth.
OrbitRecord orbit_record(const RotorModel& rotor, const OperatingPoint& op,
                         const PeriodicOrbit& orbit);

PointOutcome periodic_point(const CaseSpec& spec, const RotorModel& rotor,
                            const OperatingPoint& op, const WarmStart& warm,
                            PointWorkspace& workspace);

}  // namespace colibri
