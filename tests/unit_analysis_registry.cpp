// The analysis registry (analysis/analysis_registry.hpp) and the one sweep
// (analysis/sweep.hpp): every analysis the schema accepts has exactly one row; a row without
// a point analysis is the time march; collective_sweep is the parameter sweep over
// rotor.collective_deg, to the last bit (the same points computed by the same code).
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "analysis/analysis_registry.hpp"
#include "analysis/run_case.hpp"
#include "io/case_reader.hpp"
#include "spec/sweep_parameter.hpp"

using namespace colibri;

TEST(AnalysisRegistry, EveryAnalysisHasOneRowAndUnknownNamesNone) {
  std::set<std::string> names;
  for (const AnalysisRow& row : analyses()) {
    EXPECT_TRUE(names.insert(row.name).second) << row.name << " has two rows";
    EXPECT_EQ(find_analysis(row.name), &row);
    EXPECT_NE(row.admissible, nullptr) << row.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"equilibrium", "eigen", "fan_plot", "collective_sweep",
                                          "parameter_sweep", "march", "periodic", "trim",
                                          "trim_sweep", "floquet", "floquet_sweep",
                                          "floquet_fan_plot"}));
  EXPECT_EQ(find_analysis("floquet_of_nothing"), nullptr);
}

TEST(AnalysisRegistry, OnlyTheTimeMarchHasNoPointAnalysis) {
  for (const AnalysisRow& row : analyses()) {
    EXPECT_EQ(row.point == nullptr, row.history) << row.name;
    EXPECT_EQ(row.output == AnalysisOutput::history, row.history) << row.name;
    if (!row.parameter.empty()) {
      const SweepParameter* p = find_sweep_parameter(row.parameter);
      ASSERT_NE(p, nullptr) << row.name << ": " << row.parameter;
      EXPECT_TRUE(p->operating_point) << row.name;
    }
  }
}

TEST(Sweep, CollectiveSweepIsTheParameterSweepOverTheCollective) {
  const CaseSpec collective = read_case("cases/hover_collective_sweep.yaml");
  CaseSpec parameter = collective;
  parameter.analysis = "parameter_sweep";
  parameter.sweep_parameter = "rotor.collective_deg";
  parameter.sweep_values = collective.sweep_collective;
  const Results a = run_case(collective, nullptr), b = run_case(parameter, nullptr);
  EXPECT_FALSE(a.reports_parameter);
  EXPECT_TRUE(b.reports_parameter);
  EXPECT_EQ(a.parameter, "rotor.collective_deg");
  ASSERT_EQ(a.points.size(), collective.sweep_collective.size());
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    const SweepPoint &p = a.points[i], &q = b.points[i];
    EXPECT_EQ(p.collective, q.collective);
    EXPECT_EQ(p.equilibrium.thrust, q.equilibrium.thrust);
    EXPECT_EQ(p.equilibrium.power, q.equilibrium.power);
    ASSERT_EQ(p.modes.size(), q.modes.size());
    for (size_t k = 0; k < p.modes.size(); ++k) {
      EXPECT_EQ(p.modes[k].real, q.modes[k].real);
      EXPECT_EQ(p.modes[k].imag, q.modes[k].imag);
      EXPECT_EQ(p.modes[k].track, q.modes[k].track);
    }
  }
}

TEST(Sweep, TheTimeMarchIsNotASweep) {
  CaseSpec march = read_case("cases/spin_up_simo_vu_quoc.yaml");
  ASSERT_TRUE(find_analysis(march.analysis)->history);
  EXPECT_THROW(run_case(march, nullptr), std::runtime_error);
}
