#include "replay_html.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coulomb/core/errors.h"
#include "coulomb/env/match.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

// The viewer page of a real short match's log (header and one record).
class ReplayHtmlTest : public ::testing::Test {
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
  static std::string header_, record_;
};
std::string ReplayHtmlTest::header_, ReplayHtmlTest::record_;

TEST_F(ReplayHtmlTest, TheViewerIsWrittenAsTheLogIsReadAndNothingOfItStaysOnABadRecord) {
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
