#include "structure/spanwise_sections.hpp"

#include <gsl/gsl_interp.h>

#include <algorithm>

namespace colibri {

namespace {
// Layout of the scalar columns: 36 stiffness, mass, cg_lag, cg_flap, 9 inertia, twist,
// 36 damping.
constexpr int kColumns = 36 + 3 + 9 + 1 + 36;

void pack(const SectionSpec& s, double* v) {
  for (int i = 0; i < 36; ++i) v[i] = s.stiffness(i / 6, i % 6);
  v[36] = s.mass;
  v[37] = s.cg_lag;
  v[38] = s.cg_flap;
  for (int i = 0; i < 9; ++i) v[39 + i] = s.inertia(i / 3, i % 3);
  v[48] = s.twist;
  for (int i = 0; i < 36; ++i) v[49 + i] = s.damping(i / 6, i % 6);
}

SectionSpec unpack(const double* v, double r) {
  SectionSpec s;
  s.r = r;
  for (int i = 0; i < 36; ++i) s.stiffness(i / 6, i % 6) = v[i];
  s.mass = v[36];
  s.cg_lag = v[37];
  s.cg_flap = v[38];
  for (int i = 0; i < 9; ++i) s.inertia(i / 3, i % 3) = v[39 + i];
  s.twist = v[48];
  for (int i = 0; i < 36; ++i) s.damping(i / 6, i % 6) = v[49 + i];
  return s;
}
}  // namespace

SpanwiseSections::SpanwiseSections(const std::vector<SectionSpec>& stations) {
  for (const SectionSpec& s : stations) r_.push_back(s.r);
  columns_.assign(kColumns, std::vector<double>(stations.size()));
  double v[kColumns];
  for (size_t k = 0; k < stations.size(); ++k) {
    pack(stations[k], v);
    for (int c = 0; c < kColumns; ++c) columns_[static_cast<size_t>(c)][k] = v[c];
  }
  if (stations.size() >= 2) {
    for (int c = 0; c < kColumns; ++c) {
      gsl_interp* interp = gsl_interp_alloc(gsl_interp_linear, stations.size());
      gsl_interp_init(interp, r_.data(), columns_[static_cast<size_t>(c)].data(), stations.size());
      interp_.push_back(interp);
    }
  }
}

SpanwiseSections::~SpanwiseSections() {
  for (void* p : interp_) gsl_interp_free(static_cast<gsl_interp*>(p));
}

SectionSpec SpanwiseSections::at(double s) const {
  double v[kColumns];
  if (interp_.empty()) {
    for (int c = 0; c < kColumns; ++c) v[c] = columns_[static_cast<size_t>(c)][0];
    return unpack(v, s);
  }
  const double sc = std::min(std::max(s, r_.front()), r_.back());
  for (int c = 0; c < kColumns; ++c)
    v[c] = gsl_interp_eval(static_cast<gsl_interp*>(interp_[static_cast<size_t>(c)]), r_.data(),
                           columns_[static_cast<size_t>(c)].data(), sc, nullptr);
  return unpack(v, sc);
}

}  // namespace colibri
