#include "coulomb/coach/coach_config.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;

class CoachConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = ::testing::TempDir() + "/coulomb-coach-config-" + std::to_string(getpid());
    fs::create_directories(dir);
    std::ofstream(dir + "/team.key") << "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef\n";
    ::chmod((dir + "/team.key").c_str(), 0600);
  }
  void TearDown() override { fs::remove_all(dir); }

  // The shipped template, its key taken from the test's folder.
  std::string shipped() const {
    std::ifstream in(COULOMB_SOURCE_DIR "/configs/robots/base-station.xml");
    std::stringstream s;
    s << in.rdbuf();
    std::string text = s.str();
    for (std::size_t at; (at = text.find("/etc/coulomb/team.key")) != std::string::npos;) text.replace(at, 21, "team.key");
    return text;
  }
  CoachConfig parse(const std::string& text) const { return parse_coach_config(text, dir + "/coach.xml", registry); }
  std::string error_of(const std::string& text) const {
    try {
      parse(text);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  ChannelRegistry registry = ChannelRegistry::with_builtin_channels();
  std::string dir;
};

TEST_F(CoachConfigTest, AStationSteppedBySimulatorNamesItsClockAndItsPlayersColour) {
  std::string text = shipped();
  text.replace(text.find("<cycle"), 0, "<simulator address=\"127.0.0.1:6100\"/>\n  ");
  text.replace(text.find("address=\"224.16.32.74\""), 0, "color=\"Cyan\" ");
  const CoachConfig c = parse(text);
  ASSERT_TRUE(c.simulator.has_value());
  EXPECT_EQ(c.simulator->address.port, 6100);
  EXPECT_EQ(c.simulator->listen.port, 0);  // the kernel's pick, said in the station's hello
  EXPECT_TRUE(c.simulator->lockstep);
  EXPECT_EQ(c.color, TeamColor::Cyan);
  EXPECT_FALSE(parse(shipped()).simulator.has_value());
  EXPECT_FALSE(parse(shipped()).color.has_value());  // the team file's
  std::string bad = shipped();
  bad.replace(bad.find("<cycle"), 0, "<simulator address=\"127.0.0.1\"/>\n  ");
  EXPECT_NE(error_of(bad).find("coach.xml:11: simulator: "), std::string::npos) << error_of(bad);
  bad = shipped();
  bad.replace(bad.find("<cycle"), 0, "<simulator address=\"127.0.0.1:6100\" clock=\"fast\"/>\n  ");
  EXPECT_NE(error_of(bad).find("coach.xml:11: clock must be lockstep or wall"), std::string::npos) << error_of(bad);
  bad = shipped();
  bad.replace(bad.find("address=\"224.16.32.74\""), 0, "color=\"Green\" ");
  EXPECT_NE(error_of(bad).find("unknown team color 'Green'"), std::string::npos) << error_of(bad);
}

TEST_F(CoachConfigTest, TheShippedTemplateNamesTheTeamTheBoxAndTheIntranet) {
  const CoachConfig c = parse(shipped());
  EXPECT_EQ(c.team_name, "coulomb");
  EXPECT_EQ(c.team_address, "224.16.32.74");
  ASSERT_TRUE(c.refbox.has_value());
  EXPECT_EQ(c.refbox->port, 28098);
  EXPECT_DOUBLE_EQ(c.worldstate_period, 0.1);
  EXPECT_DOUBLE_EQ(c.relay_seconds, 1.0);
  ASSERT_EQ(c.inputs.size(), 1u);
  EXPECT_EQ(c.inputs[0].channel, "udp-intranet");
  ASSERT_EQ(c.outputs.size(), 1u);
}

TEST_F(CoachConfigTest, EachMistakeIsOneErrorNamingTheFileAndLine) {
  const std::string channels =
      "  <input channel=\"udp-intranet\" listen=\"127.0.0.1:5100\" key=\"team.key\"/>\n"
      "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:5101\" key=\"team.key\"/>\n";
  const std::string head = "<?xml version=\"1.0\"?>\n<coulomb-coach format=\"1\">\n";
  const std::string tail = "</coulomb-coach>\n";
  EXPECT_NE(error_of(head + channels + tail).find("<team name="), std::string::npos);
  EXPECT_NE(error_of(head + "  <team name=\"t\"/>\n  <refbox address=\"127.0.0.1:28098\"/>\n" + channels + tail)
                .find("needs the address the box names the team by"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  <team name=\"t\"/>\n  <relay seconds=\"30\"/>\n" + channels + tail).find("coach.xml:4:"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  <team name=\"t\"/>\n  <refbox address=\"box:28098\"/>\n" + channels + tail)
                .find("refbox address"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  <team name=\"t\"/>\n  <player number=\"1\"/>\n" + channels + tail).find("unknown element <player>"),
            std::string::npos);
  EXPECT_NE(error_of(head + "  <team name=\"t\"/>\n" + tail).find("needs an <input>"), std::string::npos);
  EXPECT_NE(error_of(head + "  <team name=\"t\"/>\n  <input channel=\"udp-intranet\" listen=\"127.0.0.1:5100\" key=\"none.key\"/>\n" +
                     "  <output channel=\"udp-intranet\" peers=\"127.0.0.1:5101\" key=\"team.key\"/>\n" + tail)
                .find("coach.xml:4:"),
            std::string::npos);
  const CoachConfig bare = parse(head + "  <team name=\"t\"/>\n" + channels + tail);
  EXPECT_FALSE(bare.refbox.has_value());
}

TEST(FieldSize, IsReadFromTheBundlesScene) {
  const FieldSize f = load_field_size(COULOMB_SOURCE_DIR "/configs/scenes/msl.xml");
  EXPECT_DOUBLE_EQ(f.half_length, 9.0);
  EXPECT_DOUBLE_EQ(f.half_width, 6.0);
}

}  // namespace
}  // namespace coulomb
