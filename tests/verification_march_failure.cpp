// A time march whose Newton finally gives up (a tip load of 1e12 N on a 10 m blade, switched
// on at t = 0.1 s and met by the step to 0.11 s) stops with a status naming the time and the
// node, keeps the records computed before, and its HDF5 history file closes cleanly.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "analysis/time_march.hpp"
#include "beam_cases.hpp"
#include "io/history_writer.hpp"

using namespace colibri;

TEST(MarchFailure, StopsWithAStatusAndClosesTheFile) {
  CaseSpec spec = test::uniform_case(test::ten_metre_blade(4));
  spec.analysis = "march";
  spec.speed.omega = 12.0;
  spec.march.t_end = 1.0;
  spec.march.dt = 0.01;
  LoadSpec blow;
  blow.r = 10.0;
  blow.force = Vec3(0.0, 0.0, 1e12);
  blow.history.type = "pulse";
  blow.history.t_on = 0.1;
  blow.history.t_off = 1.0;
  spec.loads.push_back(blow);
  const std::string path =
      (std::filesystem::temp_directory_path() / "colibri_march_failure_test.h5").string();
  std::unique_ptr<HistoryWriter> writer;
  const MarchSummary s = run_march(
      spec,
      [&](const std::vector<std::vector<int>>& nodes, const std::vector<std::string>&) {
        writer = std::make_unique<HistoryWriter>(path, "<test>", "", nodes, 3);
      },
      [&](const TimeRecord& r, int, int) { writer->append(r); });
  writer->close();
  ASSERT_FALSE(s.completed);
  std::printf("status: %s\n", s.message.c_str());
  EXPECT_NE(s.message.find("t = 0.11 s"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("blade1.node"), std::string::npos) << s.message;
  EXPECT_EQ(s.steps, 10);  // t = 0.01 .. 0.10 were computed (0.1 reached just below t_on)
  H5::H5File file(path, H5F_ACC_RDONLY);
  const H5::DataSet time = file.openDataSet("/history/time");
  hsize_t dims[1];
  time.getSpace().getSimpleExtentDims(dims);
  EXPECT_EQ(dims[0], 11u);  // t = 0 and the 10 steps: all on disk after close
  std::remove(path.c_str());
  std::remove(HistoryWriter::xdmf_path_for(path).c_str());
}
