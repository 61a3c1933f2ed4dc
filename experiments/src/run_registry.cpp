#include "run_registry.h"

#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace coulomb {
namespace {

// Long enough for any writer's one-row transaction on a loaded machine; a writer that waits
// longer reports it rather than hanging the run.
constexpr int kBusyTimeoutMs = 10000;

constexpr const char* kSchema = R"sql(
CREATE TABLE runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  kind TEXT NOT NULL,
  experiment TEXT NOT NULL,
  experiment_sha256 TEXT NOT NULL,
  git_commit TEXT NOT NULL,
  command_line TEXT NOT NULL,
  seeds TEXT NOT NULL,
  folder TEXT NOT NULL,
  started_at TEXT NOT NULL,
  ended_at TEXT NOT NULL DEFAULT '',
  status TEXT NOT NULL,
  headline TEXT NOT NULL DEFAULT '{}',
  host TEXT NOT NULL,
  pid INTEGER NOT NULL,
  boot_id TEXT NOT NULL,
  pid_start INTEGER NOT NULL
);
CREATE INDEX runs_by_status ON runs(status);
)sql";

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  gmtime_r(&now, &t);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &t);
  return buf;
}

// This boot of this machine, and when a process started within it (clock ticks since boot,
// /proc/PID/stat field 22): a pid alone is reused, after a reboot or by another process.
std::string boot_id() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(in, id);
  return id;
}

std::int64_t process_start(std::int64_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  std::getline(in, stat);
  // The command name (field 2) is in parentheses and may hold spaces: count from after it.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22 && fields >> field; ++i)
    if (i == 22) return std::strtoll(field.c_str(), nullptr, 10);
  return -1;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

// One prepared statement, finalized however the scope ends.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& text(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& integer(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  // True while rows come; throws for an error (a lock held past the busy timeout among them).
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail("step");
  }
  std::string column_text(int i) const {
    const unsigned char* t = sqlite3_column_text(stmt_, i);
    return t == nullptr ? "" : reinterpret_cast<const char*>(t);
  }
  std::int64_t column_int(int i) const { return sqlite3_column_int64(stmt_, i); }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(path_ + ": registry " + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_{nullptr};
  std::string path_;
};

void exec(sqlite3* db, const char* sql, const std::string& path) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message != nullptr ? message : sqlite3_errmsg(db);
    sqlite3_free(message);
    throw std::runtime_error(path + ": registry: " + why);
  }
}

RunEntry read_entry(const Statement& s) {
  RunEntry e;
  e.id = s.column_int(0);
  e.start.kind = s.column_text(1);
  e.start.experiment = s.column_text(2);
  e.start.experiment_hash = s.column_text(3);
  e.start.git_commit = s.column_text(4);
  e.start.command_line = s.column_text(5);
  e.start.seeds = s.column_text(6);
  e.start.folder = s.column_text(7);
  e.started_at = s.column_text(8);
  e.ended_at = s.column_text(9);
  e.status = run_status_from_name(s.column_text(10)).value_or(RunStatus::Failed);
  e.headline = nlohmann::json::parse(s.column_text(11), nullptr, false);
  if (e.headline.is_discarded() || !e.headline.is_object()) e.headline = nlohmann::json::object();
  e.host = s.column_text(12);
  e.pid = s.column_int(13);
  return e;
}

constexpr const char* kColumns =
    "id, kind, experiment, experiment_sha256, git_commit, command_line, seeds, folder, started_at, ended_at, status, "
    "headline, host, pid";

}  // namespace

const char* run_status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Finished: return "finished";
    case RunStatus::Failed: return "failed";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "failed";
}

std::optional<RunStatus> run_status_from_name(const std::string& name) {
  for (RunStatus s : {RunStatus::Running, RunStatus::Finished, RunStatus::Failed, RunStatus::Interrupted})
    if (name == run_status_name(s)) return s;
  return std::nullopt;
}

