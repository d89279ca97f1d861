// Test main: GoogleTest first (it strips --gtest_* flags), then SLEPc once per process.
#include <gtest/gtest.h>
#include <slepcsys.h>

namespace {
class SlepcEnvironment : public ::testing::Environment {
 public:
  SlepcEnvironment(int* argc, char*** argv) : argc_(argc), argv_(argv) {}
  void SetUp() override { SlepcInitialize(argc_, argv_, nullptr, nullptr); }
  void TearDown() override { SlepcFinalize(); }

 private:
  int* argc_;
  char*** argv_;
};
}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new SlepcEnvironment(&argc, &argv));
  return RUN_ALL_TESTS();
}
