#include "run_program.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

namespace coulomb {
namespace {

std::vector<char*> c_argv(const std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (const std::string& a : argv) out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// In the child: stdout to `out` (or /dev/null), stderr and stdin to /dev/null, then exec.
[[noreturn]] void exec_child(const std::vector<std::string>& argv, const std::string& working_dir, int out) {
  const int null = ::open("/dev/null", O_RDWR);
  if (null >= 0) {
    ::dup2(null, STDIN_FILENO);
    ::dup2(out >= 0 ? out : null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
  }
  if (!working_dir.empty() && ::chdir(working_dir.c_str()) != 0) ::_exit(127);
  std::vector<char*> args = c_argv(argv);
  ::execvp(args[0], args.data());
  ::_exit(127);  // not found: the parent sees status 127
}

}  // namespace

int run_program(const std::vector<std::string>& argv, const std::string& working_dir) {
  if (argv.empty()) return -1;
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) exec_child(argv, working_dir, -1);
  return wait_for(pid);
}

std::string program_output(const std::vector<std::string>& argv, std::size_t limit) {
  if (argv.empty()) return "";
  int fds[2];
  if (::pipe(fds) != 0) return "";
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return "";
  }
  if (pid == 0) {
    ::close(fds[0]);
    exec_child(argv, "", fds[1]);
  }
  ::close(fds[1]);
  std::string out;
  char buf[512];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (out.size() < limit) out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (out.size() > limit) out.resize(limit);
  return wait_for(pid) == 0 ? out : "";
}

std::string current_git_commit() {
  std::string s = program_output({"git", "rev-parse", "HEAD"}, 64);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

}  // namespace coulomb