RunRegistry::RunRegistry(const std::string& path, Access access) : path_(path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) throw std::runtime_error(path + ": the registry is not a regular file");
  if (access == Access::ReadExisting && !fs::exists(st)) throw std::runtime_error(path + ": no registry here (nothing has run)");
  if (access == Access::Record) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
  }
  const int flags = access == Access::Record ? SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOFOLLOW
                                             : SQLITE_OPEN_READWRITE | SQLITE_OPEN_NOFOLLOW;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string why = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error(path + ": cannot open the registry: " + why);
  }
  try {
    sqlite3_busy_timeout(db_, kBusyTimeoutMs);
    // The schema is created by whichever writer comes first, inside one write transaction;
    // a file that is not a registry is refused before anything in it changes.
    exec(db_, access == Access::Record ? "BEGIN IMMEDIATE" : "BEGIN", path_);
    try {
      Statement version(db_, "PRAGMA user_version", path_);
      version.step();
      const std::int64_t v = version.column_int(0);
      if (v == 0) {
        Statement tables(db_, "SELECT count(*) FROM sqlite_master", path_);
        tables.step();
        if (tables.column_int(0) != 0) throw std::runtime_error(path_ + ": not a coulomb registry (it holds other tables)");
        if (access == Access::ReadExisting) throw std::runtime_error(path_ + ": not a coulomb registry (empty)");
        exec(db_, kSchema, path_);
        exec(db_, ("PRAGMA user_version = " + std::to_string(kRegistryFormatVersion)).c_str(), path_);
      } else if (v != kRegistryFormatVersion) {
        throw std::runtime_error(path_ + ": registry format " + std::to_string(v) + " (this coulomb reads " +
                                 std::to_string(kRegistryFormatVersion) + ")");
      }
      exec(db_, "COMMIT", path_);
    } catch (...) {
      sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
      throw;
    }
    // WAL lets readers go on while one process writes. It needs the file on a local disk: on a
    // network share SQLite's locks do not hold (README).
    if (access == Access::Record) exec(db_, "PRAGMA journal_mode=WAL", path_);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

RunRegistry::~RunRegistry() { sqlite3_close(db_); }

std::int64_t RunRegistry::begin(const RunStart& r) {
  Statement s(db_,
              "INSERT INTO runs (kind, experiment, experiment_sha256, git_commit, command_line, seeds, folder, started_at, "
              "status, host, pid, boot_id, pid_start) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, 'running', ?9, ?10, ?11, ?12)",
              path_);
  s.text(1, r.kind).text(2, r.experiment).text(3, r.experiment_hash).text(4, r.git_commit).text(5, r.command_line);
  s.text(6, r.seeds).text(7, r.folder).text(8, utc_now()).text(9, host_name()).integer(10, ::getpid());
  s.text(11, boot_id()).integer(12, process_start(::getpid()));
  s.step();
  return sqlite3_last_insert_rowid(db_);
}

void RunRegistry::finish(std::int64_t id, RunStatus status, const nlohmann::json& headline, const std::string& folder) {
  Statement s(db_,
              "UPDATE runs SET status = ?1, ended_at = ?2, headline = ?3, folder = CASE WHEN ?5 = '' THEN folder ELSE ?5 END "
              "WHERE id = ?4",
              path_);
  s.text(1, run_status_name(status)).text(2, utc_now());
  s.text(3, headline.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)).integer(4, id).text(5, folder);
  s.step();
}

RegisteredRun::RegisteredRun(const std::optional<std::string>& path, const RunStart& start, std::ostream& err) : err_(err) {
  if (!path) return;
  try {
    registry_ = std::make_unique<RunRegistry>(*path);
    id_ = registry_->begin(start);
  } catch (const std::exception& e) {
    warn(e);
  }
}

void RegisteredRun::folder(const std::string& folder) {
  if (!registry_) return;
  try {
    registry_->set_folder(id_, folder);
  } catch (const std::exception& e) {
    warn(e);
  }
}

void RegisteredRun::discard() {
  if (!registry_) return;
  done_ = true;
  try {
    registry_->discard(id_);
  } catch (const std::exception& e) {
    warn(e);
  }
}

RegisteredRun::~RegisteredRun() {
  if (!registry_ || done_) return;
  try {
    registry_->finish(id_, RunStatus::Failed, nlohmann::json::object());
  } catch (const std::exception& e) {
    warn(e);
  }
}

void RegisteredRun::finished(const nlohmann::json& headline, const std::string& folder) {
  end(RunStatus::Finished, headline, folder);
}

void RegisteredRun::interrupted(const nlohmann::json& headline, const std::string& folder) {
  end(RunStatus::Interrupted, headline, folder);
}

void RegisteredRun::end(RunStatus status, const nlohmann::json& headline, const std::string& folder) {
  if (!registry_) return;
  done_ = true;
  try {
    registry_->finish(id_, status, headline, folder);
  } catch (const std::exception& e) {
    warn(e);
  }
}

void RegisteredRun::warn(const std::exception& e) {
  err_ << "coulomb: warning: " << (id_ == 0 ? "the run is not recorded: " : "the run's row is not kept up to date: ")
       << e.what() << "\n";
  registry_.reset();
}

std::string joined_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.empty() || a.find_first_of(" \t'\"") != std::string::npos) {
      std::string quoted = "'";
      for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = quoted + "'";
    }
    line += (i == 0 ? "" : " ") + a;
  }
  return line;
}

void RunRegistry::set_folder(std::int64_t id, const std::string& folder) {
  Statement s(db_, "UPDATE runs SET folder = ?1 WHERE id = ?2", path_);
  s.text(1, folder).integer(2, id);
  s.step();
}

void RunRegistry::discard(std::int64_t id) {
  Statement s(db_, "DELETE FROM runs WHERE id = ?1", path_);
  s.integer(1, id);
  s.step();
}

