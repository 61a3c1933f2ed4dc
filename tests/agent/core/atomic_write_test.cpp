#include "coulomb/core/atomic_write.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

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

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct TempDir {
  TempDir() : path(std::filesystem::temp_directory_path() / ("coulomb-aw-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string operator/(const char* name) const { return (path / name).string(); }
  std::filesystem::path path;
};

TEST(AtomicWrite, ASymlinkIsFollowedAndStaysALink) {
  TempDir dir;
  write_file_atomically(dir / "real.txt", "old");
  std::filesystem::create_symlink("real.txt", dir / "link.txt");
  write_file_atomically(dir / "link.txt", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
  EXPECT_EQ(read_all(dir / "real.txt"), "new");
  // A dangling link gets its target created.
  std::filesystem::create_symlink("later.txt", dir / "dangling.txt");
  write_file_atomically(dir / "dangling.txt", "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "dangling.txt"));
  EXPECT_EQ(read_all(dir / "later.txt"), "made");
}

TEST(AtomicWrite, ASecretIsOwnerOnlyEvenOverAStaleTempFile) {
  TempDir d;
  const std::string key = (d.path / "team.key").string();
  write_file_atomically(key, "open\n");  // 0644 less the umask
  const std::string stale = key + ".tmp." + std::to_string(::getpid());
  { std::ofstream(stale) << "a stale temp, readable by all"; }
  ::chmod(stale.c_str(), 0644);
  write_file_atomically(key, "secret\n", 0600);
  struct stat st{};
  ASSERT_EQ(::stat(key.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 077, 0u);
  std::ifstream in(key);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "secret");
  EXPECT_FALSE(std::filesystem::exists(stale));
}

TEST(AtomicWrite, AFifoIsWrittenThroughNotReplacedByAFile) {
  TempDir dir;
  const std::string fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_all(fifo); });
  write_file_atomically(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(AtomicWrite, ADeviceIsWrittenThroughAndADirectoryRefused) {
  write_file_atomically("/dev/null", "discarded");
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));  // still the device
  EXPECT_FALSE(resolve_output_path("/dev/null").atomic);
  TempDir dir;
  try {
    write_file_atomically(dir.path.string(), "data");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST(AtomicWrite, AStreamedFileIsCommittedOverTheTargetWhole) {
  const TempDir dir;
  const std::string target = dir / "log.jsonl", temp = dir / "log.jsonl.partial";
  write_file_atomically(target, "the old log\n");
  std::ofstream(temp) << "line 1\nline 2\n";
  commit_streamed_file(temp, target);
  EXPECT_EQ(read_all(target), "line 1\nline 2\n");
  EXPECT_FALSE(std::filesystem::exists(temp));
  // A temp file that is not there: the error names the target, which keeps what it had.
  try {
    commit_streamed_file(temp, target);
    ADD_FAILURE() << "committed a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_all(target), "line 1\nline 2\n");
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
