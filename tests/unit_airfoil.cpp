// Unit tests of the airfoil tables (aero/c81, aero/airfoil_table):
// - C81 reading and writing: exact round trips (the bundled table byte for byte, a small
//   table, full-precision and >99-angle tables through the wide variant); free format;
//   every malformed file in tests/data/c81 and tests/data/bad/c81 (the fuzzer's findings)
//   rejected with its file and line;
// - interpolation: table nodes reproduced, derivatives equal to central finite
//   differences, angle wrap-around, C1 across +-180 deg, linear and clamped (and counted)
//   in Mach, no allocation, safe to share between threads;
// - the bundled NACA 0012 (airfoils/naca0012.c81): zero lift at zero angle, lift slope and
//   its growth with Mach, symmetry, drag at zero lift, and agreement with Ladson's
//   NASA TM-4074 data (read from its csv at test time, M = 0.15, Re = 6e6).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "aero/airfoil_table.hpp"
#include "aero/c81.hpp"
#include "allocation_counter.hpp"
#include "io/reference_table.hpp"
#include "spec/input_error.hpp"

#ifndef COLIBRI_SOURCE_DIR
#define COLIBRI_SOURCE_DIR "."
#endif

namespace colibri {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;

const fs::path kSource = fs::path(COLIBRI_SOURCE_DIR);
const fs::path kData = kSource / "tests" / "data" / "c81";
const std::string kNaca0012 = (kSource / "airfoils" / "naca0012.c81").string();

std::string slurp(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string written(const C81Data& d) {
  std::ostringstream out;
  write_c81(d, out);
  return out.str();
}

C81Data reparsed(const C81Data& d) {
  std::istringstream in(written(d));
  return parse_c81(in, "written");
}

// The reference csv, from tests/data if it was copied there, else from the shared
// benchmarks next to the repository (../shared/benchmarks/README.md).
std::string ladson_csv() {
  const std::string name = "naca0012_ladson_tm4074_re6e6_m015.csv";
  for (const fs::path& dir :
       {kSource / "tests" / "data", kSource.parent_path() / "shared" / "benchmarks"})
    if (fs::exists(dir / name)) return (dir / name).string();
  return name;
}

// A table from functions of (alpha deg, mach), the same angles and Mach numbers in every
// block.
C81Data make_table(const std::vector<double>& alpha, const std::vector<double>& mach,
                   double (*cl)(double, double), double (*cd)(double, double),
                   double (*cm)(double, double)) {
  C81Data d;
  d.title = "test table";
  C81Block* blocks[3] = {&d.lift, &d.drag, &d.moment};
  double (*f[3])(double, double) = {cl, cd, cm};
  for (int k = 0; k < 3; ++k) {
    blocks[k]->mach = mach;
    blocks[k]->alpha_deg = alpha;
    for (double a : alpha) {
      std::vector<double> row;
      for (double m : mach) row.push_back(f[k](a, m));
      blocks[k]->values.push_back(row);
    }
  }
  return d;
}

std::vector<double> angles(double step) {
  std::vector<double> a;
  for (double x = -180.0; x <= 180.0; x += step) a.push_back(x);
  return a;
}

double smooth_cl(double a, double m) { return (1.0 + m) * std::sin(2.0 * a * kRad); }
double smooth_cd(double a, double m) { return 0.01 + m * m + std::pow(std::sin(a * kRad), 2); }
double smooth_cm(double a, double m) { return -0.1 * (1.0 + 2.0 * m) * std::sin(a * kRad); }
// Periodic but neither odd nor even: the two ends of the table see different neighbours.
double skewed(double a, double m) {
  return (1.0 + m) * (std::sin(a * kRad + 0.3) + 0.2 * std::cos(3.0 * a * kRad));
}

C81Data smooth_table(const std::vector<double>& mach) {
  return make_table(angles(10.0), mach, smooth_cl, smooth_cd, smooth_cm);
}

// ---------------------------------------------------------------------------------------
// Reading and writing

TEST(C81, ReadsTheSmallTable) {
  const C81Data d = read_c81((kData / "small.c81").string());
  EXPECT_EQ(d.title, "small test table");
  EXPECT_EQ(d.lift.mach, (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(d.lift.alpha_deg, (std::vector<double>{-180, -90, -10, 0, 10, 90, 180}));
  EXPECT_EQ(d.lift.values[1], (std::vector<double>{-0.05, -0.06}));   // fields touching
  EXPECT_EQ(d.drag.values[2], (std::vector<double>{0.008, 0.0095}));  // ".00800"
  EXPECT_EQ(d.moment.mach, (std::vector<double>{0.0, 0.25, 0.5}));
  EXPECT_EQ(d.moment.values[2], (std::vector<double>{0.05, 0.055, -0.0625}));
  EXPECT_EQ(d.drag.alpha_deg.size(), 5u);
}

TEST(C81, FreeFormatReadsTheSameNumbers) {
  // Whitespace-separated numbers of any width, '+', a Fortran D exponent, blank lines.
  EXPECT_EQ(read_c81((kData / "free_format.c81").string()),
            read_c81((kData / "small.c81").string()));
}

TEST(C81, CrLfLineEndsAndBlankLinesAreAccepted) {
  std::string text;
  for (char c : slurp((kData / "small.c81").string()))
    text += c == '\n' ? "\r\n\r\n" : std::string(1, c);
  std::istringstream in(text);
  EXPECT_EQ(parse_c81(in, "crlf"), read_c81((kData / "small.c81").string()));
}

TEST(C81, SmallTableRoundTripsExactly) {
  const C81Data d = read_c81((kData / "small.c81").string());
  EXPECT_EQ(reparsed(d), d);
  // Canonical text: writing what was read from the written text gives the same text.
  EXPECT_EQ(written(reparsed(d)), written(d));
}

TEST(C81, BundledTableRoundTripsByteForByte) {
  const C81Data d = read_c81(kNaca0012);
  EXPECT_EQ(reparsed(d), d);
  // make_naca0012.py writes what write_c81 writes: standard 7-column C81, 9 per line.
  EXPECT_EQ(written(d), slurp(kNaca0012));
}

TEST(C81, FullPrecisionNumbersRoundTripThroughTheWideVariant) {
  std::mt19937 g(20240601);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  C81Data d = smooth_table({0.0, 0.3, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95, 1.2});
  for (C81Block* b : {&d.lift, &d.drag, &d.moment}) {
    for (std::vector<double>& row : b->values)
      for (double& v : row) v = u(g) * std::pow(10.0, std::round(4 * u(g)));
    b->values.back() = b->values.front();  // periodic
  }
  d.drag.mach[1] = 1.0 / 3.0;
  const std::string text = written(d);
  EXPECT_EQ(reparsed(d), d);
  std::istringstream first(text);
  std::string header, mach;
  std::getline(first, header);
  std::getline(first, mach);
  EXPECT_GT(mach.size(), 7u + 9u * 7u) << "expected wider fields than 7 columns";
}

TEST(C81, MoreThan99AnglesRoundTripThroughTheWideHeader) {
  C81Data d = make_table(angles(3.0), {0.0, 0.5}, smooth_cl, smooth_cd, smooth_cm);
  ASSERT_EQ(d.lift.alpha_deg.size(), 121u);
  for (C81Block* b : {&d.lift, &d.drag, &d.moment})
    for (std::vector<double>& row : b->values)
      for (double& v : row) v = std::round(v * 1e4) / 1e4 + 0.0;
  d.title = "  leading blanks kept";
  const std::string text = written(d);
  EXPECT_EQ(text.substr(30, 2), "  ");  // never mistaken for the 2-column counts
  EXPECT_EQ(reparsed(d), d);
}

TEST(C81, WriterRefusesWhatCannotBeReadBack) {
  C81Data d = smooth_table({0.0, 0.5});
  d.title = std::string(31, 'x');
  std::ostringstream out;
  EXPECT_THROW(write_c81(d, out), std::invalid_argument);
  d.title = "trailing blank ";
  EXPECT_THROW(write_c81(d, out), std::invalid_argument);
  d.title = "fine";
  d.lift.alpha_deg[3] = d.lift.alpha_deg[2];
  EXPECT_THROW(write_c81(d, out), std::invalid_argument);
}

struct BadFile {
  const char* file;
  int line;
  const char* message;  // a part of the message
};

class C81Malformed : public ::testing::TestWithParam<BadFile> {};

TEST_P(C81Malformed, IsRejectedNamingFileAndLine) {
  const BadFile& bad = GetParam();
  const std::string path = (kData / bad.file).string();
  try {
    load_airfoil(path);
    FAIL() << bad.file << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path + ":" + std::to_string(bad.line)) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad.message), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << bad.message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, C81Malformed,
    ::testing::Values(
        // header counts that do not match the rows: the CD Mach line is read as CL row 8
        BadFile{"bad_header_angle_count.c81", 10,
                "column 1: expected the angle of attack (deg) of row 8 of the lift (CL) block"},
        BadFile{"bad_header_angle_count.c81", 10, "NL = 8 in the header"},
        BadFile{"bad_header_mach_count.c81", 2,
                "column 22: expected Mach number 3 of the lift (CL) block in columns 22-28"},
        BadFile{"bad_header_five_counts.c81", 1,
                "column 31: expected the six counts ML NL MD ND MM NM"},
        BadFile{"bad_header_zero_count.c81", 1,
                "column 35: MD = 0; expected a count of at least 1"},
        BadFile{"bad_extra_value.c81", 4, "column 24: unexpected '0.070' after the angle of row 2"},
        BadFile{"bad_extra_line.c81", 23,
                "column 3: unexpected '200.0    0.0    0.0    0.0' after the moment (CM) block"},
        // numbers
        BadFile{"bad_non_numeric.c81", 6,
                "column 18: '0.O0' is not a number; expected the value for Mach number 2 in row 4 "
                "of the lift (CL) block"},
        BadFile{"bad_blank_field.c81", 4,
                "column 8: expected the value for Mach number 1 in row 2 of the lift (CL) block in "
                "columns 8-14, found blanks"},
        // order
        BadFile{
            "bad_angles_not_increasing.c81", 13,
            "column 5: angle 0 deg (row 3 of the drag (CD) block) is not above the angle before "
            "it (10 deg)"},
        BadFile{"bad_mach_not_increasing.c81", 16,
                "column 25: Mach number 3 of the moment (CM) block (0.25) is not above the one "
                "before it (0.5)"},
        // end of file
        BadFile{"bad_truncated_block.c81", 21,
                "premature end of file; expected the angle of row 5 of the moment (CM) block"},
        BadFile{"bad_missing_block.c81", 16,
                "premature end of file; expected Mach numbers 1-3 of the moment (CM) block"},
        // range of angles
        BadFile{"bad_range_start.c81", 3,
                "column 2: the lift (CL) block starts at -170 deg; expected -180 deg (the table "
                "must cover -180..180 deg"},
        BadFile{"bad_range_end.c81", 15,
                "column 3: the drag (CD) block ends at 175 deg; expected 180"},
        BadFile{"bad_not_periodic.c81", 15,
                "column 17: the value of the drag (CD) block at 180 deg, Mach 0.5 (0.031) differs "
                "from the one at -180 deg (0.03)"},
        // found by fuzzing (tests/data/bad/c81, scripts/fuzz.sh): a seventh count was stored
        // past the end of the six
        BadFile{"../bad/c81/header_seven_counts.c81", 1,
                "column 31: expected the six counts ML NL MD ND MM NM"}));

// Every input the fuzzer found a problem with (scripts/fuzz.sh) is kept in tests/data/bad/c81
// and must be an InputError naming the file and a line; the list above checks the messages.
TEST(C81, EveryFuzzFindingIsAnInputErrorAtALine) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& e :
       fs::directory_iterator(kSource / "tests" / "data" / "bad" / "c81"))
    if (e.path().extension() == ".c81") files.push_back(e.path());
  ASSERT_FALSE(files.empty());
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    try {
      read_c81(file.string());
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().rfind(file.string() + ":", 0), 0u) << e.what();
    }
  }
}

