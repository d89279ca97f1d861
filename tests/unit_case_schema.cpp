// Unit tests of the case schema (io/case_schema): the table is complete and consistent with
// the specs' defaults, the docs' key tables and the template are generated from it, the reader
// validates against it, and the specs keep the lines of their keys.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "io/case_reader.hpp"
#include "io/case_schema.hpp"
#include "test_files.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = fs::path(COLIBRI_SOURCE_DIR);

using test::slurp;

// Writes `text` to `name` in a directory of its own for the running test.
std::string write_file(const std::string& name, const std::string& text) {
  return test::write_test_file("colibri_unit_case_schema", name, text);
}

// The 1-based line of the first line of `text` that starts (after blanks) with `start`.
int line_starting(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (line.find_first_not_of(' ') != std::string::npos &&
        line.compare(line.find_first_not_of(' '), start.size(), start) == 0)
      return n;
  return 0;
}

TEST(CaseSchema, CheckedInDocsAreGeneratedFromTheTable) {
  const fs::path doc = kSource / "docs" / "case_schema.md";
  const std::string text = slurp(doc);
  ASSERT_FALSE(text.empty()) << doc;
  EXPECT_TRUE(regenerate_schema_doc(text) == text)
      << "docs/case_schema.md differs from the case schema (src/io/case_schema.cpp); "
         "regenerate it: build/colibri schema docs/case_schema.md > case_schema.md.new && "
         "mv case_schema.md.new docs/case_schema.md";
}

TEST(CaseSchema, DocWithoutASectionOrWithAnUnknownOneIsRefused) {
  EXPECT_THROW(regenerate_schema_doc("# no tables\n"), std::runtime_error);
  const std::string all = schema_tables();
  EXPECT_EQ(regenerate_schema_doc(all), all);
  EXPECT_THROW(regenerate_schema_doc(all + "<!-- schema: no.such -->\n<!-- end schema -->\n"),
               std::runtime_error);
  EXPECT_THROW(regenerate_schema_doc(all + "<!-- schema: rotor -->\n"), std::runtime_error);
}

TEST(CaseSchema, EveryKeyHasAMeaningAndEveryNestedMapASection) {
  std::set<std::string> names;
  for (const Section& s : case_schema()) {
    EXPECT_TRUE(names.insert(s.name).second) << "section " << s.name << " twice";
    std::set<std::string> keys;
    for (const Key& k : s.keys) {
      SCOPED_TRACE(s.name + "." + k.name);
      EXPECT_TRUE(keys.insert(k.name).second) << "key twice";
      EXPECT_FALSE(k.meaning.empty());
      EXPECT_FALSE(k.required && k.has_default) << "required with a default";
      if (k.type == KeyType::kMap || k.type == KeyType::kMapOrText || k.type == KeyType::kList) {
        bool found = false;
        for (const Section& t : case_schema()) found = found || t.name == k.section;
        EXPECT_TRUE(found) << "no section " << k.section;
      }
      if (k.type == KeyType::kNumber && k.has_default) {
        EXPECT_TRUE(k.range.contains(k.default_number)) << "default out of range";
      }
      if (k.type == KeyType::kInteger && k.has_default) {
        EXPECT_TRUE(k.default_number >= k.min && k.default_number <= k.max);
      }
    }
  }
}

// The specs' own defaults (case_spec.hpp) are the ones the docs and the template state.
TEST(CaseSchema, TableDefaultsAreTheSpecDefaults) {
  const auto number = [](const std::string& section, const std::string& key) {
    return schema_section(section).key(key).default_number;
  };
  const auto choice = [](const std::string& section, const std::string& key) {
    return schema_section(section).key(key).default_choice;
  };
  const EquilibriumSpec equilibrium;
  EXPECT_EQ(number("equilibrium", "steps"), equilibrium.steps);
  EXPECT_EQ(number("equilibrium", "max_steps"), equilibrium.max_steps);
  EXPECT_EQ(number("equilibrium", "tolerance"), equilibrium.tolerance);
  EXPECT_EQ(number("equilibrium", "max_iterations"), equilibrium.max_iterations);
  const EigenSpec eigen;
  EXPECT_EQ(number("eigen", "modes"), eigen.modes);
  EXPECT_EQ(number("eigen", "target"), eigen.target);
  EXPECT_EQ(number("eigen", "neutral_damping_ratio"), eigen.neutral_damping_ratio);
  const MarchSpec march;
  EXPECT_EQ(number("march", "rho_inf"), march.rho_inf);
  EXPECT_EQ(choice("march", "start"), march.start);
  EXPECT_EQ(number("march", "output_every"), march.output_every);
  EXPECT_EQ(number("march", "flush_every"), march.flush_every);
  EXPECT_EQ(number("march", "tolerance"), march.tolerance);
  const SpeedSpec speed;
  EXPECT_EQ(choice("speed", "profile"), speed.profile);
  const AeroSpec aero;
  EXPECT_EQ(choice("aerodynamics", "inflow"), aero.inflow);
  EXPECT_EQ(number("aerodynamics", "stations"), aero.stations);
  EXPECT_EQ(number("aerodynamics.air", "density"), aero.density);
  EXPECT_EQ(number("aerodynamics.air", "speed_of_sound"), aero.speed_of_sound);
  EXPECT_EQ(number("aerodynamics.linear_inflow", "kx"), aero.kx);
  EXPECT_EQ(number("aerodynamics.linear_inflow", "ky"), aero.ky);
  const BladeSpec blade;
  EXPECT_EQ(choice("rotor.blade", "root"), blade.root);
  const HingeSpec hinge;
  EXPECT_EQ(choice("rotor.blade.hinges[i]", "damper_law"), hinge.damper_law);
  EXPECT_EQ(choice("rotor.blade.hinges[i]", "spring_law"), hinge.spring_law);
  EXPECT_EQ(choice("rotor.blade.hinges[i]", "control"), hinge.control);
  const RotorSpec rotor;
  EXPECT_EQ(number("rotor", "blades"), rotor.blades);
}

