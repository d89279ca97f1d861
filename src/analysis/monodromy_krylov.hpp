// Matrix-free work with the monodromy of a linearized revolution (analysis/
// linearized_revolution.hpp), for models too large to form Phi densely (issues 13, 18):
//  - the shooting's Newton correction: GMRES (PETSc KSP) on S^-1 (Phi - I) S dx = b,
//  - the dominant Floquet multipliers: Krylov-Schur (SLEPc EPS) on S^-1 Phi S,
// both on the orbit's fixed entries (analysis/periodic_orbit.hpp: fixed_entries), S their
// scales. One operator application is one pass through the stored step transitions with
// one vector (no integration). Phi of a damped rotor has a few multipliers near the unit
// circle and the rest near zero (rho_inf^N for the modes the step does not resolve), so
// both methods converge in a few tens of applications.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "analysis/linearized_revolution.hpp"

namespace colibri {

struct KrylovReport {
  bool converged = false;
  int iterations = 0;    // GMRES iterations, or Krylov-Schur restarts
  long applications = 0; // of the monodromy (one vector each)
  std::string message;   // why not
};

// x = (S^-1 (Phi - I) S)^-1 b on the kept entries (b, x of kept.size()), to a relative
// residual `tolerance`.
KrylovReport solve_monodromy_system(const LinearizedRevolution& revolution,
                                    const std::vector<int>& kept, const Eigen::VectorXd& scale,
                                    const Eigen::VectorXd& b, Eigen::VectorXd& x,
                                    double tolerance);

// The `wanted` multipliers of largest modulus and their eigenvectors on the kept entries
// (unscaled: columns of `vectors`, unit norm), to a relative eigenpair residual
// `tolerance`. Every multiplier converged is returned (at least `wanted` on success).
KrylovReport dominant_multipliers(const LinearizedRevolution& revolution,
                                  const std::vector<int>& kept, const Eigen::VectorXd& scale,
                                  int wanted, double tolerance,
                                  std::vector<std::complex<double>>& multipliers,
                                  Eigen::MatrixXcd& vectors);

}  // namespace colibri
