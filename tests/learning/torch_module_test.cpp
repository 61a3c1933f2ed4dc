// The LibTorch module (learning/src/torch_module.h): opened with the first learner that needs
// it, so a program that never learns with LibTorch never pays its start-up.
#include "torch_module.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "coulomb/learning/critic.h"

namespace coulomb {
namespace {

bool libtorch_is_mapped() {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line))
    if (line.find("libtorch_cpu") != std::string::npos) return true;
  return false;
}

TEST(TorchModule, LibTorchIsLoadedOnlyWhenTheFirstLearnerNeedsIt) {
  // A fresh process (threadsafe death tests re-execute the binary): earlier tests in this one
  // may have opened the module already.
  const std::string style = GTEST_FLAG_GET(death_test_style);
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        if (libtorch_is_mapped()) std::_Exit(1);
        const Critic critic(3, 0, 7);
        std::_Exit(libtorch_is_mapped() && critic.value({1.0, 0.0, 0.0}) == 0.0 ? 0 : 2);
      },
      ::testing::ExitedWithCode(0), "");
  GTEST_FLAG_SET(death_test_style, style);
}

TEST(TorchModule, IsLookedForBesideTheInstalledProgramThenInTheBuildTree) {
  const std::vector<std::string> paths = torch_module::search_path();
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_NE(paths.front().find("/coulomb/libcoulomb_torch.so"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_regular_file(paths.back()));
  EXPECT_NE(torch_module::api().field_loss, nullptr);  // the build tree's module opens
}

}  // namespace
}  // namespace coulomb
