#include "coulomb/core/atomic_write.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace coulomb {
namespace {

TEST(AtomicWrite, ReplacesTheFileWholeAndLeavesNoTempFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("coulomb-aw-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "f.txt").string();
  write_file_atomically(path, "first");
  write_file_atomically(path, "second, longer");
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "second, longer");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, FailsClearlyWhenTheFolderIsMissing) {
  try {
    write_file_atomically("/nonexistent-dir/x.txt", "data");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.txt"), std::string::npos);
  }
}

}  // namespace
}  // namespace coulomb
