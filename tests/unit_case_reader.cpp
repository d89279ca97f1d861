// Unit tests of the case reader (io/case_reader) and of the section stiffness law
// (structure/section_law): good cases parse to the right numbers, and every bad case in
// tests/data/bad gives an InputError naming the file, the line and the key path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/case_reader.hpp"
#include "structure/section_law.hpp"
#include "test_files.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

const fs::path kData = fs::path(COLIBRI_SOURCE_DIR) / "tests" / "data";

using test::slurp;

// Writes `text` to `name` in a directory of its own for the running test.
std::string write_file(const std::string& name, const std::string& text) {
  return test::write_test_file("colibri_unit_case_reader", name, text);
}

struct Failure {
  bool thrown = false;
  std::string where;
  std::string key;
  std::string what;
};

Failure failure_of(const std::string& path) {
  try {
    read_case(path);
  } catch (const InputError& e) {
    return {true, e.where(), e.key(), e.what()};
  }
  return {};
}

Failure bad(const std::string& name) { return failure_of((kData / "bad" / name).string()); }

// The relative max-norm difference of two matrices.
double difference(const Mat6& a, const Mat6& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// ---- section law -------------------------------------------------------------------------

TEST(SectionLaw, EngineeringPropertiesWithOffsetsGiveTheHandComputedMatrix) {
  const double EA = 2.0e9, GA_lag = 5.0e8, GA_flap = 4.0e8, GJ = 3.0e6, EI_flap = 7.0e6,
               EI_lag = 9.0e7;
  const double e_lag = 0.05, e_flap = -0.02, s_lag = 0.03, s_flap = 0.01;
  // From 2U = EA (nu1 + e_flap k2 - e_lag k3)^2 + EI_flap k2^2 + EI_lag k3^2
  //         + GA_lag (nu2 - s_flap k1)^2 + GA_flap (nu3 + s_lag k1)^2 + GJ k1^2, by hand:
  Mat6 expected = Mat6::Zero();
  expected(0, 0) = 2.0e9;                    // EA
  expected(0, 4) = expected(4, 0) = -4.0e7;  // EA e_flap
  expected(0, 5) = expected(5, 0) = -1.0e8;  // -EA e_lag
  expected(1, 1) = 5.0e8;                    // GA_lag
  expected(1, 3) = expected(3, 1) = -5.0e6;  // -GA_lag s_flap
  expected(2, 2) = 4.0e8;                    // GA_flap
  expected(2, 3) = expected(3, 2) = 1.2e7;   // GA_flap s_lag
  expected(3, 3) = 3.41e6;                   // GJ + GA_lag s_flap^2 + GA_flap s_lag^2
  expected(4, 4) = 7.8e6;                    // EI_flap + EA e_flap^2
  expected(4, 5) = expected(5, 4) = 2.0e6;   // -EA e_flap e_lag
  expected(5, 5) = 9.5e7;                    // EI_lag + EA e_lag^2
  const Mat6 d = stiffness_from_engineering(EA, GA_lag, GA_flap, GJ, EI_flap, EI_lag, e_lag, e_flap,
                                            s_lag, s_flap);
  EXPECT_LT(difference(d, expected), 1e-15) << d;
  // Exact zeros stay zero (no spurious coupling of lag shear with flap shear, etc.).
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (expected(i, j) == 0.0) {
        EXPECT_EQ(d(i, j), 0.0) << "(" << i << "," << j << ")";
      }
    }
  }
  EXPECT_NO_THROW(check_section_stiffness(d, "f.yaml:3", "s"));
}

TEST(SectionLaw, NoOffsetsGiveTheDiagonal) {
  const Mat6 d = stiffness_from_engineering(1, 2, 3, 4, 5, 6, 0, 0, 0, 0);
  Vec6 diagonal;
  diagonal << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(d, Mat6(diagonal.asDiagonal()));
}

