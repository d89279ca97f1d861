// The trim's Jacobian from the sensitivity of its periodic orbit to the unknowns (issue 13;
// docs/formulation.md, "The trim Jacobian from the orbit's sensitivity").
//
// The orbit's start y_0(u) is the fixed point of the revolution's map, y_0 = F(y_0, u), so
//   (Phi - I) dy_0/du = -dF/du,
// Phi the monodromy and dF/du the revolution's response to the unknowns from a fixed start,
// both from one linearized revolution (each step's transition with its parameter columns,
// GeneralizedAlpha::set_input_perturbations). Along the orbit the states then move by
//   X_k = dy_k/du,  X_0 = dy_0/du,  X_{k+1} = Phi_k X_k + G_k   (G_k the step's columns),
// and the target errors e, a function of the orbit's states and the unknowns (the orbit
// record's means and harmonics), change by their derivative along that motion: central
// differences of the record of the moved trajectory at u +- delta e_j, with no integration.
// Cost: one revolution with the transitions, m solves with Phi - I (dense LU, or GMRES on the
// stored transitions), one propagation of m columns and 2 m records; finite differences of
// the whole trim cost m converged orbits instead. dy_0/du is returned too: the next
// iterate's shooting starts from y_0 + dy_0/du du, an error of O(du^2).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

#include "analysis/periodic_orbit.hpp"

namespace colibri {

// The operating point of the unknowns u, and the target errors of an orbit at it.
using TrimPointOf = std::function<OperatingPoint(const Eigen::VectorXd& u)>;
using TrimErrorsOf =
    std::function<Eigen::VectorXd(const OperatingPoint& op, const PeriodicOrbit& orbit)>;

struct OrbitSensitivity {
  bool ok = false;
  std::string message;          // why not
  Eigen::MatrixXd jacobian;     // de/du (targets x unknowns)
  Eigen::MatrixXd start;        // dy_0/du (4 dof_count() x unknowns)
  int krylov_iterations = 0;    // GMRES, all columns
};

// At the converged `orbit` of the unknowns `u`; `delta` the step of the records' central
// differences. The linearized revolution (and, dense, the factors of Phi - I) are left in
// `workspace`, so that the next shooting starts with the transitions of this orbit.
OrbitSensitivity orbit_sensitivity(const RotorModel& rotor, const Eigen::VectorXd& u,
                                   const TrimPointOf& point, const TrimErrorsOf& errors,
                                   const PeriodicOrbit& orbit, const ShootingOptions& options,
                                   double delta, ShootingWorkspace& workspace);

}  // namespace colibri
