#include "worker_processes.h"

#include <sys/wait.h>
#include <csignal>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"

namespace coulomb {
namespace {

std::string result_path(const std::string& dir, int task) { return dir + "/task-" + std::to_string(task) + ".result"; }

}  // namespace

std::vector<std::string> run_in_worker_processes(int count, int jobs, const std::string& work_dir,
                                                 const std::function<std::string(int)>& task) {
  std::vector<std::string> out(static_cast<std::size_t>(std::max(count, 0)));
  if (jobs <= 1 || count <= 1) {
    for (int i = 0; i < count; ++i) out[static_cast<std::size_t>(i)] = task(i);
    return out;
  }
  std::filesystem::create_directories(work_dir);
  for (int i = 0; i < count; ++i) std::filesystem::remove(result_path(work_dir, i));
  std::vector<pid_t> workers;
  auto reap = [&workers] {
    bool failed = false;
    for (const pid_t w : workers) {
      int status = 0;
      pid_t done;
      while ((done = waitpid(w, &status, 0)) < 0 && errno == EINTR) {
      }
      failed = failed || done != w || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
    }
    return failed;
  };
  auto clean = [&] {
    for (int i = 0; i < count; ++i) std::filesystem::remove(result_path(work_dir, i));
    std::error_code ignored;
    std::filesystem::remove(work_dir, ignored);  // only if empty: someone else's files stay
  };
  const int n = std::min(jobs, count);
  std::fflush(nullptr);  // nothing buffered is written twice
  for (int j = 0; j < n; ++j) {
    const pid_t pid = fork();
    if (pid < 0) {  // the workers already started are stopped, and leave nothing behind
      for (const pid_t w : workers) kill(w, SIGTERM);
      reap();
      clean();
      throw std::runtime_error("cannot fork a worker process");
    }
    if (pid == 0) {
      int status = 0;
      try {
        for (int i = j; i < count; i += n) write_file_atomically(result_path(work_dir, i), task(i));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "coulomb: worker: %s\n", e.what());
        status = 2;
      } catch (...) {  // nothing may unwind into the parent's copy of the program
        std::fprintf(stderr, "coulomb: worker: an unknown exception\n");
        status = 2;
      }
      std::fflush(nullptr);
      _exit(status);
    }
    workers.push_back(pid);
  }
  const bool failed = reap();
  int missing = -1;
  for (int i = 0; i < count && missing < 0; ++i) {
    std::ifstream in(result_path(work_dir, i), std::ios::binary);
    if (!in) missing = i;
    else out[static_cast<std::size_t>(i)].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  clean();
  if (missing >= 0) throw std::runtime_error("worker task " + std::to_string(missing) + " failed" + (failed ? "" : " without a result"));
  if (failed) throw std::runtime_error("a worker process failed");
  return out;
}

}  // namespace coulomb
