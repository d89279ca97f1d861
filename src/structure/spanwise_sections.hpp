// Section properties along the span, interpolated linearly between stations (GSL).
// A single station means a uniform blade.
#pragma once

#include <vector>

#include "spec/case_spec.hpp"

namespace colibri {

class SpanwiseSections {
 public:
  explicit SpanwiseSections(const std::vector<SectionSpec>& stations);
  ~SpanwiseSections();
  SpanwiseSections(const SpanwiseSections&) = delete;
  SpanwiseSections& operator=(const SpanwiseSections&) = delete;

  // Properties at span station s [m] (clamped to the table's ends, which span the blade).
  SectionSpec at(double s) const;

 private:
  std::vector<double> r_;
  std::vector<std::vector<double>> columns_;  // one per scalar property
  std::vector<void*> interp_;                 // gsl_interp*, one per column
};

}  // namespace colibri
