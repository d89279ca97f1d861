// Files for tests: read one whole, and write a case or table into a directory of the running
// test's own (so that tests never see each other's files).
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace colibri::test {

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `text` to `name` in TempDir()/`suite`/<the running test's name>; returns its path.
inline std::string write_test_file(const std::string& suite, const std::string& name,
                                   const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / suite /
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name();
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

}  // namespace colibri::test
