#pragma once
// `coulomb replay LOG --html OUT.html`: one self-contained page (no network) to watch a match.
#include <string>

namespace coulomb {

// Reads a replay log and writes the page to `html_path` as it reads (a long match is never
// held whole), committed atomically over a regular file: a bad record (ConfigError naming the
// log and line) or a failed write leaves nothing half-written.
void write_replay_html(const std::string& log_path, const std::string& html_path);

}  // namespace coulomb