TEST(C81, MissingFileIsAnInputError) {
  const std::string path = (kData / "no_such_file.c81").string();
  try {
    read_c81(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path);
  }
}

TEST(C81, EmptyInputIsAnInputError) {
  std::istringstream in("\n  \n");
  try {
    parse_c81(in, "empty.c81");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "empty.c81:3");
    EXPECT_NE(std::string(e.what()).find("the file is empty"), std::string::npos);
  }
}

TEST(C81, FreeFormatLineWithAMissingValueIsCountedNotSplit) {
  std::string text = slurp((kData / "free_format.c81").string());
  const std::string row = "-90 -0.05 -0.06";
  text.replace(text.find(row), row.size(), "-90 -0.05");
  std::istringstream in(text);
  try {
    parse_c81(in, "free.c81");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "free.c81:4");
    EXPECT_NE(std::string(e.what()).find("column 10: expected 3 numbers on this line"),
              std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------
// The table built in code: validation names the source

TEST(AirfoilTable, RejectsDataNamingTheSource) {
  auto expect_rejected = [](const C81Data& d, const std::string& part) {
    try {
      AirfoilTable t(d, "in-code table");
      ADD_FAILURE() << "accepted; expected: " << part;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "in-code table");
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  C81Data d = smooth_table({0.0, 0.5});
  d.drag.values[5].pop_back();
  expect_rejected(d, "the drag (CD) block: row 6 has 1 values for 2 Mach numbers");
  d = smooth_table({0.0, 0.5});
  d.moment.values.back()[1] += 1e-3;
  expect_rejected(d, "differs from the one at -180 deg");
  d = smooth_table({0.0, 0.5});
  d.lift.mach = {0.5, 0.5};
  expect_rejected(d, "expected strictly increasing Mach numbers");
  d = smooth_table({0.0, 0.5});
  d.drag.mach = {-0.1, 0.5};
  expect_rejected(d, "expected a Mach number >= 0");
  d = smooth_table({0.0, 0.5});
  d.lift.values[3][0] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(d, "is not a finite number");
  d = make_table({-180.0, 0.0, 90.0, 180.0}, {0.0}, smooth_cl, smooth_cd, smooth_cm);
  expect_rejected(d, "expected at least 5");
  d = smooth_table({0.0, 0.5});
  d.moment.mach = {0.6, 0.9};
  expect_rejected(d, "do not overlap");
  // Rounding at +-180 deg (sin(2 alpha) at +-pi differ in the last bits) is accepted.
  d = smooth_table({0.0, 0.5});
  ASSERT_NE(d.lift.values.front()[0], d.lift.values.back()[0]);
  EXPECT_NO_THROW(AirfoilTable(d, "rounded"));
}

// ---------------------------------------------------------------------------------------
// Interpolation

// True if x is within `margin` of one of the nodes.
bool near_node(double x, const std::vector<double>& nodes, double margin) {
  for (double n : nodes)
    if (std::abs(x - n) < margin) return true;
  return false;
}

TEST(AirfoilTable, ReproducesTheTableNodes) {
  for (const std::string& file : {kNaca0012, (kData / "small.c81").string()}) {
    const std::shared_ptr<const AirfoilTable> t = load_airfoil(file);
    const C81Block* blocks[3] = {&t->data().lift, &t->data().drag, &t->data().moment};
    for (int k = 0; k < 3; ++k) {
      const C81Block& b = *blocks[k];
      for (size_t i = 0; i < b.alpha_deg.size(); ++i)
        for (size_t j = 0; j < b.mach.size(); ++j) {
          const AirfoilCoefficients c = t->evaluate(b.alpha_deg[i] * kRad, b.mach[j]);
          const double v = k == 0 ? c.cl : k == 1 ? c.cd : c.cm;
          // deg -> rad -> deg moves the angle by an ulp or two: 1e-13 is far below the
          // table's 1e-4 digits and far above that.
          EXPECT_NEAR(v, b.values[i][j], 1e-13)
              << file << " block " << k << " at " << b.alpha_deg[i] << " deg, M " << b.mach[j];
        }
    }
  }
  // Exactly at alpha = 0 (no rounding in the angle) and at a Mach node.
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  const C81Block& drag = t->data().drag;
  const size_t zero = static_cast<size_t>(
      std::find(drag.alpha_deg.begin(), drag.alpha_deg.end(), 0.0) - drag.alpha_deg.begin());
  for (size_t j = 0; j < drag.mach.size(); ++j)
    EXPECT_EQ(t->evaluate(0.0, drag.mach[j]).cd, drag.values[zero][j]);
}

// Central differences, h = 1e-6 rad in alpha and 1e-6 in Mach, at seeded random points
// kept 1e-3 deg / 1e-5 away from the nodes (the second derivative jumps there). The
// truncation error of the piecewise cubic is then about 1e-8 at the bundled table's stall
// and rounding about 1e-9, so 1e-7 relative catches any wrong factor (a missing 180/pi is
// 57x, a missing Mach weight an O(1) error).
void check_derivatives(const AirfoilTable& t, double alpha_span_deg, double mach_lo, double mach_hi,
                       int points) {
  std::mt19937 g(7);
  std::uniform_real_distribution<double> ua(-alpha_span_deg, alpha_span_deg);
  std::uniform_real_distribution<double> um(mach_lo, mach_hi);
  const double h = 1e-6;
  std::vector<double> alpha_nodes, mach_nodes;
  for (const C81Block* b : {&t.data().lift, &t.data().drag, &t.data().moment}) {
    alpha_nodes.insert(alpha_nodes.end(), b->alpha_deg.begin(), b->alpha_deg.end());
    mach_nodes.insert(mach_nodes.end(), b->mach.begin(), b->mach.end());
  }
  int checked = 0;
  double worst = 0;
  while (checked < points) {
    const double a_deg = ua(g);
    const double m = um(g);
    if (near_node(std::remainder(a_deg, 360.0), alpha_nodes, 1e-3) ||
        near_node(m, mach_nodes, 1e-5))
      continue;
    ++checked;
    const double a = a_deg * kRad;
    const AirfoilCoefficients c = t.evaluate(a, m);
    const AirfoilCoefficients ap = t.evaluate(a + h, m), am = t.evaluate(a - h, m);
    const AirfoilCoefficients mp = t.evaluate(a, m + h), mm = t.evaluate(a, m - h);
    const double fd[6] = {(ap.cl - am.cl) / (2 * h), (ap.cd - am.cd) / (2 * h),
                          (ap.cm - am.cm) / (2 * h), (mp.cl - mm.cl) / (2 * h),
                          (mp.cd - mm.cd) / (2 * h), (mp.cm - mm.cm) / (2 * h)};
    const double exact[6] = {c.dcl_dalpha, c.dcd_dalpha, c.dcm_dalpha,
                             c.dcl_dmach,  c.dcd_dmach,  c.dcm_dmach};
    for (int k = 0; k < 6; ++k) {
      const double err = std::abs(fd[k] - exact[k]) / (1.0 + std::abs(exact[k]));
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-7) << t.source() << " derivative " << k << " at " << a_deg << " deg, M "
                           << m << ": exact " << exact[k] << ", fd " << fd[k];
    }
  }
  std::ostringstream text;
  text << worst;
  ::testing::Test::RecordProperty("worst_relative_error " + t.source(), text.str());
}

TEST(AirfoilTable, DerivativesMatchFiniteDifferences) {
  const std::shared_ptr<const AirfoilTable> naca = load_airfoil(kNaca0012);
  check_derivatives(*naca, 400.0, 0.0, 1.2, 2000);  // wrap-around and clamping included
  const std::shared_ptr<const AirfoilTable> small = load_airfoil((kData / "small.c81").string());
  check_derivatives(*small, 200.0, 0.0, 0.5, 500);
  const AirfoilTable smooth(smooth_table({0.0, 0.2, 0.7, 1.0}), "smooth");
  check_derivatives(smooth, 180.0, 0.0, 1.0, 500);
}

TEST(AirfoilTable, WrapsTheAngleOfAttack) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  for (double m : {0.1, 0.45, 0.77}) {
    for (double a_deg : {-170.0, -3.3, 0.0, 12.5, 95.0, 179.0}) {
      const AirfoilCoefficients ref = t->evaluate(a_deg * kRad, m);
      for (int turns : {-3, -1, 1, 2, 5}) {
        const AirfoilCoefficients c = t->evaluate((a_deg + 360.0 * turns) * kRad, m);
        EXPECT_NEAR(c.cl, ref.cl, 1e-12);
        EXPECT_NEAR(c.cd, ref.cd, 1e-12);
        EXPECT_NEAR(c.cm, ref.cm, 1e-12);
        EXPECT_NEAR(c.dcl_dalpha, ref.dcl_dalpha, 1e-9);
        EXPECT_NEAR(c.dcl_dmach, ref.dcl_dmach, 1e-9);
      }
    }
    const AirfoilCoefficients a190 = t->evaluate(190.0 * kRad, m);
    const AirfoilCoefficients a170 = t->evaluate(-170.0 * kRad, m);
    EXPECT_NEAR(a190.cl, a170.cl, 1e-12);
    EXPECT_NEAR(a190.cd, a170.cd, 1e-12);
    EXPECT_NEAR(a190.cm, a170.cm, 1e-12);
    EXPECT_NEAR(a190.dcm_dalpha, a170.dcm_dalpha, 1e-9);
  }
}

TEST(AirfoilTable, SmoothAcrossReverseFlowAt180Degrees) {
  // The periodic spline has one slope at +-180 deg. 1e-9 rad either side: the values may
  // differ by slope * 2e-9, the slopes by (second derivative) * 2e-9. The symmetric
  // NACA 0012 would have equal end slopes with any spline; the skewed table would not.
  const std::shared_ptr<const AirfoilTable> naca = load_airfoil(kNaca0012);
  const AirfoilTable skew(make_table(angles(10.0), {0.0, 1.0}, skewed, skewed, skewed), "skewed");
  for (const AirfoilTable* t : {naca.get(), &skew})
    for (double m : {0.0, 0.5, 0.9}) {
      const AirfoilCoefficients below = t->evaluate(kPi - 1e-9, m);
      const AirfoilCoefficients above = t->evaluate(-kPi + 1e-9, m);
      EXPECT_NEAR(below.cl, above.cl, 1e-7);
      EXPECT_NEAR(below.cd, above.cd, 1e-7);
      EXPECT_NEAR(below.cm, above.cm, 1e-7);
      EXPECT_NEAR(below.dcl_dalpha, above.dcl_dalpha, 1e-4);
      EXPECT_NEAR(below.dcd_dalpha, above.dcd_dalpha, 1e-4);
      EXPECT_NEAR(below.dcm_dalpha, above.dcm_dalpha, 1e-4);
      EXPECT_GT(std::abs(below.dcl_dalpha), 0.5);  // a slope, not a flat spot
    }
}

TEST(AirfoilTable, LinearInMachBetweenColumns) {
  const AirfoilTable t(smooth_table({0.2, 0.6}), "two columns");
  for (double a_deg : {-135.0, -7.0, 33.0}) {
    const double a = a_deg * kRad;
    const AirfoilCoefficients lo = t.evaluate(a, 0.2), hi = t.evaluate(a, 0.6);
    const AirfoilCoefficients mid = t.evaluate(a, 0.3);  // a quarter of the way
    EXPECT_NEAR(mid.cl, 0.75 * lo.cl + 0.25 * hi.cl, 1e-15);
    EXPECT_NEAR(mid.cd, 0.75 * lo.cd + 0.25 * hi.cd, 1e-15);
    EXPECT_NEAR(mid.dcm_dalpha, 0.75 * lo.dcm_dalpha + 0.25 * hi.dcm_dalpha, 1e-13);
    EXPECT_NEAR(mid.dcl_dmach, (hi.cl - lo.cl) / 0.4, 1e-13);
  }
}

TEST(AirfoilTable, MachOutsideTheTableIsClampedAndCounted) {
  const AirfoilTable t(smooth_table({0.3, 0.6}), "clamp test");
  EXPECT_EQ(t.mach_min(), 0.3);
  EXPECT_EQ(t.mach_max(), 0.6);
  EXPECT_EQ(t.mach_out_of_range(), 0);
  const double a = 12.0 * kRad;
  const AirfoilCoefficients inside = t.evaluate(a, 0.45);
  const AirfoilCoefficients first = t.evaluate(a, 0.3);
  const AirfoilCoefficients last = t.evaluate(a, 0.6);
  EXPECT_EQ(t.mach_out_of_range(), 0);  // the end columns themselves are inside
  EXPECT_NE(inside.dcl_dmach, 0.0);
  const AirfoilCoefficients above = t.evaluate(a, 0.8);
  EXPECT_EQ(t.mach_out_of_range(), 1);
  EXPECT_EQ(above.cl, last.cl);
  EXPECT_EQ(above.cd, last.cd);
  EXPECT_EQ(above.dcl_dalpha, last.dcl_dalpha);
  EXPECT_EQ(above.dcl_dmach, 0.0);
  EXPECT_EQ(above.dcd_dmach, 0.0);
  EXPECT_EQ(above.dcm_dmach, 0.0);
  const AirfoilCoefficients below = t.evaluate(a, 0.0);
  EXPECT_EQ(t.mach_out_of_range(), 2);
  EXPECT_EQ(below.cm, first.cm);
  EXPECT_EQ(below.dcm_dmach, 0.0);
  t.evaluate(a, 0.5);
  EXPECT_EQ(t.mach_out_of_range(), 2);

  // Blocks with different ranges: the common range counts.
  C81Data d = smooth_table({0.0, 0.8});
  d.drag.mach = {0.1, 0.7};
  const AirfoilTable mixed(d, "mixed ranges");
  EXPECT_EQ(mixed.mach_min(), 0.1);
  EXPECT_EQ(mixed.mach_max(), 0.7);
  mixed.evaluate(a, 0.75);  // only the drag block clamps; counted once
  EXPECT_EQ(mixed.mach_out_of_range(), 1);
  EXPECT_EQ(mixed.evaluate(a, 0.75).dcd_dmach, 0.0);
  EXPECT_NE(mixed.evaluate(a, 0.75).dcl_dmach, 0.0);
}

TEST(AirfoilTable, NonFiniteInputGivesNaN) {
  const AirfoilTable t(smooth_table({0.0, 1.0}), "nan test");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(t.evaluate(nan, 0.5).cl));
  EXPECT_TRUE(std::isnan(t.evaluate(0.1, nan).dcd_dalpha));
  EXPECT_TRUE(std::isnan(t.evaluate(std::numeric_limits<double>::infinity(), 0.5).cm));
}

