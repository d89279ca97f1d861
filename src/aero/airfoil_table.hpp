// Section aerodynamic coefficients from an airfoil table (C81 data, aero/c81.hpp), for the
// quasi-steady strip theory: lift, drag and quarter-chord moment against angle of attack
// and Mach number, with their exact partial derivatives for the Jacobian.
//
// Interpolation policy (also in airfoils/README.md):
//  - Angle of attack: on each Mach column of each block, a periodic Akima spline
//    (GSL gsl_interp_akima_periodic; Akima 1970, J. ACM 17(4) 589-602). It is C1 (value
//    and slope continuous), local, and rings far less than a cubic spline at stall, where
//    tables change abruptly. The table must run from exactly -180 to +180 deg with equal
//    values at both ends, so the periodic spline is C1 across +-180 deg as well and
//    reverse flow is continuous. An angle is wrapped into [-180, 180] deg first (any real
//    input is accepted).
//  - Mach number: linear between the two neighbouring Mach columns (C0 in Mach). At an
//    interior Mach node the Mach derivative is that of the interval above it; at the last
//    node, that of the last interval.
//  - Mach below the first or above the last column of a block: the end column is used
//    (the Mach derivative is then 0), and the call is counted in mach_out_of_range(), so a
//    caller can report or act on it (never a silent clamp). If the blocks have different
//    Mach ranges, mach_min()/mach_max() are the range inside all of them.
//  - The derivatives returned are the exact derivatives of this interpolant (per radian
//    in angle of attack), checked against finite differences in tests/unit_airfoil.cpp.
//  - A non-finite alpha or mach gives NaN coefficients (a diverging Newton iterate; the
//    solver's own checks then reject the step).
// Signs: lift normal to the relative wind, drag along it, moment about the quarter chord,
// nose up positive (the C81 convention).
//
// evaluate() allocates nothing and writes nothing but one atomic counter: GSL is called
// without an accelerator (nullptr), so one table may be shared between threads.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>

#include "aero/c81.hpp"

namespace colibri {

struct AirfoilCoefficients {
  double cl = 0, cd = 0, cm = 0;  // lift, drag, quarter-chord moment (nose up +)
  double dcl_dalpha = 0, dcd_dalpha = 0, dcm_dalpha = 0;  // per rad
  double dcl_dmach = 0, dcd_dmach = 0, dcm_dmach = 0;
};

class AirfoilTable;

// The coefficients of a section between two tables: (1 - blend) inboard + blend outboard,
// derivatives included (outboard null or blend 0: the inboard table's).
AirfoilCoefficients blended_coefficients(const AirfoilTable& inboard,
                                         const AirfoilTable* outboard, double blend,
                                         double alpha, double mach);

class AirfoilTable {
 public:
  // Validates `data` (validate_c81; throws InputError naming `source`) and builds the
  // interpolants once. `source` is the file the data came from.
  AirfoilTable(const C81Data& data, std::string source);
  ~AirfoilTable();
  AirfoilTable(const AirfoilTable&) = delete;
  AirfoilTable& operator=(const AirfoilTable&) = delete;

  // alpha in rad, any real value (wrapped into [-pi, pi]); mach >= 0. Never allocates.
  AirfoilCoefficients evaluate(double alpha, double mach) const;

  const std::string& name() const { return data_.title; }
  const std::string& source() const { return source_; }
  const C81Data& data() const { return data_; }
  // How many evaluate() calls had a Mach number outside [mach_min(), mach_max()].
  long mach_out_of_range() const { return mach_out_of_range_.load(std::memory_order_relaxed); }
  double mach_min() const { return mach_min_; }
  double mach_max() const { return mach_max_; }

 private:
  struct Block;  // one coefficient: its Mach and angle nodes and one spline per Mach column

  C81Data data_;
  std::string source_;
  std::array<std::unique_ptr<Block>, 3> blocks_;  // lift, drag, moment
  double mach_min_ = 0, mach_max_ = 0;
  mutable std::atomic<long> mach_out_of_range_{0};
};

// read_c81(path), then the table (errors name the file and line).
std::shared_ptr<const AirfoilTable> load_airfoil(const std::string& path);

}  // namespace colibri
