#include "replay_log.h"
#include "replay_html.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "coulomb/core/errors.h"
#include "coulomb/env/match.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

// A real two-line log (header, one record) from a short match, then variants with one field
// broken: each must be one ConfigError naming the line, never a crash or a raw json error.
class ReplayLogTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string configs = std::string(COULOMB_SOURCE_DIR) + "/configs/";
    MatchConfig c;
    c.scene = load_scene_config(configs + "scenes/msl.xml");
    c.home = load_team_file(configs + "teams/baseline.xml");
    c.away = load_team_file(configs + "teams/chaser.xml");
    c.minutes = 0.02;
    c.log_path = path("source.jsonl");
    Match(c).run();
    std::ifstream in(c.log_path);
    std::getline(in, header_);
    std::getline(in, record_);
  }
  static std::string path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("coulomb-replay-" + std::to_string(::getpid()) + "-" + name)).string();
  }
  static int error_line(const std::string& header, const std::string& record) {
    const std::string p = path("bad.jsonl");
    std::ofstream(p) << header << "\n" << record << "\n";
    try {
      read_replay_log(p);
    } catch (const ConfigError& e) {
      return e.line();
    }
    return -1;
  }
  static std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
  }
  static std::string header_, record_;
};
std::string ReplayLogTest::header_, ReplayLogTest::record_;

TEST_F(ReplayLogTest, AWellFormedLogReads) {
  EXPECT_EQ(error_line(header_, record_), -1);
}

TEST_F(ReplayLogTest, EveryMalformedRecordIsOneErrorNamingItsLine) {
  const std::size_t ball = record_.find("\"ball\":[");
  ASSERT_NE(ball, std::string::npos);
  const std::string ball_array = record_.substr(ball, record_.find(']', ball) - ball + 1);
  EXPECT_EQ(error_line(header_, replaced(record_, ball_array, "\"ball\":[]")), 2);             // was a SIGSEGV
  EXPECT_EQ(error_line(header_, replaced(record_, ball_array, "\"ball\":[1,2]")), 2);          // read past its end
  EXPECT_EQ(error_line(header_, replaced(record_, ball_array, "\"ball\":\"x\"")), 2);
  EXPECT_EQ(error_line(header_, replaced(record_, "\"robots\":[", "\"robots\":[],\"x\":[")), 2);  // no robots
  EXPECT_EQ(error_line(header_, replaced(record_, "\"x\":", "\"x\":\"far\",\"q\":")), 2);
  EXPECT_EQ(error_line(header_, replaced(record_, "\"t\":", "\"t\":1e999,\"u\":")), 2);
  EXPECT_EQ(error_line(header_, record_.substr(0, record_.size() / 2)), 2);                   // torn
}

TEST_F(ReplayLogTest, AHeaderWithoutAUsableFieldOrPeriodIsRejectedOnLineOne) {
  EXPECT_EQ(error_line(replaced(header_, "\"control_period\":", "\"control_period\":\"fast\",\"p\":"), record_), 1);
  EXPECT_EQ(error_line(replaced(header_, "\"length\":", "\"length\":-18,\"l\":"), record_), 1);
  EXPECT_EQ(error_line(replaced(header_, "\"field\":", "\"pitch\":"), record_), 1);
}

TEST_F(ReplayLogTest, TheViewerIsWrittenAsTheLogIsReadAndNothingOfItStaysOnABadRecord) {
  const std::filesystem::path dir = path("viewer");
  std::filesystem::create_directories(dir);
  const std::string log = (dir / "match.jsonl").string(), page = (dir / "match.html").string();
  std::ofstream(log) << header_ << "\n" << record_ << "\n" << record_ << "\n";
  write_replay_html(log, page);
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t data = html.find("{\"header\":");
  ASSERT_NE(data, std::string::npos);
  const nlohmann::json d = nlohmann::json::parse(html.substr(data, html.find("</script>", data) - data));
  EXPECT_EQ(d["frames"].size(), 2u);
  EXPECT_EQ(d["header"]["seed"], nlohmann::json::parse(header_)["seed"]);
  // A record that breaks after the viewer began: the error names its line, and neither the
  // page nor a partial file is left (the old page is kept).
  std::ofstream(log, std::ios::app) << record_.substr(0, record_.size() / 2) << "\n";
  try {
    write_replay_html(log, page);
    ADD_FAILURE() << "a torn record was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 4);
  }
  std::ifstream again(page);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>()), html);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coulomb