TEST(AirfoilTable, EvaluateAllocatesNothing) {
  if (!COLIBRI_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation count unavailable under ASan";
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  double sum = 0;
  const long before = g_allocations.load();
  for (int i = 0; i < 10000; ++i) {
    const AirfoilCoefficients c = t->evaluate(-7.0 + 0.0013 * i, 0.0001 * i);
    sum += c.cl + c.dcd_dmach;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(AirfoilTable, SharedBetweenThreads) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  const int n = 20000;
  std::vector<double> serial(n), parallel(n);
  for (int i = 0; i < n; ++i) serial[i] = t->evaluate(0.001 * i, 1.0 + 1e-5 * i).cl;
  const long before = t->mach_out_of_range();
  auto work = [&](int from, int to) {
    for (int i = from; i < to; ++i) parallel[i] = t->evaluate(0.001 * i, 1.0 + 1e-5 * i).cl;
  };
  std::thread a(work, 0, n / 2), b(work, n / 2, n);
  a.join();
  b.join();
  EXPECT_EQ(parallel, serial);
  EXPECT_EQ(t->mach_out_of_range() - before, n - 1);  // all but M = 1.0 itself
}

// ---------------------------------------------------------------------------------------
// The bundled NACA 0012

TEST(Naca0012, NamesItsSources) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  EXPECT_EQ(t->name(), "NACA 0012 TM4074+SAND80-2114");
  EXPECT_EQ(t->source(), kNaca0012);
  EXPECT_EQ(t->mach_min(), 0.0);
  EXPECT_EQ(t->mach_max(), 1.0);
}

TEST(Naca0012, NoLiftNorMomentAtZeroAngle) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  for (double m = 0.0; m <= 1.0; m += 0.05) {
    EXPECT_EQ(t->evaluate(0.0, m).cl, 0.0) << "M " << m;
    EXPECT_EQ(t->evaluate(0.0, m).cm, 0.0) << "M " << m;
  }
}

