#include "worker_processes.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace coulomb {
namespace {

std::string work_dir() {
  return (std::filesystem::temp_directory_path() / ("coulomb-workers-" + std::to_string(::getpid()))).string();
}

TEST(WorkerProcesses, ResultsComeBackInTaskOrderWhateverTheJobs) {
  auto task = [](int i) { return std::string(static_cast<std::size_t>(i) * 1000 + 1, static_cast<char>('a' + i % 26)) + "|" + std::to_string(::getpid()); };
  const std::vector<std::string> alone = run_in_worker_processes(7, 1, work_dir(), task);
  const std::vector<std::string> forked = run_in_worker_processes(7, 3, work_dir(), task);
  ASSERT_EQ(alone.size(), 7u);
  ASSERT_EQ(forked.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    const auto bar = static_cast<std::size_t>(i) * 1000 + 1;
    EXPECT_EQ(forked[static_cast<std::size_t>(i)].substr(0, bar), alone[static_cast<std::size_t>(i)].substr(0, bar));
    EXPECT_NE(forked[static_cast<std::size_t>(i)].substr(bar + 1), std::to_string(::getpid()));  // run elsewhere
  }
  EXPECT_FALSE(std::filesystem::exists(work_dir()));  // nothing left behind
}

TEST(WorkerProcesses, AFailedTaskFailsTheRun) {
  auto task = [](int i) -> std::string {
    if (i == 2) throw std::runtime_error("task two broke");
    return "fine";
  };
  EXPECT_THROW(run_in_worker_processes(4, 2, work_dir(), task), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(work_dir()));  // the other tasks' results are gone too
  EXPECT_THROW(run_in_worker_processes(4, 1, work_dir(), task), std::runtime_error);
}

}  // namespace
}  // namespace coulomb
