#pragma once
// Runs a helper program (gnuplot, git) without a shell: the arguments go to execvp as they are,
// so no file name, experiment name or path can become a command.
#include <string>
#include <vector>

namespace coulomb {

// The program's exit status, or -1 when it could not be started. `working_dir` (if not
// empty) is the child's current folder; its output goes to /dev/null.
int run_program(const std::vector<std::string>& argv, const std::string& working_dir = "");

// The program's standard output (at most `limit` bytes) when it exits with status 0; else "".
std::string program_output(const std::vector<std::string>& argv, std::size_t limit = 4096);

// `git rev-parse HEAD` in the current folder, or "unknown" outside a checkout.
std::string current_git_commit();

}  // namespace coulomb
