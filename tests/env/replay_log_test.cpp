#include "coulomb/env/replay_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coulomb/core/errors.h"
#include "coulomb/env/match.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

// The line of the ConfigError the reader throws on `log`, or -1 when it reads.
int error_line(const std::string& log) {
  std::istringstream in(log);
  try {
    read_replay(in, "test.jsonl", [](const nlohmann::json&) {}, [](const PlayFrame&, const nlohmann::json&) {});
  } catch (const ConfigError& e) {
    return e.line();
  }
  return -1;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A real log from a short match whose home team has a hostile name: the writer's own output,
// then variants with one field broken. Each broken one must be one ConfigError naming its
// line, never a crash or a raw json error.
class ReplayLogTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string configs = std::string(COULOMB_SOURCE_DIR) + "/configs/";
    MatchConfig c;
    c.scene = load_scene_config(configs + "scenes/msl.xml");
    c.home = load_team_file(configs + "teams/baseline.xml");
    c.away = load_team_file(configs + "teams/chaser.xml");
    c.home.name = hostile_name();
    c.minutes = 0.05;
    c.log_path = (std::filesystem::temp_directory_path() / ("coulomb-replay-log-" + std::to_string(::getpid()))).string();
    Match(c).run();
    std::ifstream in(c.log_path);
    log_ = std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(c.log_path);
    std::istringstream lines(log_);
    std::getline(lines, header_);
    std::getline(lines, record_);
  }
  // Longer than any printf buffer, with quotes, a newline, markup and a byte that is not UTF-8.
  static std::string hostile_name() { return std::string(3000, 'n') + "\"\n</script>\xff" + "end"; }
  static std::string log_, header_, record_;
};
std::string ReplayLogTest::log_, ReplayLogTest::header_, ReplayLogTest::record_;

TEST_F(ReplayLogTest, EveryRecordTheWriterWritesReadsBack) {
  std::istringstream in(log_);
  nlohmann::json header;
  int records = 0;
  read_replay(
      in, "match.jsonl", [&](const nlohmann::json& h) { header = h; },
      [&](const PlayFrame& f, const nlohmann::json& record) {
        ++records;
        EXPECT_EQ(f.t, record["t"].get<double>());
        EXPECT_EQ(record["robots"].size(), static_cast<std::size_t>(kFrameRobots));
      });
  EXPECT_EQ(header["coulomb_replay"], kReplayFormat);
  EXPECT_GT(records, 50);  // 3 s of 30 Hz cycles
  EXPECT_EQ(header["teams"][1]["name"], "chaser");
}

TEST_F(ReplayLogTest, AHostileTeamNameIsWrittenWholeOnOneLineAndComesBackMinusItsBadByte) {
  EXPECT_EQ(header_.find("</script>\xff"), std::string::npos);  // the raw byte never reaches the log
  const std::string name = nlohmann::json::parse(header_)["teams"][0]["name"];
  EXPECT_EQ(name, std::string(3000, 'n') + "\"\n</script>\xEF\xBF\xBD" + "end");  // U+FFFD for the bad byte
}

TEST_F(ReplayLogTest, AMalformedFrameIsOneErrorNamingItsLine) {
  const std::size_t ball = record_.find("\"ball\":[");
  ASSERT_NE(ball, std::string::npos);
  const std::string ball_array = record_.substr(ball, record_.find(']', ball) - ball + 1);
  auto line_of = [&](const std::string& record) { return error_line(header_ + "\n" + record + "\n"); };
  EXPECT_EQ(line_of(record_), -1);
  EXPECT_EQ(line_of(replaced(record_, ball_array, "\"ball\":[]")), 2);  // was a SIGSEGV in render
  EXPECT_EQ(line_of(replaced(record_, ball_array, "\"ball\":[1,2]")), 2);  // read past its end
  EXPECT_EQ(line_of(replaced(record_, ball_array, "\"ball\":\"x\"")), 2);
  EXPECT_EQ(line_of(replaced(record_, "\"robots\":[", "\"robots\":[],\"x\":[")), 2);  // no robots
  EXPECT_EQ(line_of(replaced(record_, "\"x\":", "\"x\":\"far\",\"q\":")), 2);
  EXPECT_EQ(line_of(replaced(record_, "\"t\":", "\"t\":1e999,\"u\":")), 2);
  EXPECT_EQ(line_of(record_.substr(0, record_.size() / 2)), 2);  // torn
  // Lists the viewer iterates must be lists (a null "issued" blanked its page).
  EXPECT_EQ(line_of(replaced(record_, "\"issued\":[", "\"issued\":null,\"was\":[")), 2);
  EXPECT_EQ(line_of(replaced(record_, "\"calls\":[", "\"calls\":{},\"was\":[")), 2);
  EXPECT_EQ(line_of(replaced(record_, "\"contacts\":[", "\"contacts\":\"x\",\"was\":[")), 2);
}

TEST_F(ReplayLogTest, AMalformedDecisionTraceIsOneErrorNamingItsLine) {
  auto line_of = [&](const std::string& record) { return error_line(header_ + "\n" + record_ + "\n" + record + "\n"); };
  EXPECT_EQ(line_of(replaced(record_, "\"fm\":[", "\"fm\":[1],\"gm\":[")), 3);  // one component
  EXPECT_EQ(line_of(replaced(record_, "\"psi\":\"", "\"psi\":7,\"q\":\"")), 3);
  EXPECT_EQ(line_of(replaced(record_, "\"path\":[", "\"path\":[\"root\",")), 3);
  EXPECT_EQ(line_of(replaced(record_, "\"l\":", "\"l\":null,\"m\":")), 3);
}

TEST_F(ReplayLogTest, AHeaderWithoutAUsableFieldPeriodOrTeamsIsRejectedOnLineOne) {
  auto line_of = [&](const std::string& header) { return error_line(header + "\n" + record_ + "\n"); };
  EXPECT_EQ(line_of(replaced(header_, "\"coulomb_replay\":1", "\"coulomb_replay\":2")), 1);
  EXPECT_EQ(line_of(replaced(header_, "\"control_period\":", "\"control_period\":\"fast\",\"p\":")), 1);
  EXPECT_EQ(line_of(replaced(header_, "\"length\":", "\"length\":-18,\"l\":")), 1);
  EXPECT_EQ(line_of(replaced(header_, "\"field\":", "\"pitch\":")), 1);
  EXPECT_EQ(line_of(replaced(header_, "\"teams\":", "\"squads\":")), 1);
  EXPECT_EQ(line_of(replaced(header_, "\"locals\":[", "\"locals\":[7,")), 1);
  EXPECT_EQ(line_of(replaced(header_, "\"tree\":[", "\"tree\":null,\"was\":[")), 1);
  EXPECT_EQ(error_line(""), 1);  // empty
}

}  // namespace
}  // namespace coulomb
