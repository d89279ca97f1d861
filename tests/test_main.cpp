// Test main: GoogleTest first (it strips --gtest_* flags), then the solver libraries once per
// process, started as the program starts them (analysis/solver_runtime.hpp: a lone process
// sets the cheap Open MPI singleton settings, 0.04 s instead of 0.25 s per test binary).
#include <gtest/gtest.h>

#include "analysis/solver_runtime.hpp"

namespace {
class SolverEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { colibri::start_solver_runtime(); }
  void TearDown() override { colibri::stop_solver_runtime(); }
};
}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new SolverEnvironment);
  return RUN_ALL_TESTS();
}
