#include "analysis/run_case.hpp"

#include <stdexcept>

#include "analysis/analysis_registry.hpp"

namespace colibri {

Results run_case(const CaseSpec& spec, const PointObserver& observer) {
  const AnalysisRow& analysis = case_analysis(spec);
  if (!analysis.point)
    throw std::runtime_error("analysis " + spec.analysis +
                             " has no point analysis to sweep (a time march: run_march)");
  return run_sweep(spec, analysis, observer);
}

}  // namespace colibri
