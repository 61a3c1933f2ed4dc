// The run registry: rows as runs start and end, filters, lost runs, and several writers at once.
#include "run_registry.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace coulomb {
namespace {

namespace fs = std::filesystem;

class RunRegistryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = ::testing::TempDir() + "/coulomb-registry-" + std::to_string(getpid()) + "-" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path() const { return dir + "/results/registry.sqlite"; }
  static std::string pragma(sqlite3* db, const std::string& name) {
    sqlite3_stmt* s = nullptr;
    std::string value;
    if (sqlite3_prepare_v2(db, ("PRAGMA " + name).c_str(), -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
      value = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
    sqlite3_finalize(s);
    return value;
  }
  static std::string bytes_of(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static RunStart start(const std::string& kind, const std::string& experiment) {
    return RunStart{kind, experiment, "abc", "deadbeef", "coulomb " + kind, "1..5", ""};
  }
  std::string dir;
};

TEST_F(RunRegistryTest, ARunIsRunningUntilItEndsWithItsHeadline) {
  RunRegistry r(path());  // creates the folder and the schema
  const std::int64_t id = r.begin(start("evaluate", "a.xml vs b.xml"));
  auto run = r.find(id);
  ASSERT_TRUE(run.has_value());
  EXPECT_EQ(run->status, RunStatus::Running);
  EXPECT_EQ(run->start.experiment, "a.xml vs b.xml");
  EXPECT_EQ(run->start.git_commit, "deadbeef");
  EXPECT_EQ(run->pid, getpid());
  EXPECT_TRUE(run->ended_at.empty());
  r.finish(id, RunStatus::Finished, {{"summary", "12-28-0"}, {"wins", 12}}, "out/");
  run = r.find(id);
  EXPECT_EQ(run->status, RunStatus::Finished);
  EXPECT_EQ(run->headline["wins"], 12);
  EXPECT_EQ(run->start.folder, "out/");
  EXPECT_FALSE(run->ended_at.empty());
  EXPECT_FALSE(r.find(id + 1).has_value());
}

TEST_F(RunRegistryTest, ListsFilterByExperimentStatusAndKind) {
  RunRegistry r(path());
  const auto a = r.begin(start("train", "configs/experiments/cmaes-vs-baseline.xml"));
  const auto b = r.begin(start("train", "configs/experiments/soccer-mdp-vs-baseline.xml"));
  const auto c = r.begin(start("match", "x.xml vs y.xml"));
  r.finish(a, RunStatus::Finished, nlohmann::json::object());
  r.finish(c, RunStatus::Failed, nlohmann::json::object());
  EXPECT_EQ(r.list({}).size(), 3u);
  const auto cmaes = r.list({"cmaes", std::nullopt, ""});
  ASSERT_EQ(cmaes.size(), 1u);
  EXPECT_EQ(cmaes[0].id, a);
  const auto running = r.list({"", RunStatus::Running, ""});
  ASSERT_EQ(running.size(), 1u);
  EXPECT_EQ(running[0].id, b);
  EXPECT_EQ(r.list({"", std::nullopt, "match"}).size(), 1u);
  EXPECT_EQ(r.list({"%", std::nullopt, ""}).size(), 0u);  // text, not a pattern
  EXPECT_NE(format_runs(r.list({})).find("cmaes-vs-baseline"), std::string::npos);
  EXPECT_EQ(runs_to_json(r.list({})).size(), 3u);
}

TEST_F(RunRegistryTest, ARunWhoseProcessIsGoneIsListedInterrupted) {
  const pid_t child = fork();
  if (child == 0) {  // a run that dies without ending its row
    try {
      RunRegistry own(path());
      own.begin(start("train", "killed.xml"));
    } catch (...) {
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  RunRegistry r(path());
  const auto alive = r.begin(start("train", "alive.xml"));  // this process: still running
  EXPECT_EQ(r.find(alive)->status, RunStatus::Running);
  const auto runs = r.list({"killed", std::nullopt, ""});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, RunStatus::Interrupted);
  EXPECT_FALSE(runs[0].ended_at.empty());
}

TEST_F(RunRegistryTest, ParallelWritersLoseNoRowAndLeaveTheFileWhole) {
  // Four processes (jobs, ranks, shells) each create the registry if it is not there yet, then
  // record 40 runs as fast as they can.
  constexpr int kWriters = 4, kRuns = 40;
  std::vector<pid_t> writers;
  for (int w = 0; w < kWriters; ++w) {
    const pid_t p = fork();
    if (p == 0) {
      int code = 0;
      try {
        RunRegistry r(path());
        for (int k = 0; k < kRuns; ++k) {
          const auto id = r.begin(start("evaluate", "writer" + std::to_string(w)));
          r.finish(id, RunStatus::Finished, {{"k", k}});
        }
      } catch (...) {
        code = 1;
      }
      _exit(code);
    }
    writers.push_back(p);
  }
  for (pid_t p : writers) {
    int status = 0;
    waitpid(p, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  RunRegistry r(path());
  const auto runs = r.list({});
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(kWriters * kRuns));
  std::set<std::int64_t> ids;
  for (const RunEntry& e : runs) {
    ids.insert(e.id);
    EXPECT_EQ(e.status, RunStatus::Finished);
  }
  EXPECT_EQ(ids.size(), runs.size());
  for (int w = 0; w < kWriters; ++w) EXPECT_EQ(r.list({"writer" + std::to_string(w), std::nullopt, ""}).size(), 40u);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2(path().c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  EXPECT_EQ(pragma(db, "integrity_check"), "ok");
  EXPECT_EQ(pragma(db, "journal_mode"), "wal");
  sqlite3_close(db);
}

TEST_F(RunRegistryTest, AnotherProgramsDatabaseIsRefusedUnchanged) {
  fs::create_directories(dir + "/results");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path().c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE notes (text TEXT); INSERT INTO notes VALUES ('mine')", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const std::string before = bytes_of(path());
  EXPECT_THROW(RunRegistry r(path()), std::runtime_error);
  EXPECT_EQ(bytes_of(path()), before);
  EXPECT_FALSE(fs::exists(path() + "-wal"));
}

TEST_F(RunRegistryTest, ListingNeverCreatesARegistry) {
  EXPECT_THROW(RunRegistry r(path(), RunRegistry::Access::ReadExisting), std::runtime_error);
  EXPECT_FALSE(fs::exists(path()));
  EXPECT_FALSE(fs::exists(dir + "/results"));
}

TEST_F(RunRegistryTest, ARunRefusedForBadInputLeavesNoRow) {
  std::ostringstream err;
  {
    RegisteredRun run(path(), start("train", "bad-resume.xml"), err);
    run.folder("results/x");
    run.discard();
  }
  RunRegistry r(path());
  EXPECT_TRUE(r.list({}).empty());
  EXPECT_TRUE(err.str().empty()) << err.str();
}

TEST_F(RunRegistryTest, AFileThatIsNotARegistryIsRefusedUntouched) {
  fs::create_directories(dir + "/results");
  std::ofstream(path()) << "not a database, but someone's notes\n";
  EXPECT_THROW(RunRegistry r(path()), std::runtime_error);
  std::ifstream in(path());
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "not a database, but someone's notes\n");
  fs::remove(path());
  fs::create_directory(path());  // a folder where the file should be
  EXPECT_THROW(RunRegistry r(path()), std::runtime_error);
}

TEST_F(RunRegistryTest, ARegistryThatCannotBeWrittenCostsAWarningNotTheRun) {
  fs::create_directories(dir + "/results");
  fs::create_directory(path());
  std::ostringstream err;
  {
    RegisteredRun run(path(), start("match", "a vs b"), err);
    run.finished({{"summary", "score 1:0"}});
  }
  const std::string said = err.str();
  EXPECT_NE(said.find("coulomb: warning: the run is not recorded: "), std::string::npos) << said;
  EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
}

TEST(CommandLine, IsJoinedWithArgumentsQuotedWhereNeeded) {
  const char* argv[] = {"coulomb", "match", "--log", "my log.jsonl", "it's"};
  EXPECT_EQ(joined_command_line(5, const_cast<char**>(argv)), "coulomb match --log 'my log.jsonl' 'it'\\''s'");
}

}  // namespace
}  // namespace coulomb