// A run of this host is gone when this machine has booted since, or its pid is free, or the
// pid now belongs to a process that started at another time. Runs of other hosts are theirs
// to judge. Best effort: a registry that cannot be written now is listed as it stands.
void RunRegistry::mark_lost_runs_interrupted() {
  try {
    std::vector<std::int64_t> lost;
    {
      Statement s(db_, "SELECT id, pid, boot_id, pid_start FROM runs WHERE status = 'running' AND host = ?1", path_);
      s.text(1, host_name());
      const std::string boot = boot_id();
      while (s.step()) {
        const std::int64_t pid = s.column_int(1);
        const bool rebooted = s.column_text(2) != boot;
        const bool gone = pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH);
        // A start time that cannot be read (/proc hidden) does not count against a run.
        const std::int64_t started = gone || rebooted ? -1 : process_start(pid);
        const bool other_process = started >= 0 && s.column_int(3) >= 0 && started != s.column_int(3);
        if (rebooted || gone || other_process) lost.push_back(s.column_int(0));
      }
    }
    for (std::int64_t id : lost) {
      Statement u(db_, "UPDATE runs SET status = 'interrupted', ended_at = ?1 WHERE id = ?2 AND status = 'running'", path_);
      u.text(1, utc_now()).integer(2, id);
      u.step();
    }
  } catch (const std::runtime_error&) {
  }
}

std::vector<RunEntry> RunRegistry::list(const RunFilter& f) {
  mark_lost_runs_interrupted();
  const std::string sql = std::string("SELECT ") + kColumns +
                          " FROM runs WHERE (?1 = '' OR instr(experiment, ?1) > 0) AND (?2 = '' OR status = ?2)"
                          " AND (?3 = '' OR kind = ?3) ORDER BY id";
  Statement s(db_, sql.c_str(), path_);
  s.text(1, f.experiment).text(2, f.status ? run_status_name(*f.status) : "").text(3, f.kind);
  std::vector<RunEntry> out;
  while (s.step()) out.push_back(read_entry(s));
  return out;
}

std::optional<RunEntry> RunRegistry::find(std::int64_t id) {
  mark_lost_runs_interrupted();
  const std::string sql = std::string("SELECT ") + kColumns + " FROM runs WHERE id = ?1";
  Statement s(db_, sql.c_str(), path_);
  s.integer(1, id);
  if (!s.step()) return std::nullopt;
  return read_entry(s);
}

std::optional<std::string> registry_path(const std::string& results_dir) {
  if (const char* env = std::getenv("COULOMB_REGISTRY")) {
    const std::string p = env;
    if (p.empty() || p == "off") return std::nullopt;
    return p;
  }
  return (results_dir.empty() ? std::string("results") : results_dir) + "/registry.sqlite";
}

nlohmann::json runs_to_json(const std::vector<RunEntry>& runs) {
  nlohmann::json a = nlohmann::json::array();
  for (const RunEntry& r : runs) {
    a.push_back({{"id", r.id},
                 {"kind", r.start.kind},
                 {"experiment", r.start.experiment},
                 {"experiment_sha256", r.start.experiment_hash},
                 {"git_commit", r.start.git_commit},
                 {"command_line", r.start.command_line},
                 {"seeds", r.start.seeds},
                 {"folder", r.start.folder},
                 {"started_at", r.started_at},
                 {"ended_at", r.ended_at},
                 {"status", run_status_name(r.status)},
                 {"headline", r.headline},
                 {"host", r.host},
                 {"pid", r.pid}});
  }
  return a;
}

namespace {
// A headline on one line: "score 2:1", "mean +0.275 [+0.125, +0.425]".
std::string headline_text(const nlohmann::json& h) {
  if (h.contains("summary") && h["summary"].is_string()) return h["summary"].get<std::string>();
  return h.empty() ? "" : h.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}
}  // namespace

std::string format_runs(const std::vector<RunEntry>& runs) {
  std::ostringstream out;
  out << "id  kind      status       started               experiment / teams  ->  headline\n";
  for (const RunEntry& r : runs) {
    char head[96];
    std::snprintf(head, sizeof head, "%-3lld %-9s %-12s %-21s ", static_cast<long long>(r.id), r.start.kind.c_str(),
                  run_status_name(r.status), r.started_at.c_str());
    out << head << r.start.experiment;
    const std::string h = headline_text(r.headline);
    if (!h.empty()) out << "  ->  " << h;
    out << "\n";
  }
  if (runs.empty()) out << "(no runs)\n";
  return out.str();
}

std::string format_run(const RunEntry& r) {
  std::ostringstream out;
  out << "run " << r.id << " (" << r.start.kind << "), " << run_status_name(r.status) << "\n"
      << "  experiment     " << r.start.experiment << "\n";
  if (!r.start.experiment_hash.empty()) out << "  its sha256     " << r.start.experiment_hash << "\n";
  out << "  git commit     " << r.start.git_commit << "\n"
      << "  command        " << r.start.command_line << "\n"
      << "  seeds          " << r.start.seeds << "\n"
      << "  folder         " << (r.start.folder.empty() ? "-" : r.start.folder) << "\n"
      << "  started        " << r.started_at << "\n"
      << "  ended          " << (r.ended_at.empty() ? "-" : r.ended_at) << "\n"
      << "  host, pid      " << r.host << ", " << r.pid << "\n"
      << "  headline       " << r.headline.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return out.str();
}

}  // namespace coulomb
