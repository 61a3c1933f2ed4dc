#pragma once
// The run registry (results/registry.sqlite, SQLite): one row for every train, evaluate and
// match --log, written when the run starts and again when it ends. Several writers at once
// (jobs, ranks, two shells) are safe: WAL mode, one short transaction per write, and a busy
// timeout instead of an error while another writer holds the lock.
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

struct sqlite3;

namespace coulomb {

constexpr int kRegistryFormatVersion = 1;  // PRAGMA user_version of the registry's schema

enum class RunStatus { Running, Finished, Failed, Interrupted };
const char* run_status_name(RunStatus s);  // "running", ...
std::optional<RunStatus> run_status_from_name(const std::string& name);

struct RunStart {
  std::string kind;             // train, evaluate, match
  std::string experiment;       // the experiment file (train), else the teams played
  std::string experiment_hash;  // SHA-256 of that file, "" when it is not one file
  std::string git_commit;
  std::string command_line;
  std::string seeds;            // as the command names them ("100000..100009", "7")
  std::string folder;           // where its files went ("" when none)
};

struct RunEntry {
  std::int64_t id{0};
  RunStart start;
  std::string started_at, ended_at;  // UTC, ISO 8601; ended_at "" while running
  RunStatus status{RunStatus::Running};
  nlohmann::json headline;  // the figures the run ended with (an object, empty while running)
  std::string host;
  std::int64_t pid{0};
};

struct RunFilter {
  std::string experiment;  // a substring of the experiment field; "" any
  std::optional<RunStatus> status;
  std::string kind;  // "" any
};

class RunRegistry {
 public:
  // Record: opens `path` to record runs, creating the file and its schema (and its folder)
  // if it does not exist. ReadExisting: `coulomb runs`, which never creates one. Throws
  // std::runtime_error naming the file for a file that is not a registry (another schema
  // version, not SQLite, not a regular file), leaving it as it was.
  enum class Access { Record, ReadExisting };
  explicit RunRegistry(const std::string& path, Access access = Access::Record);
  RunRegistry(const RunRegistry&) = delete;
  RunRegistry& operator=(const RunRegistry&) = delete;
  ~RunRegistry();

  std::int64_t begin(const RunStart& start);
  // `folder`: where the run's files went, when that is known only now ("" keeps the start's).
  void finish(std::int64_t id, RunStatus status, const nlohmann::json& headline, const std::string& folder = "");
  void set_folder(std::int64_t id, const std::string& folder);
  void discard(std::int64_t id);  // a run refused for bad input leaves no row
  // Runs listed as running whose process is gone from this host (by boot, pid and the pid's
  // start time) are marked interrupted first, where the file can be written.
  std::vector<RunEntry> list(const RunFilter& filter);
  std::optional<RunEntry> find(std::int64_t id);
  const std::string& path() const { return path_; }

 private:
  void mark_lost_runs_interrupted();
  std::string path_;
  sqlite3* db_{nullptr};
};

// One command's row, for main: opened and begun at construction, failed unless finished.
// The registry is the run's record, not the run: a registry that cannot be written costs a
// warning on `err`, never the run.
class RegisteredRun {
 public:
  RegisteredRun(const std::optional<std::string>& path, const RunStart& start, std::ostream& err);
  RegisteredRun(const RegisteredRun&) = delete;
  RegisteredRun& operator=(const RegisteredRun&) = delete;
  ~RegisteredRun();
  void finished(const nlohmann::json& headline, const std::string& folder = "");
  // Stopped on request before its end (train --stop-after): resumable.
  void interrupted(const nlohmann::json& headline, const std::string& folder = "");
  // The run's folder, as soon as it exists (a run killed later can be found and resumed).
  void folder(const std::string& folder);
  // The command refused its input after the row was written: the row goes again.
  void discard();

 private:
  void end(RunStatus status, const nlohmann::json& headline, const std::string& folder);
  void warn(const std::exception& e);
  std::unique_ptr<RunRegistry> registry_;
  std::int64_t id_{0};
  bool done_{false};
  std::ostream& err_;
};

// The command line as one string, each argument quoted when it holds a space or a quote.
std::string joined_command_line(int argc, char** argv);

// The registry a command writes to: $COULOMB_REGISTRY when set (the empty string or "off":
// none), else `results_dir`/registry.sqlite.
std::optional<std::string> registry_path(const std::string& results_dir = "results");

// One row per run, newest last, as `coulomb runs` prints them; or the JSON array.
std::string format_runs(const std::vector<RunEntry>& runs);
nlohmann::json runs_to_json(const std::vector<RunEntry>& runs);
std::string format_run(const RunEntry& run);  // `coulomb runs show ID`

}  // namespace coulomb