// Every key reachable from the top level appears in the template, which is a valid case.
TEST(CaseSchema, TemplateNamesEveryKeyOfTheSectionsItShows) {
  const std::string text = case_template();
  EXPECT_NO_THROW(read_case(write_file("template.yaml", text)));
  std::set<std::string> shown;
  std::vector<std::string> todo = {"case"};
  while (!todo.empty()) {
    const Section& s = schema_section(todo.back());
    todo.pop_back();
    if (!shown.insert(s.name).second) continue;
    for (const Key& k : s.keys) {
      EXPECT_NE(text.find(k.name + ":"), std::string::npos) << s.name << "." << k.name;
      if (!k.section.empty()) todo.push_back(k.section);
    }
  }
  EXPECT_GE(shown.size(), 20u);
  for (const std::string& line : {std::string("  mass: 10.0"), std::string("steps: 1")})
    EXPECT_NE(text.find(line), std::string::npos) << line;
}

// Unknown keys are refused with the schema's list of the keys accepted there.
TEST(CaseSchema, UnknownKeyListsTheSchemaKeys) {
  const std::string path = write_file(
      "unknown.yaml",
      "analysis: eigen\nrotor:\n  blade: blade.yaml\n  pitch_horn: 1.0\n");
  try {
    read_case(path);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rotor.pitch_horn");
    std::string keys;
    for (const std::string& k : schema_section("rotor").key_names())
      keys += (keys.empty() ? "" : ", ") + k;
    EXPECT_NE(std::string(e.what()).find("accepted keys here: " + keys), std::string::npos)
        << e.what();
  }
}

// The specs keep the lines of their keys: checks after reading need not read the file again.
TEST(CaseSchema, SpecsKeepTheLinesOfTheirKeys) {
  const fs::path path = kSource / "tests" / "data" / "good" / "uniform_eigen.yaml";
  const std::string text = slurp(path);
  const CaseSpec c = read_case(path.string());
  EXPECT_EQ(c.source.line_of("analysis"), line_starting(text, "analysis:"));
  EXPECT_EQ(c.rotor.source.line_of("blades"), line_starting(text, "blades:"));
  EXPECT_EQ(c.rotor.source.path, "rotor");
  EXPECT_EQ(c.rotor.blade.source.line_of("elements"), line_starting(text, "elements:"));
  EXPECT_EQ(c.rotor.blade.source.key_path("elements"), "rotor.blade.elements");
  EXPECT_EQ(c.rotor.blade.source.where("elements"),
            path.string() + ":" + std::to_string(line_starting(text, "elements:")));
  EXPECT_EQ(c.eigen.source.line_of("modes"), line_starting(text, "modes:"));
  EXPECT_EQ(c.equilibrium.source.line_of("max_steps"), line_starting(text, "max_steps:"));
  ASSERT_FALSE(c.rotor.blade.sections.empty());
  EXPECT_EQ(c.rotor.blade.sections[0].source.line_of("mass"), line_starting(text, "mass:"));
  EXPECT_EQ(c.source.line_of("output.file"), line_starting(text, "file:"));
  // A key not given: the line of its map.
  EXPECT_EQ(c.eigen.source.line_of("frame"), c.eigen.source.line);

  // Nested maps: the sweep's keys are kept by the case, a blade file's by its blade.
  const fs::path fan = kSource / "tests" / "data" / "good" / "fan_plot_blade_file.yaml";
  const CaseSpec f = read_case(fan.string());
  EXPECT_EQ(f.source.line_of("sweep.omega_range"), line_starting(slurp(fan), "omega_range:"));
  EXPECT_EQ(f.source.key_path("sweep.omega_range"), "sweep.omega_range");
  EXPECT_NE(f.rotor.blade.source.file, fan.string());  // the blade file
  EXPECT_EQ(f.rotor.blade.source.path, "blade");
}

}  // namespace
}  // namespace colibri