TEST(SectionLaw, CheckRejectsAsymmetricAndIndefiniteMatrices) {
  Mat6 d = stiffness_from_engineering(1e9, 3e8, 3e8, 2e5, 1e5, 2e6, 0, 0, 0, 0);
  d(4, 5) = 1e3;  // D(5,6) != D(6,5)
  try {
    check_section_stiffness(d, "case.yaml:12", "rotor.blade.sections[0].stiffness_matrix");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "case.yaml:12");
    EXPECT_EQ(e.key(), "rotor.blade.sections[0].stiffness_matrix");
    EXPECT_NE(std::string(e.what()).find("not symmetric"), std::string::npos) << e.what();
  }
  // Symmetric within the 1e-12 relative tolerance is accepted.
  d(4, 5) = 0.5e-12 * 1e9;
  EXPECT_NO_THROW(check_section_stiffness(d, "case.yaml:12", "k"));
  d(4, 5) = d(5, 4) = 1e6;  // EI_flap EI_lag - 1e12 < 0
  try {
    check_section_stiffness(d, "case.yaml:12", "k");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_section_stiffness(Mat6::Zero(), "c:1", "k"), InputError);
  d = Mat6::Identity();
  d(2, 2) = std::nan("");
  EXPECT_THROW(check_section_stiffness(d, "c:1", "k"), InputError);
}

// ---- good cases ----------------------------------------------------------------------------

TEST(CaseReader, InlineCaseParsesToTheRightNumbers) {
  const std::string path = (kData / "good" / "uniform_eigen.yaml").string();
  const CaseSpec c = read_case(path);
  EXPECT_EQ(c.path, path);
  EXPECT_EQ(c.text, slurp(path));
  EXPECT_EQ(c.title, "Uniform blade with offsets");
  EXPECT_EQ(c.analysis, "eigen");
  EXPECT_EQ(c.omega, 27.0);
  EXPECT_TRUE(c.sweep_omega.empty());
  EXPECT_EQ(c.rotor.blades, 3);
  EXPECT_EQ(c.rotor.hub_radius, 0.5);
  EXPECT_NEAR(c.rotor.precone, 2.5 * kPi / 180.0, 1e-16);
  const BladeSpec& b = c.rotor.blade;
  EXPECT_EQ(b.length, 8.0);
  EXPECT_EQ(b.elements, 12);
  EXPECT_EQ(b.root, "clamped");
  EXPECT_EQ(b.curvature_flap, 0.01);
  EXPECT_EQ(b.curvature_lag, -0.02);
  ASSERT_EQ(b.sections.size(), 1u);
  const SectionSpec& s = b.sections[0];
  EXPECT_EQ(s.r, 0.0);
  EXPECT_EQ(s.line, 17);
  const Mat6 expected =
      stiffness_from_engineering(2.0e9, 5.0e8, 4.0e8, 3.0e6, 7.0e6, 9.0e7, 0.05, -0.02, 0.03, 0.01);
  EXPECT_EQ(s.stiffness, expected);
  EXPECT_EQ(s.mass, 12.5);
  EXPECT_EQ(s.cg_lag, 0.04);
  EXPECT_EQ(s.cg_flap, -0.01);
  EXPECT_EQ(s.inertia, Mat3(Vec3(0.35, 0.02, 0.3).asDiagonal()));
  EXPECT_NEAR(s.twist, -10.0 * kPi / 180.0, 1e-16);
  ASSERT_EQ(c.loads.size(), 2u);
  EXPECT_EQ(c.loads[0].r, 8.0);
  EXPECT_EQ(c.loads[0].force, Vec3(0.0, 0.0, 150.0));
  EXPECT_EQ(c.loads[0].moment, Vec3::Zero());
  EXPECT_EQ(c.loads[1].r, 4.0);
  EXPECT_EQ(c.loads[1].force, Vec3::Zero());
  EXPECT_EQ(c.loads[1].moment, Vec3(0.0, -20.0, 0.0));
  EXPECT_EQ(c.equilibrium.steps, 2);
  EXPECT_EQ(c.equilibrium.max_steps, 32);
  EXPECT_EQ(c.equilibrium.tolerance, 1.0e-9);
  EXPECT_EQ(c.equilibrium.max_iterations, 20);
  EXPECT_EQ(c.eigen.modes, 6);
  EXPECT_EQ(c.eigen.target, 10.0);
  EXPECT_EQ(c.output, "out/uniform_eigen.h5");
}