TEST(Naca0012, LiftSlopeAndCompressibility) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  const double slope_015 = t->evaluate(0.0, 0.15).dcl_dalpha;
  const double slope_03 = t->evaluate(0.0, 0.3).dcl_dalpha;
  const double slope_06 = t->evaluate(0.0, 0.6).dcl_dalpha;
  EXPECT_GE(slope_015, 6.0);  // Ladson at M = 0.15: about 6.2 / rad
  EXPECT_LE(slope_015, 6.3);
  EXPECT_GE(slope_03, 5.7);
  EXPECT_LE(slope_03, 6.5);
  // Prandtl-Glauert: beta(0.3) / beta(0.6) = 1.19; the 1-deg chord slope of the table
  // keeps that ratio to a few tenths of a percent.
  EXPECT_NEAR(slope_06 / slope_03, std::sqrt(1 - 0.09) / std::sqrt(1 - 0.36), 0.01);
}

TEST(Naca0012, SymmetricSection) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  std::mt19937 g(3);
  std::uniform_real_distribution<double> ua(0.0, kPi), um(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const double a = ua(g), m = um(g);
    const AirfoilCoefficients p = t->evaluate(a, m), n = t->evaluate(-a, m);
    EXPECT_NEAR(n.cl, -p.cl, 1e-12);
    EXPECT_NEAR(n.cm, -p.cm, 1e-12);
    EXPECT_NEAR(n.cd, p.cd, 1e-12);
    EXPECT_NEAR(n.dcl_dalpha, p.dcl_dalpha, 1e-9);
    EXPECT_NEAR(n.dcd_dalpha, -p.dcd_dalpha, 1e-9);
  }
}

