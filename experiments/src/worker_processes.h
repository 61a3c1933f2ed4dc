#pragma once
// Independent tasks in forked worker processes, each on a core of its own with nothing shared:
// the way `--jobs` spreads work that is not a plain match (parallel_matches.h does matches).
#include <functional>
#include <string>
#include <vector>

namespace coulomb {

// Runs task(0) .. task(count - 1) in `jobs` processes (in this one when jobs <= 1) and returns
// their results in task order. A result travels through a file in `work_dir` (created if
// missing), written atomically by its worker. Throws std::runtime_error naming the first task
// that failed (its worker prints why on stderr).
std::vector<std::string> run_in_worker_processes(int count, int jobs, const std::string& work_dir,
                                                 const std::function<std::string(int)>& task);

}  // namespace coulomb
