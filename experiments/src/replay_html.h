#pragma once
// `coulomb replay LOG --html OUT.html`: one self-contained page (no network) to watch a match.
#include <string>

namespace coulomb {

// Reads a replay log and returns the page; throws ConfigError naming the log and line of any
// line that is not a replay record.
std::string replay_html(const std::string& log_path);

}  // namespace coulomb