TEST(CaseReader, MinimalCaseTakesTheDefaults) {
  const CaseSpec c = read_case((kData / "good" / "equilibrium_tip_load.yaml").string());
  const CaseSpec defaults;
  EXPECT_EQ(c.analysis, "equilibrium");
  EXPECT_EQ(c.title, "");
  EXPECT_EQ(c.omega, 0.0);
  EXPECT_EQ(c.rotor.blades, 1);
  EXPECT_EQ(c.rotor.hub_radius, 0.0);
  EXPECT_EQ(c.rotor.precone, 0.0);
  EXPECT_EQ(c.rotor.blade.root, "clamped");
  EXPECT_EQ(c.rotor.blade.curvature_flap, 0.0);
  EXPECT_EQ(c.rotor.blade.curvature_lag, 0.0);
  const SectionSpec& s = c.rotor.blade.sections.at(0);
  EXPECT_EQ(s.cg_lag, 0.0);
  EXPECT_EQ(s.cg_flap, 0.0);
  EXPECT_EQ(s.inertia, Mat3(Vec3(1.0e-3, 0.0, 0.0).asDiagonal()));
  EXPECT_EQ(s.twist, 0.0);
  EXPECT_EQ(c.equilibrium.steps, defaults.equilibrium.steps);
  EXPECT_EQ(c.equilibrium.max_steps, defaults.equilibrium.max_steps);
  EXPECT_EQ(c.equilibrium.tolerance, defaults.equilibrium.tolerance);
  EXPECT_EQ(c.equilibrium.max_iterations, defaults.equilibrium.max_iterations);
  EXPECT_EQ(c.eigen.modes, defaults.eigen.modes);
  EXPECT_EQ(c.eigen.target, defaults.eigen.target);
  EXPECT_EQ(c.output, "");
}

TEST(CaseReader, StructuralDampingAndSectionDampingMatrix) {
  // Absent: zero. Given: the ratio, the frequency [rad/s] and the matrix as written.
  const CaseSpec plain = read_case((kData / "good" / "equilibrium_tip_load.yaml").string());
  EXPECT_EQ(plain.rotor.blade.damping_ratio, 0.0);
  EXPECT_EQ(plain.rotor.blade.sections.at(0).damping, Mat6::Zero());
  const std::string text =
      "analysis: eigen\nomega: 10.0\nrotor:\n  blade:\n    length: 10.0\n    elements: 4\n"
      "    structural_damping: {ratio: 0.02, frequency: 25.0}\n"
      "    sections:\n      - {EA: 1.0e9, GA_lag: 3.0e8, GA_flap: 3.0e8, GJ: 2.0e5,\n"
      "         EI_flap: 1.0e5, EI_lag: 2.0e6, mass: 10.0, inertia_polar: 0.2,\n"
      "         damping_matrix: [[1, 0, 0, 0, 0, 0], [0, 2, 0, 0, 0, 0], [0, 0, 3, 0, 0, 0],\n"
      "           [0, 0, 0, 4, 0.5, 0], [0, 0, 0, 0.5, 5, 0], [0, 0, 0, 0, 0, 0]]}\n";
  const CaseSpec c = read_case(write_file("damped.yaml", text));
  EXPECT_EQ(c.rotor.blade.damping_ratio, 0.02);
  EXPECT_EQ(c.rotor.blade.damping_frequency, 25.0);
  Mat6 expected = Mat6::Zero();
  expected.diagonal() << 1, 2, 3, 4, 5, 0;
  expected(3, 4) = expected(4, 3) = 0.5;
  EXPECT_EQ(c.rotor.blade.sections.at(0).damping, expected);
}

