#include "aero/airfoil_table.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <new>

#include "spec/input_error.hpp"

namespace colibri {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
}  // namespace

// One coefficient: a periodic Akima spline in angle of attack (deg) per Mach column,
// linear interpolation between the columns.
struct AirfoilTable::Block {
  std::vector<double> mach;
  std::vector<double> alpha;    // deg, -180 .. 180
  std::vector<double> columns;  // Mach column j at [j * alpha.size(), (j + 1) * alpha.size())
  std::vector<gsl_interp*> splines;

  explicit Block(const C81Block& b) : mach(b.mach), alpha(b.alpha_deg) {
    const size_t na = alpha.size();
    columns.resize(na * mach.size());
    for (size_t i = 0; i < na; ++i)
      for (size_t j = 0; j < mach.size(); ++j) columns[j * na + i] = b.values[i][j];
    for (size_t j = 0; j < mach.size(); ++j) {
      gsl_interp* s = gsl_interp_alloc(gsl_interp_akima_periodic, na);
      if (!s) throw std::bad_alloc();
      splines.push_back(s);
      // The data were validated (strictly increasing angles, at least 5), so this succeeds.
      const int status = gsl_interp_init(s, alpha.data(), column(j), na);
      assert(status == GSL_SUCCESS);
      (void)status;
    }
  }
  ~Block() {
    for (gsl_interp* s : splines) gsl_interp_free(s);
  }
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  const double* column(size_t j) const { return columns.data() + j * alpha.size(); }

  // Value and slope (per deg) of Mach column j at angle a (deg, inside the table).
  void at_column(size_t j, double a, double* f, double* df) const {
    *f = gsl_interp_eval(splines[j], alpha.data(), column(j), a, nullptr);
    *df = gsl_interp_eval_deriv(splines[j], alpha.data(), column(j), a, nullptr);
  }

  // Value and partial derivatives at (a deg, m); returns true if m was outside the Mach
  // range and the end column was used.
  bool at(double a, double m, double* f, double* df_da, double* df_dm) const {
    const size_t nm = mach.size();
    if (nm == 1 || m < mach.front() || m > mach.back()) {
      at_column(m > mach.back() ? nm - 1 : 0, a, f, df_da);
      *df_dm = 0;
      return nm > 1 || m != mach.front();  // one column: in range only at its Mach
    }
    // Interval [mach[j], mach[j + 1]] with mach[j] <= m < mach[j + 1] (the last one closed).
    const size_t above =
        static_cast<size_t>(std::upper_bound(mach.begin(), mach.end(), m) - mach.begin());
    const size_t j = std::min(above, nm - 1) - 1;
    const double h = mach[j + 1] - mach[j];
    const double t = (m - mach[j]) / h;
    double f0, d0, f1, d1;
    at_column(j, a, &f0, &d0);
    at_column(j + 1, a, &f1, &d1);
    *f = (1 - t) * f0 + t * f1;  // exact at both nodes
    *df_da = (1 - t) * d0 + t * d1;
    *df_dm = (f1 - f0) / h;
    return false;
  }
};

AirfoilTable::AirfoilTable(const C81Data& data, std::string source)
    : data_(data), source_(std::move(source)) {
  validate_c81(data_, source_);
  const C81Block* blocks[3] = {&data_.lift, &data_.drag, &data_.moment};
  mach_min_ = -std::numeric_limits<double>::infinity();
  mach_max_ = std::numeric_limits<double>::infinity();
  for (const C81Block* b : blocks) {
    mach_min_ = std::max(mach_min_, b->mach.front());
    mach_max_ = std::min(mach_max_, b->mach.back());
  }
  if (mach_min_ > mach_max_)
    throw InputError(source_, "",
                     "the Mach ranges of the lift, drag and moment blocks do not overlap; "
                     "expected a common range of Mach numbers");
  for (size_t k = 0; k < 3; ++k) blocks_[k] = std::make_unique<Block>(*blocks[k]);
}

AirfoilTable::~AirfoilTable() = default;

AirfoilCoefficients AirfoilTable::evaluate(double alpha, double mach) const {
  AirfoilCoefficients c;
  if (!std::isfinite(alpha) || !std::isfinite(mach)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    c = {nan, nan, nan, nan, nan, nan, nan, nan, nan};
    return c;
  }
  // Exact remainder: a is in [-180, 180] whatever the magnitude of alpha.
  const double a = std::remainder(alpha * kDegPerRad, 360.0);
  bool clamped = blocks_[0]->at(a, mach, &c.cl, &c.dcl_dalpha, &c.dcl_dmach);
  clamped |= blocks_[1]->at(a, mach, &c.cd, &c.dcd_dalpha, &c.dcd_dmach);
  clamped |= blocks_[2]->at(a, mach, &c.cm, &c.dcm_dalpha, &c.dcm_dmach);
  c.dcl_dalpha *= kDegPerRad;
  c.dcd_dalpha *= kDegPerRad;
  c.dcm_dalpha *= kDegPerRad;
  if (clamped) mach_out_of_range_.fetch_add(1, std::memory_order_relaxed);
  return c;
}

std::shared_ptr<const AirfoilTable> load_airfoil(const std::string& path) {
  return std::make_shared<const AirfoilTable>(read_c81(path), path);
}

AirfoilCoefficients blended_coefficients(const AirfoilTable& inboard,
                                         const AirfoilTable* outboard, double blend,
                                         double alpha, double mach) {
  AirfoilCoefficients a = inboard.evaluate(alpha, mach);
  if (outboard == nullptr || blend == 0.0) return a;
  const AirfoilCoefficients b = outboard->evaluate(alpha, mach);
  const double w = blend, v = 1.0 - w;
  a.cl = v * a.cl + w * b.cl;
  a.cd = v * a.cd + w * b.cd;
  a.cm = v * a.cm + w * b.cm;
  a.dcl_dalpha = v * a.dcl_dalpha + w * b.dcl_dalpha;
  a.dcd_dalpha = v * a.dcd_dalpha + w * b.dcd_dalpha;
  a.dcm_dalpha = v * a.dcm_dalpha + w * b.dcm_dalpha;
  a.dcl_dmach = v * a.dcl_dmach + w * b.dcl_dmach;
  a.dcd_dmach = v * a.dcd_dmach + w * b.dcd_dmach;
  a.dcm_dmach = v * a.dcm_dmach + w * b.dcm_dmach;
  return a;
}

}  // namespace colibri