TEST(Naca0012, DragAtZeroLift) {
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  for (double m : {0.0, 0.15, 0.3, 0.5, 0.7}) {
    EXPECT_GE(t->evaluate(0.0, m).cd, 0.006) << "M " << m;
    EXPECT_LE(t->evaluate(0.0, m).cd, 0.012) << "M " << m;
  }
  EXPECT_GT(t->evaluate(0.0, 0.9).cd, 2 * t->evaluate(0.0, 0.5).cd);  // drag rise
}

// Ladson (NASA TM-4074) at M = 0.15, Re = 6e6, the three grit sizes: the table's M = 0.15
// column reproduces the data below stall within the scatter between the grits (0.02 in cl,
// 0.002 in cd; the data also carry a -0.012 offset in cl at zero angle that the symmetric
// fit does not follow).
TEST(Naca0012, MatchesLadsonBelowStall) {
  const std::string csv = ladson_csv();
  ASSERT_TRUE(fs::exists(csv)) << "Ladson's data not found: copy "
                                  "../shared/benchmarks/naca0012_ladson_tm4074_re6e6_m015.csv "
                                  "to tests/data/";
  const std::vector<std::vector<double>> rows = read_reference_table(csv);  // grit, alpha, cl, cd
  const std::shared_ptr<const AirfoilTable> t = load_airfoil(kNaca0012);
  int compared = 0;
  for (const std::vector<double>& r : rows) {
    if (r[1] < -4.1 || r[1] > 15.3) continue;
    const AirfoilCoefficients c = t->evaluate(r[1] * kRad, 0.15);
    EXPECT_NEAR(c.cl, r[2], 0.02) << "alpha " << r[1] << " grit " << r[0];
    EXPECT_NEAR(c.cd, r[3], 0.002) << "alpha " << r[1] << " grit " << r[0];
    ++compared;
  }
  EXPECT_GE(compared, 35);
  // Stall: the table's maximum lift at M = 0.15 against the largest measured one (the
  // tunnel points are 1 deg apart, so its angle is known to about half a degree).
  double data_max = 0, data_alpha = 0;
  for (const std::vector<double>& r : rows) {
    if (r[2] > data_max) {
      data_max = r[2];
      data_alpha = r[1];
    }
  }
  double cl_max = 0, alpha_max = 0;
  for (double a = 10.0; a <= 25.0; a += 0.01) {
    const double cl = t->evaluate(a * kRad, 0.15).cl;
    if (cl > cl_max) {
      cl_max = cl;
      alpha_max = a;
    }
  }
  EXPECT_NEAR(cl_max, data_max, 0.03);
  EXPECT_NEAR(alpha_max, data_alpha, 0.6);
}

}  // namespace
}  // namespace colibri
