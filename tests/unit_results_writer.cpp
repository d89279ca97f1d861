// ResultsWriter (HDF5, incremental) and the summaries: every dataset read back with the
// HDF5 C++ API, shapes and values exact (the numbers are stored, not computed).
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "h5_read.hpp"
#include "io/results_writer.hpp"
#include "io/summary.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;

// A unique file in the temp directory, removed at the end of the test.
class TempFile {
 public:
  explicit TempFile(const std::string& name)
      : path_((fs::temp_directory_path() / ("colibri_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    fs::remove(path_);
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
    fs::remove(path_ + ".tmp", ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

Mode make_mode(int nodes, double freq, double zeta, const std::string& label, int seed) {
  Mode m;
  m.frequency = freq;
  m.damping_ratio = zeta;
  m.real = -zeta * freq;
  m.imag = freq * std::sqrt(1.0 - zeta * zeta);
  m.label = label;
  m.spurious_real = 1e-6 * (seed - 1.5);  // either sign
  m.share[0] = 0.1 * seed;
  m.share[1] = 0.2;
  m.share[2] = 0.3;
  m.share[3] = 0.5 - 0.1 * seed;
  m.shape_real.resize(nodes, 6);
  m.shape_imag.resize(nodes, 6);
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < 6; ++j) {
      m.shape_real(i, j) = seed * 100 + i * 10 + j;
      m.shape_imag(i, j) = -(seed * 100 + i * 10 + j) - 0.5;
    }
  }
  return m;
}

SweepPoint make_point(double omega, int nodes, int n_modes) {
  SweepPoint p;
  p.omega = omega;
  p.seconds = 0.25 * omega;
  p.equilibrium.omega = omega;
  p.equilibrium.converged = n_modes == 3;
  p.equilibrium.continuation_steps = 2 + n_modes;
  p.equilibrium.newton_iterations = 7 + n_modes;
  p.equilibrium.residual_norm = 1e-11 * n_modes;
  p.equilibrium.positions.resize(nodes, 3);
  p.equilibrium.rotations.resize(nodes, 9);
  for (int i = 0; i < nodes; ++i) {
    for (int j = 0; j < 3; ++j) p.equilibrium.positions(i, j) = omega + i + 0.1 * j;
    for (int j = 0; j < 9; ++j) p.equilibrium.rotations(i, j) = omega - i + 0.01 * j;
  }
  const char* labels[3] = {"flap", "lag", "torsion"};
  for (int k = 0; k < n_modes; ++k) {
    p.modes.push_back(make_mode(nodes, omega + 10.0 * (k + 1), 0.01 * (k + 1), labels[k], k + 1));
  }
  return p;
}

std::vector<hsize_t> dims_of(const H5::DataSet& d) {
  H5::DataSpace s = d.getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(s.getSimpleExtentNdims()));
  s.getSimpleExtentDims(dims.data());
  return dims;
}

std::vector<double> read_doubles(const H5::Group& g, const std::string& name) {
  H5::DataSet d = g.openDataSet(name);
  H5::DataSpace s = d.getSpace();
  std::vector<double> v(static_cast<std::size_t>(s.getSimpleExtentNpoints()));
  if (!v.empty()) d.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

double read_double_attr(const H5::H5Object& o, const std::string& name) {
  double x = 0;
  o.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &x);
  return x;
}

int read_int_attr(const H5::H5Object& o, const std::string& name) {
  int x = 0;
  o.openAttribute(name).read(H5::PredType::NATIVE_INT, &x);
  return x;
}

using test::read_string;
using test::read_string_attr;

// Checks /points/NNNN against the point that was written.
void expect_point(const H5::H5File& f, int k, const SweepPoint& p) {
  char name[32];
  std::snprintf(name, sizeof name, "/points/%04d", k);
  SCOPED_TRACE(name);
  H5::Group g = f.openGroup(name);
  EXPECT_EQ(read_double_attr(g, "omega"), p.omega);
  EXPECT_EQ(read_double_attr(g, "seconds"), p.seconds);

  const auto nodes = static_cast<hsize_t>(p.equilibrium.positions.rows());
  H5::Group ge = g.openGroup("equilibrium");
  EXPECT_EQ(read_int_attr(ge, "converged"), p.equilibrium.converged ? 1 : 0);
  EXPECT_EQ(read_int_attr(ge, "continuation_steps"), p.equilibrium.continuation_steps);
  EXPECT_EQ(read_int_attr(ge, "newton_iterations"), p.equilibrium.newton_iterations);
  EXPECT_EQ(read_double_attr(ge, "residual_norm"), p.equilibrium.residual_norm);
  EXPECT_EQ(dims_of(ge.openDataSet("positions")), (std::vector<hsize_t>{nodes, 3}));
  EXPECT_EQ(dims_of(ge.openDataSet("rotations")), (std::vector<hsize_t>{nodes, 9}));
  const std::vector<double> pos = read_doubles(ge, "positions");
  const std::vector<double> rot = read_doubles(ge, "rotations");
  for (hsize_t i = 0; i < nodes; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(pos[i * 3 + j], p.equilibrium.positions(r, j));
    for (int j = 0; j < 9; ++j) EXPECT_EQ(rot[i * 9 + j], p.equilibrium.rotations(r, j));
  }

  const hsize_t n = p.modes.size();
  H5::Group gm = g.openGroup("modes");
  for (const char* v : {"real", "imag", "frequency", "damping_ratio", "spurious_real",
                        "discretization_bound", "label"}) {
    EXPECT_EQ(dims_of(gm.openDataSet(v)), (std::vector<hsize_t>{n})) << v;
  }
  EXPECT_EQ(dims_of(gm.openDataSet("share")), (std::vector<hsize_t>{n, 4}));
  EXPECT_EQ(dims_of(gm.openDataSet("shape_real")), (std::vector<hsize_t>{n, nodes, 6}));
  EXPECT_EQ(dims_of(gm.openDataSet("shape_imag")), (std::vector<hsize_t>{n, nodes, 6}));
  const std::vector<double> re = read_doubles(gm, "real"), im = read_doubles(gm, "imag");
  const std::vector<double> fr = read_doubles(gm, "frequency");
  const std::vector<double> ze = read_doubles(gm, "damping_ratio");
  const std::vector<double> sp = read_doubles(gm, "spurious_real");
  const std::vector<double> db = read_doubles(gm, "discretization_bound");
  const std::vector<double> sh = read_doubles(gm, "share");
  const std::vector<double> sr = read_doubles(gm, "shape_real");
  const std::vector<double> si = read_doubles(gm, "shape_imag");

  H5::DataSet dl = gm.openDataSet("label");
  H5::StrType lt = dl.getStrType();
  EXPECT_TRUE(lt.isVariableStr());
  std::vector<char*> labels(n, nullptr);
  if (n > 0) dl.read(labels.data(), lt);

  for (hsize_t m = 0; m < n; ++m) {
    const Mode& mode = p.modes[m];
    EXPECT_EQ(re[m], mode.real);
    EXPECT_EQ(im[m], mode.imag);
    EXPECT_EQ(fr[m], mode.frequency);
    EXPECT_EQ(ze[m], mode.damping_ratio);
    EXPECT_EQ(sp[m], mode.spurious_real);
    EXPECT_EQ(db[m], 3.0 * std::abs(mode.spurious_real));
    EXPECT_EQ(std::string(labels[m]), mode.label);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(sh[m * 4 + c], mode.share[c]);
    for (hsize_t i = 0; i < nodes; ++i) {
      for (int j = 0; j < 6; ++j) {
        const auto r = static_cast<Eigen::Index>(i);
        EXPECT_EQ(sr[(m * nodes + i) * 6 + j], mode.shape_real(r, j));
        EXPECT_EQ(si[(m * nodes + i) * 6 + j], mode.shape_imag(r, j));
      }
    }
  }
  if (n > 0) {
    H5::DataSpace space = dl.getSpace();
    H5Dvlen_reclaim(lt.getId(), space.getId(), H5P_DEFAULT, labels.data());
  }
}

TEST(ResultsWriter, WritesCasePointsAndSweepWithNaNPadding) {
  TempFile file("two_points.h5");
  const SweepPoint p0 = make_point(10.0, 4, 3);
  const SweepPoint p1 = make_point(20.0, 4, 2);
  {
    ResultsWriter w(file.path(), "cases/beam.yaml", "blade:\n  length: 10\n", "sweep");
    w.write_point(p0);
    w.write_point(p1);
    EXPECT_EQ(w.points_written(), 2);
    w.close();
    w.close();  // idempotent
  }

  H5::H5File f(file.path(), H5F_ACC_RDONLY);
  H5::Group root = f.openGroup("/");
  EXPECT_EQ(read_string_attr(root, "format"), "colibri-results");
  EXPECT_EQ(read_int_attr(root, "format_version"), 1);
  H5::Group c = f.openGroup("/case");
  EXPECT_EQ(read_string(c, "path"), "cases/beam.yaml");
  EXPECT_EQ(read_string(c, "text"), "blade:\n  length: 10\n");
  EXPECT_EQ(read_string_attr(c, "analysis"), "sweep");
  EXPECT_EQ(read_string_attr(c, "colibri_version"), COLIBRI_VERSION);

  EXPECT_EQ(f.openGroup("/points").getNumObjs(), 2u);
  expect_point(f, 0, p0);
  expect_point(f, 1, p1);

  H5::Group s = f.openGroup("/sweep");
  EXPECT_EQ(dims_of(s.openDataSet("omega")), (std::vector<hsize_t>{2}));
  EXPECT_EQ(read_doubles(s, "omega"), (std::vector<double>{10.0, 20.0}));
  const char* names[6] = {"frequency", "damping_ratio", "real",
                          "imag",      "spurious_real", "discretization_bound"};
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE(names[k]);
    H5::DataSet d = s.openDataSet(names[k]);
    EXPECT_EQ(dims_of(d), (std::vector<hsize_t>{2, 3}));
    hsize_t maxdims[2] = {0, 0}, dims[2];
    d.getSpace().getSimpleExtentDims(dims, maxdims);
    EXPECT_EQ(maxdims[0], H5S_UNLIMITED);
    EXPECT_EQ(d.getCreatePlist().getLayout(), H5D_CHUNKED);
    const std::vector<double> v = read_doubles(s, names[k]);
    for (int row = 0; row < 2; ++row) {
      const SweepPoint& p = row == 0 ? p0 : p1;
      for (int m = 0; m < 3; ++m) {
        const double x = v[static_cast<std::size_t>(row * 3 + m)];
        if (m >= static_cast<int>(p.modes.size())) {
          EXPECT_TRUE(std::isnan(x)) << "row " << row << " col " << m;
          continue;
        }
        const Mode& mode = p.modes[static_cast<std::size_t>(m)];
        const double expected[6] = {mode.frequency,     mode.damping_ratio,
                                    mode.real,          mode.imag,
                                    mode.spurious_real, 3.0 * std::abs(mode.spurious_real)};
        EXPECT_EQ(x, expected[k]) << "row " << row << " col " << m;
      }
    }
  }
  H5::DataSet dl = s.openDataSet("label");
  EXPECT_EQ(dims_of(dl), (std::vector<hsize_t>{2, 3}));
  H5::StrType lt = dl.getStrType();
  EXPECT_FALSE(lt.isVariableStr());
  ASSERT_EQ(lt.getSize(), 24u);
  std::vector<char> buf(2 * 3 * 24);
  dl.read(buf.data(), lt);
  auto label_at = [&](int row, int col) {
    const char* b = &buf[static_cast<std::size_t>((row * 3 + col) * 24)];
    return std::string(b, strnlen(b, 24));
  };
  EXPECT_EQ(label_at(0, 0), "flap");
  EXPECT_EQ(label_at(0, 1), "lag");
  EXPECT_EQ(label_at(0, 2), "torsion");
  EXPECT_EQ(label_at(1, 0), "flap");
  EXPECT_EQ(label_at(1, 1), "lag");
  EXPECT_EQ(label_at(1, 2), "");
}

// The second point has more modes than the first: the columns grow, row 0 is padded.
TEST(ResultsWriter, SweepColumnsGrowWithLaterPoints) {
  TempFile file("growing.h5");
  {
    ResultsWriter w(file.path(), "c.yaml", "", "sweep");
    w.write_point(make_point(1.0, 2, 1));
    w.write_point(make_point(2.0, 2, 3));
    w.write_point(make_point(3.0, 2, 0));
  }  // destructor closes
  H5::H5File f(file.path(), H5F_ACC_RDONLY);
  H5::Group s = f.openGroup("/sweep");
  EXPECT_EQ(dims_of(s.openDataSet("frequency")), (std::vector<hsize_t>{3, 3}));
  const std::vector<double> v = read_doubles(s, "frequency");
  EXPECT_EQ(v[0], 11.0);
  EXPECT_TRUE(std::isnan(v[1]));
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_EQ(v[3], 12.0);
  EXPECT_EQ(v[4], 22.0);
  EXPECT_EQ(v[5], 32.0);
  for (int m = 6; m < 9; ++m) EXPECT_TRUE(std::isnan(v[static_cast<std::size_t>(m)]));
  EXPECT_EQ(dims_of(f.openDataSet("/points/0002/modes/shape_real")),
            (std::vector<hsize_t>{0, 0, 6}));
}

// After write_point the file on disk is complete: a second handle, and a byte copy taken
// while the writer is still open (what a killed run leaves behind), both hold point 0.
TEST(ResultsWriter, EachPointIsOnDiskBeforeClose) {
  TempFile file("flushed.h5");
  TempFile copy("flushed_copy.h5");
  const SweepPoint p0 = make_point(5.0, 3, 3);
  ResultsWriter w(file.path(), "c.yaml", "text", "sweep");
  w.write_point(p0);
  {
    H5::H5File f(file.path(), H5F_ACC_RDONLY);
    expect_point(f, 0, p0);
    EXPECT_EQ(dims_of(f.openDataSet("/sweep/omega")), (std::vector<hsize_t>{1}));
  }
  fs::copy_file(file.path(), copy.path(), fs::copy_options::overwrite_existing);
  {
    H5::H5File f(copy.path(), H5F_ACC_RDONLY);
    expect_point(f, 0, p0);
    EXPECT_EQ(read_doubles(f.openGroup("/sweep"), "omega"), (std::vector<double>{5.0}));
    EXPECT_EQ(dims_of(f.openDataSet("/sweep/frequency")), (std::vector<hsize_t>{1, 3}));
  }
  w.write_point(make_point(6.0, 3, 3));
  w.close();
  H5::H5File f(file.path(), H5F_ACC_RDONLY);
  EXPECT_EQ(read_doubles(f.openGroup("/sweep"), "omega"), (std::vector<double>{5.0, 6.0}));
}

TEST(ResultsWriter, UnwritablePathThrowsNamingThePath) {
  const std::string path = "/nonexistent_dir/x.h5";
  try {
    ResultsWriter w(path, "c.yaml", "", "eigen");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

TEST(ResultsWriter, InconsistentModeShapesAreRejected) {
  TempFile file("bad_shapes.h5");
  ResultsWriter w(file.path(), "c.yaml", "", "eigen");
  SweepPoint p = make_point(1.0, 3, 2);
  p.modes[1].shape_real.resize(2, 6);
  EXPECT_THROW(w.write_point(p), std::invalid_argument);
  EXPECT_EQ(w.points_written(), 0);
  w.write_point(make_point(1.0, 3, 2));  // nothing half-written: point 0 is still free
  EXPECT_EQ(w.points_written(), 1);
  w.close();
  EXPECT_THROW(w.write_point(p), std::logic_error);
}

Results make_results() {
  Results r;
  r.case_path = "cases/beam.yaml";
  r.case_text = "blade: {}\n";
  r.analysis = "sweep";
  r.points.push_back(make_point(10.0, 2, 3));
  r.points.push_back(make_point(20.0, 2, 2));
  r.points[1].modes[0].damping_ratio = std::nan("");  // non-finite -> null
  return r;
}

TEST(Summary, JsonTextParsesBackWithTheNumbers) {
  const Results r = make_results();
  const nlohmann::json j = nlohmann::json::parse(summary_json_text(r));
  EXPECT_EQ(j.at("case"), "cases/beam.yaml");
  EXPECT_EQ(j.at("analysis"), "sweep");
  EXPECT_EQ(j.at("colibri_version"), COLIBRI_VERSION);
  ASSERT_EQ(j.at("points").size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const SweepPoint& p = r.points[k];
    const nlohmann::json& jp = j.at("points")[k];
    EXPECT_EQ(jp.at("omega").get<double>(), p.omega);
    EXPECT_EQ(jp.at("converged").get<bool>(), p.equilibrium.converged);
    EXPECT_EQ(jp.at("newton_iterations").get<int>(), p.equilibrium.newton_iterations);
    EXPECT_EQ(jp.at("continuation_steps").get<int>(), p.equilibrium.continuation_steps);
    EXPECT_EQ(jp.at("residual_norm").get<double>(), p.equilibrium.residual_norm);
    EXPECT_EQ(jp.at("seconds").get<double>(), p.seconds);
    ASSERT_EQ(jp.at("modes").size(), p.modes.size());
    for (std::size_t m = 0; m < p.modes.size(); ++m) {
      const Mode& mode = p.modes[m];
      const nlohmann::json& jm = jp.at("modes")[m];
      // dump() writes the shortest text that round-trips, so equality is exact.
      EXPECT_EQ(jm.at("frequency_rad_s").get<double>(), mode.frequency);
      EXPECT_DOUBLE_EQ(jm.at("frequency_hz").get<double>(), mode.frequency / (2 * M_PI));
      if (std::isnan(mode.damping_ratio)) {
        EXPECT_TRUE(jm.at("damping_ratio").is_null());
      } else {
        EXPECT_EQ(jm.at("damping_ratio").get<double>(), mode.damping_ratio);
      }
      EXPECT_EQ(jm.at("real").get<double>(), mode.real);
      EXPECT_EQ(jm.at("imag").get<double>(), mode.imag);
      EXPECT_EQ(jm.at("spurious_real").get<double>(), mode.spurious_real);
      EXPECT_EQ(jm.at("discretization_bound").get<double>(), 3.0 * std::abs(mode.spurious_real));
      EXPECT_EQ(jm.at("label"), mode.label);
      EXPECT_EQ(jm.at("share").at("flap").get<double>(), mode.share[0]);
      EXPECT_EQ(jm.at("share").at("lag").get<double>(), mode.share[1]);
      EXPECT_EQ(jm.at("share").at("torsion").get<double>(), mode.share[2]);
      EXPECT_EQ(jm.at("share").at("axial").get<double>(), mode.share[3]);
    }
  }
  EXPECT_EQ(summary_json(r), j);
}

TEST(Summary, WriteJsonFileAndErrors) {
  TempFile file("summary.json");
  const Results r = make_results();
  write_summary_json(r, file.path());
  std::ifstream in(file.path());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j, summary_json(r));
  EXPECT_FALSE(fs::exists(file.path() + ".tmp"));

  const std::string bad = "/nonexistent_dir/summary.json";
  try {
    write_summary_json(r, bad);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(Summary, TableHasOneRowPerMode) {
  const Results r = make_results();
  const std::string t = summary_table(r);
  EXPECT_NE(t.find("cases/beam.yaml"), std::string::npos) << t;
  EXPECT_NE(t.find("point 0: Omega = 10 rad/s"), std::string::npos) << t;
  EXPECT_NE(t.find("point 1: Omega = 20 rad/s"), std::string::npos) << t;
  EXPECT_NE(t.find("NOT CONVERGED"), std::string::npos) << t;
  EXPECT_NE(t.find("torsion"), std::string::npos) << t;
  // Mode 1 of point 0: 20 rad/s = 3.1831 Hz, 2 per rev.
  EXPECT_NE(t.find("20  "), std::string::npos) << t;
  EXPECT_NE(t.find("3.1831 "), std::string::npos) << t;
  std::size_t rows = 0;
  for (std::size_t pos = t.find("\n     "); pos != std::string::npos;
       pos = t.find("\n     ", pos + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, 5u) << t;
}

}  // namespace
}  // namespace colibri