TEST(CaseReader, BladeFileAndOmegaRange) {
  const CaseSpec c = read_case((kData / "good" / "fan_plot_blade_file.yaml").string());
  EXPECT_EQ(c.analysis, "fan_plot");
  ASSERT_EQ(c.sweep_omega.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(c.sweep_omega[i], 1.5 * i, 1e-14) << i;
  EXPECT_EQ(c.sweep_omega.front(), 0.0);
  EXPECT_EQ(c.sweep_omega.back(), 12.0);
  const BladeSpec& b = c.rotor.blade;
  EXPECT_EQ(b.length, 10.0);
  EXPECT_EQ(b.elements, 20);
  EXPECT_EQ(b.root, "free");
  ASSERT_EQ(b.sections.size(), 3u);
  EXPECT_EQ(b.sections[0].r, 0.0);
  EXPECT_EQ(b.sections[1].r, 4.0);
  EXPECT_EQ(b.sections[2].r, 10.0);
  EXPECT_EQ(b.sections[1].line, 17);  // line in the blade file
  Mat6 matrix = stiffness_from_engineering(8.0e8, 2.5e8, 2.5e8, 1.5e5, 8.0e4, 1.5e6, 0, 0, 0, 0);
  matrix(0, 4) = matrix(4, 0) = 1.0e6;
  EXPECT_EQ(b.sections[1].stiffness, matrix);
  EXPECT_EQ(b.sections[1].inertia, Mat3(Vec3(0.15, 0.0, 0.0).asDiagonal()));
  EXPECT_EQ(b.sections[2].mass, 5.0);
  EXPECT_EQ(b.sections[2].inertia, Mat3(Vec3(0.005 + 0.1, 0.005, 0.1).asDiagonal()));
  EXPECT_NEAR(b.sections[2].twist, -8.0 * kPi / 180.0, 1e-16);
}

TEST(CaseReader, ExplicitSweepListAndStationsWithinTolerance) {
  const std::string section =
      "        EA: 1.0e9\n        GA_lag: 3.0e8\n        GA_flap: 3.0e8\n        GJ: 2.0e5\n"
      "        EI_flap: 1.0e5\n        EI_lag: 2.0e6\n        mass: 10.0\n"
      "        inertia_polar: 0.2\n";
  const std::string text =
      "analysis: fan_plot\nsweep:\n  omega: [3.0, 1.0, 2.5]\nrotor:\n  blade:\n"
      "    length: 10.0\n    elements: 5\n    sections:\n"
      "      - r: 5.0e-9\n" +
      section + "      - r: 10.000000005\n" + section;
  const CaseSpec c = read_case(write_file("sweep.yaml", text));
  EXPECT_EQ(c.sweep_omega, std::vector<double>({3.0, 1.0, 2.5}));
  ASSERT_EQ(c.rotor.blade.sections.size(), 2u);
  EXPECT_EQ(c.rotor.blade.sections[0].r, 0.0);   // snapped to the root
  EXPECT_EQ(c.rotor.blade.sections[1].r, 10.0);  // snapped to the tip
}

TEST(CaseReader, TemplateIsAValidCaseNamingEveryKey) {
  const std::string text = case_template();
  const CaseSpec c = read_case(write_file("template.yaml", text));
  EXPECT_EQ(c.analysis, "fan_plot");
  EXPECT_EQ(c.sweep_omega.size(), 13u);
  EXPECT_EQ(c.rotor.blade.sections.size(), 2u);
  for (const char* key : {"title:",
                          "analysis:",
                          "omega:",
                          "sweep:",
                          "omega_range:",
                          "from:",
                          "to:",
                          "points:",
                          "rotor:",
                          "blades:",
                          "hub_radius:",
                          "precone_deg:",
                          "blade:",
                          "length:",
                          "elements:",
                          "root:",
                          "curvature_flap:",
                          "curvature_lag:",
                          "sections:",
                          "r:",
                          "EA:",
                          "GA_lag:",
                          "GA_flap:",
                          "GJ:",
                          "EI_flap:",
                          "EI_lag:",
                          "elastic_axis:",
                          "shear_centre:",
                          "stiffness_matrix:",
                          "mass:",
                          "cg:",
                          "inertia_flap:",
                          "inertia_lag:",
                          "inertia_polar:",
                          "twist_deg:",
                          "loads:",
                          "force:",
                          "moment:",
                          "equilibrium:",
                          "steps:",
                          "max_steps:",
                          "tolerance:",
                          "max_iterations:",
                          "eigen:",
                          "modes:",
                          "target:",
                          "output:",
                          "file:"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

// ---- bad cases -----------------------------------------------------------------------------

// The expectations written in the header of a bad case: "# expect-line: N",
// "# expect-key: dotted.path", and "# expect-file: name" when the error is in another file.
struct Expectation {
  std::string file;
  std::string line;
  std::string key;
};

Expectation expectation_of(const fs::path& file) {
  Expectation e{file.filename().string(), "", ""};
  std::ifstream in(file);
  std::string text;
  while (std::getline(in, text)) {
    const auto value = [&](const std::string& tag) { return text.substr(tag.size()); };
    if (text.rfind("# expect-file: ", 0) == 0) e.file = value("# expect-file: ");
    if (text.rfind("# expect-line: ", 0) == 0) e.line = value("# expect-line: ");
    if (text.rfind("# expect-key: ", 0) == 0) e.key = value("# expect-key: ");
  }
  return e;
}

TEST(CaseReader, EveryBadCaseNamesFileLineAndKey) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(kData / "bad")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 50u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Expectation expected = expectation_of(file);
    ASSERT_FALSE(expected.line.empty()) << "no '# expect-line:' header";
    const Failure f = failure_of(file.string());
    ASSERT_TRUE(f.thrown) << "no InputError";
    const std::string where = expected.file + ":" + expected.line;
    EXPECT_EQ(f.where.substr(f.where.size() - std::min(f.where.size(), where.size())), where)
        << f.what;
    EXPECT_EQ(f.key, expected.key) << f.what;
    EXPECT_NE(f.what.find(where + ": "), std::string::npos) << f.what;
    if (!expected.key.empty()) {
      EXPECT_NE(f.what.find("'" + expected.key + "': "), std::string::npos) << f.what;
    }
  }
}

// The message says what was found and what is accepted, with the unit.
TEST(CaseReader, MessagesStateTheValueFoundAndTheAcceptedValues) {
  const auto contains = [](const std::string& name, const std::vector<std::string>& parts) {
    const Failure f = bad(name);
    ASSERT_TRUE(f.thrown) << name;
    for (const std::string& part : parts) {
      EXPECT_NE(f.what.find(part), std::string::npos) << name << ": '" << part << "' not in\n"
                                                      << f.what;
    }
  };
  contains("unknown_key.yaml", {"unknown key",
                                "accepted keys here: r, EA, GA_lag, GA_flap, GJ, "
                                "EI_flap, EI_lag, elastic_axis, shear_centre, stiffness_matrix, "
                                "mass, cg, inertia_flap, inertia_lag, inertia_polar, twist_deg",
                                "'EI_flap'"});
  contains("unknown_top_key.yaml", {"did you mean 'omega'?"});
  contains("string_for_number.yaml", {"found 'stiff'; expected a finite number > 0 [N]"});
  contains("quoted_number.yaml", {"found the quoted text \"10.0\"", "> 0 [m]"});
  contains("map_for_list.yaml", {"found a map; expected a list"});
  contains("list_for_map.yaml",
           {"found a list of 2 entries; expected a map with keys: blades, hub_radius"});
  contains("missing_mass.yaml", {"missing required key; expected a finite number > 0 [kg/m]"});
  contains("negative_stiffness.yaml", {"found '-2.0e6'; expected a finite number > 0 [N m^2]"});
  contains("zero_length.yaml", {"found '0'; expected a finite number > 0 [m]"});
  contains("elements_zero.yaml", {"found '0'; expected an integer in [1, 10000]"});
  contains("elements_too_many.yaml", {"found '10001'; expected an integer in [1, 10000]"});
  contains("elements_not_integer.yaml", {"found '8.5'; expected an integer"});
  contains("nan_load.yaml", {"found '.nan'; expected a finite number [N]"});
  contains("inf_stiffness.yaml", {"found '.inf'; expected a finite number > 0 [N m^2]"});
  contains("matrix_not_symmetric.yaml", {"not symmetric", "D(5,6) = 1000"});
  contains("matrix_not_positive_definite.yaml", {"not positive definite"});
  contains("matrix_and_engineering.yaml", {"not both"});
  contains("damping_matrix_not_symmetric.yaml", {"damping is not symmetric", "D_v(5,6) = 5"});
  contains("damping_matrix_not_positive_semidefinite.yaml",
           {"not positive semi-definite", "smallest eigenvalue is -100"});
  contains("structural_damping_negative_ratio.yaml", {"found '-0.01'; expected a finite number "
                                                      ">= 0"});
  contains("structural_damping_zero_frequency.yaml", {"found '0.0'; expected a finite number "
                                                      "> 0 [rad/s]"});
  contains("stations_not_increasing.yaml", {"found '4.0'", "strictly increasing"});
  contains("stations_not_spanning.yaml", {"found '9.0'", "r = length = 10 [m]"});
  contains("coincident_nodes.yaml", {"coincident nodes", "5e-11 m"});
  contains("blade_file_missing.yaml", {"cannot open the blade file", "no_such_blade.yaml"});
  contains("precone_out_of_range.yaml", {"found '45.0'; expected a finite number in [-30, 30] "
                                         "[deg]"});
  contains("bad_analysis.yaml", {"found 'flutter'; expected one of: equilibrium | eigen | "
                                 "fan_plot"});
  contains("load_outside_blade.yaml", {"found '12.0'; expected a finite number in [0, 10] [m]"});
  contains("tolerance_out_of_range.yaml", {"in (0, 0.01]"});
  contains("omega_range_reversed.yaml", {"found '2.0'; expected a finite number > 5 [rad/s]"});
  contains("duplicate_key.yaml", {"duplicate key (first given on line 17)"});
  contains("zero_polar_inertia.yaml", {"> 0 [kg m]"});
  contains("syntax_error.yaml", {"YAML syntax error"});
  // Found by fuzzing (scripts/fuzz.sh): errors that escaped the reader or a parse without end.
  contains("blade_file_name_too_long.yaml", {"cannot open the blade file"});
  contains("aero_airfoil_name_too_long.yaml", {"airfoil table not found"});
  contains("yaml_parser_loop.yaml", {"YAML syntax error: the parser does not end here"});
}

TEST(CaseReader, MissingFileNamesTheFile) {
  const std::string path = (kData / "bad" / "does_not_exist.yaml").string();
  const Failure f = failure_of(path);
  ASSERT_TRUE(f.thrown);
  EXPECT_EQ(f.where, path);
  EXPECT_NE(f.what.find("cannot open the case file"), std::string::npos) << f.what;
  EXPECT_NE(f.what.find("does_not_exist.yaml"), std::string::npos) << f.what;
  EXPECT_TRUE(failure_of(kData.string()).thrown);  // a directory is not a case file
}

TEST(CaseReader, EmptyFileIsAnError) {
  const Failure f = failure_of(write_file("empty.yaml", "# nothing here\n"));
  ASSERT_TRUE(f.thrown);
  EXPECT_NE(f.what.find("empty.yaml:1: found an empty value; expected a map with keys: title"),
            std::string::npos)
      << f.what;
}

}  // namespace
}  // namespace colibri
