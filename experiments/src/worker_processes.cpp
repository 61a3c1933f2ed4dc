#include "worker_processes.h"

#include <sys/wait.h>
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
  const int n = std::min(jobs, count);
  std::fflush(nullptr);  // nothing buffered is written twice
  for (int j = 0; j < n; ++j) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot fork a worker process");
    if (pid == 0) {
      int status = 0;
      try {
        for (int i = j; i < count; i += n) write_file_atomically(result_path(work_dir, i), task(i));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "coulomb: worker: %s\n", e.what());
        status = 2;
      }
      std::fflush(nullptr);
      _exit(status);
    }
    workers.push_back(pid);
  }
  bool failed = false;
  for (const pid_t w : workers) {
    int status = 0;
    pid_t done;
    while ((done = waitpid(w, &status, 0)) < 0 && errno == EINTR) {
    }
    failed = failed || done != w || !WIFEXITED(status) || WEXITSTATUS(status) != 0;
  }
  for (int i = 0; i < count; ++i) {
    std::ifstream in(result_path(work_dir, i), std::ios::binary);
    if (!in) throw std::runtime_error("worker task " + std::to_string(i) + " failed" + (failed ? "" : " without a result"));
    out[static_cast<std::size_t>(i)].assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    in.close();
    std::filesystem::remove(result_path(work_dir, i));
  }
  if (failed) throw std::runtime_error("a worker process failed");
  std::error_code ignored;
  std::filesystem::remove(work_dir, ignored);  // only if empty: someone else's files stay
  return out;
}

}  // namespace coulomb
