#include "coulomb/params/team_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

using ::testing::HasSubstr;

const std::string kBaseline = std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml";

const char* kTeam = R"(<coulomb-team format="1" name="t" color="Cyan">
  <tree file="tree.xml"/>
  <agent charge="1"/>
  <arpl tangent="0.26" farthest="20"/>
  <psi kick_ratio="1" cone_half_angle="10" cone_clearance="1.5" kick_full="4" speed_saturation="1.5" aim_tolerance="6"/>
  <strategy name="Attack" move="1" kick="1"/>
  <local name="GotoBall">
    <move Ball="-8" Opponent="0.5"/>
    <kick OppGoal="-6"/>
  </local>
</coulomb-team>
)";

std::string error_of(const std::string& text) {
  try {
    parse_team_file(text, "team.xml", "/cfg");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(TeamFile, ReadsThetaAndResolvesTheTreeAgainstItsFolder) {
  const TeamFile t = parse_team_file(kTeam, "team.xml", "/cfg");
  EXPECT_EQ(t.name, "t");
  EXPECT_EQ(t.color, TeamColor::Cyan);
  EXPECT_EQ(t.tree_path, "/cfg/tree.xml");
  EXPECT_EQ(t.theta.charge(0, VectorType::Move, ObjectKind::Ball), -8.0);
  EXPECT_EQ(t.theta.charge(0, VectorType::Move, ObjectKind::Teammate), 0.0);
  EXPECT_EQ(t.theta.charge(0, VectorType::Kick, ObjectKind::OppGoal), -6.0);
  EXPECT_EQ(t.theta.psi(PsiParam::AimTolerance), 6.0);
}

TEST(TeamFile, WriteThenReadGivesTheSameTheta) {
  TeamFile t = load_team_file(kBaseline);
  t.theta.set_charge(3, VectorType::Kick, ObjectKind::Opponent, 0.1 + 0.2);
  const TeamFile back = parse_team_file(team_file_to_xml(t, "../trees/baseline.xml"), "back.xml", "/x");
  EXPECT_TRUE(back.theta == t.theta);
  EXPECT_EQ(back.name, t.name);
}

TEST(TeamFile, TheWorldModelIsArplUnlessTheTeamNamesAnotherAndTheChoiceSurvivesTheRoundTrip) {
  EXPECT_EQ(parse_team_file(kTeam, "team.xml", "/cfg").localization, Localization::Arpl);
  const TeamFile t = parse_team_file(with(kTeam, "</coulomb-team>", "  <world-model localization=\"particle-filter\"/>\n</coulomb-team>"),
                                     "team.xml", "/cfg");
  EXPECT_EQ(t.localization, Localization::ParticleFilter);
  EXPECT_EQ(parse_team_file(team_file_to_xml(t, "tree.xml"), "back.xml", "/cfg").localization, Localization::ParticleFilter);
  EXPECT_EQ(team_file_to_xml(parse_team_file(kTeam, "team.xml", "/cfg"), "tree.xml").find("world-model"), std::string::npos);
}

TEST(TeamFile, AnUnknownWorldModelIsRefusedOnItsLine) {
  const std::string text = with(kTeam, "</coulomb-team>", "  <world-model localization=\"gps\"/>\n</coulomb-team>");
  EXPECT_NE(error_of(text).find("team.xml:11: localization 'gps' is none of arpl, two-flag, trilateration, particle-filter"),
            std::string::npos)
      << error_of(text);
  EXPECT_NE(error_of(with(text, "gps", "arpl\"/><world-model localization=\"arpl")).find("given twice"), std::string::npos);
}

TEST(TeamFile, LearnedPsiChoicesAreReadAndWrittenStateByState) {
  const std::string text = with(kTeam, "</coulomb-team>",
                                "  <psi-choice state=\"Mid.Shot.Closed.Free\" choice=\"kick\"/>\n"
                                "  <psi-choice state=\"Far.Pass.Open.Pressed\" choice=\"move\"/>\n</coulomb-team>");
  const TeamFile t = parse_team_file(text, "team.xml", "/cfg");
  EXPECT_EQ(t.theta.psi_choice(psi_choice_state_of("Mid.Shot.Closed.Free")), PsiChoice::Kick);
  EXPECT_EQ(t.theta.psi_choice(psi_choice_state_of("Far.Pass.Open.Pressed")), PsiChoice::Move);
  EXPECT_EQ(t.theta.psi_choice(psi_choice_state_of("Near.Shot.Open.Free")), PsiChoice::Rule);
  const std::string back = team_file_to_xml(t, "tree.xml");
  EXPECT_THAT(back, HasSubstr("<psi-choice state=\"Mid.Shot.Closed.Free\" choice=\"kick\"/>"));
  EXPECT_TRUE(parse_team_file(back, "back.xml", "/cfg").theta == t.theta);
  // A team with no learned choice writes none: the shipped files stay as they are.
  EXPECT_THAT(team_file_to_xml(load_team_file(kBaseline), "t.xml"), ::testing::Not(HasSubstr("psi-choice")));

  const std::string one = with(kTeam, "</coulomb-team>", "<psi-choice state=\"Mid.Shot.Closed.Free\" choice=\"kick\"/></coulomb-team>");
  EXPECT_THAT(error_of(with(one, "Mid.Shot.Closed.Free", "Mid.Shot.Shut.Free")), HasSubstr("team.xml:11: unknown ψ state 'Mid.Shot.Shut.Free'"));
  EXPECT_THAT(error_of(with(one, "choice=\"kick\"", "choice=\"rule\"")), HasSubstr("team.xml:11: ψ choice 'rule' must be 'kick' or 'move'"));
  EXPECT_THAT(error_of(with(one, "choice=\"kick\"", "choice=\"kick\" power=\"1\"")), HasSubstr("team.xml:11:"));
  EXPECT_THAT(error_of(with(one, "choice=\"kick\"/>", "choice=\"kick\">hard</psi-choice>")),
              HasSubstr("team.xml:11: <psi-choice> holds nothing but its attributes"));
  EXPECT_THAT(error_of(with(one, "</coulomb-team>", "<psi-choice state=\"Mid.Shot.Closed.Free\" choice=\"move\"/></coulomb-team>")),
              HasSubstr("team.xml:11: ψ state 'Mid.Shot.Closed.Free' given twice"));
}

TEST(TeamFile, TreeParametersAreThetaEntriesWithTheirOwnBoundsAndSurviveTheRoundTrip) {
  const std::string text = with(kTeam, "</coulomb-team>",
                                "  <tree-param name=\"attack.support_depth\" value=\"4\" min=\"2\" max=\"8\"/>\n"
                                "  <tree-param name=\"defend.mark_distance\" value=\"1\" min=\"0.5\" max=\"3\"/>\n</coulomb-team>");
  const TeamFile t = parse_team_file(text, "team.xml", "/cfg");
  ASSERT_EQ(t.theta.tree_param_count(), 2u);
  const int depth = t.theta.tree_param_index("attack.support_depth");
  ASSERT_GE(depth, 0);
  const ParameterInfo& info = t.theta.info(static_cast<std::size_t>(depth));
  EXPECT_EQ(info.name, "tree.attack.support_depth");
  EXPECT_EQ(info.family, ParamFamily::Tree);
  EXPECT_TRUE(info.learnable);
  EXPECT_EQ(info.bounds.lower, 2.0);
  EXPECT_EQ(info.bounds.upper, 8.0);
  EXPECT_EQ(t.theta.value(static_cast<std::size_t>(depth)), 4.0);
  EXPECT_EQ(t.theta.index_of("tree.defend.mark_distance"), t.theta.tree_param_index("defend.mark_distance"));
  const TeamFile back = parse_team_file(team_file_to_xml(t, "tree.xml"), "back.xml", "/cfg");
  EXPECT_TRUE(back.theta == t.theta);
  EXPECT_EQ(back.theta.info(static_cast<std::size_t>(depth)).bounds.upper, 8.0);
  // Another parameter's name is another θ, even with the same values.
  EXPECT_FALSE(parse_team_file(with(text, "defend.mark_distance", "defend.mark_gap"), "team.xml", "/cfg").theta == t.theta);

  const std::string one = with(kTeam, "</coulomb-team>", "<tree-param name=\"a.b\" value=\"4\" min=\"2\" max=\"8\"/></coulomb-team>");
  EXPECT_THAT(error_of(with(one, "value=\"4\"", "value=\"9\"")), HasSubstr("team.xml:11: tree.a.b = 9 is outside its bounds [2, 8]"));
  EXPECT_THAT(error_of(with(one, "min=\"2\"", "min=\"9\"")), HasSubstr("team.xml:11: tree parameter 'a.b' needs min below max"));
  EXPECT_THAT(error_of(with(one, "min=\"2\"", "min=\"8\"")), HasSubstr("team.xml:11: tree parameter 'a.b' needs min below max"));
  EXPECT_THAT(error_of(with(one, "name=\"a.b\"", "name=\"A b\"")), HasSubstr("team.xml:11: tree parameter name 'A b' must be"));
  EXPECT_THAT(error_of(with(one, " max=\"8\"", "")), HasSubstr("team.xml:11:"));
  EXPECT_THAT(error_of(with(one, "max=\"8\"/>", "max=\"8\">x</tree-param>")), HasSubstr("team.xml:11: <tree-param> holds nothing"));
  EXPECT_THAT(error_of(with(one, "</coulomb-team>", "<tree-param name=\"a.b\" value=\"3\" min=\"2\" max=\"8\"/></coulomb-team>")),
              HasSubstr("team.xml:11: tree parameter 'a.b' declared twice"));
}

TEST(TeamFile, NamesThatNeedEscapingSurviveTheRoundTrip) {
  TeamFile t = parse_team_file(with(kTeam, "name=\"t\"", "name=\"R&amp;D &quot;B&quot;\""), "team.xml", "/cfg");
  EXPECT_EQ(t.name, "R&D \"B\"");
  EXPECT_EQ(parse_team_file(team_file_to_xml(t, "a<b>.xml"), "back.xml", "/x").name, t.name);
}

TEST(TeamFile, WritesAtomically) {
  const auto dir = std::filesystem::temp_directory_path() / ("coulomb-team-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "out.xml").string();
  const TeamFile t = load_team_file(kBaseline);
  write_team_file(path, t, "tree.xml");
  EXPECT_TRUE(load_team_file(path).theta == t.theta);
  std::filesystem::remove_all(dir);
}

TEST(TeamFile, BadInputNamesFileAndLine) {
  EXPECT_THAT(error_of(with(kTeam, "Ball=\"-8\"", "Ball=\"-80\"")),
              HasSubstr("team.xml:8: charge.GotoBall.move.Ball = -80 is outside its bounds [-50, 50]"));
  EXPECT_THAT(error_of(with(kTeam, "Opponent=\"0.5\"", "Opponant=\"0.5\"")),
              HasSubstr("team.xml:8: unknown object kind 'Opponant'"));
  EXPECT_THAT(error_of(with(kTeam, "<kick OppGoal", "<shove OppGoal")), HasSubstr("team.xml:9: unknown vector type <shove>"));
  EXPECT_THAT(error_of(with(kTeam, " aim_tolerance=\"6\"", "")), HasSubstr("team.xml:5: <psi> is missing attribute 'aim_tolerance'"));
  EXPECT_THAT(error_of(with(kTeam, "color=\"Cyan\"", "color=\"Red\"")), HasSubstr("team.xml:1: unknown team color 'Red'"));
  EXPECT_THAT(error_of(with(kTeam, "kick_ratio=\"1\"", "kick_ratio=\"NaN\"")), HasSubstr("team.xml:5: 'kick_ratio' must be finite"));
  EXPECT_THAT(error_of(with(kTeam, "<agent charge=\"1\"/>", "<agent charge=\"1\"/><coach/>")), HasSubstr("team.xml:3: unknown element <coach>"));
  EXPECT_THAT(error_of(with(kTeam, "  <tree file=\"tree.xml\"/>\n", "")), HasSubstr("team file has no <tree"));
  EXPECT_THAT(error_of(with(kTeam, "farthest=\"20\"", "farthest=\"0.3\"")), HasSubstr("outside its bounds"));
  EXPECT_THAT(error_of("<coulomb-team format=\"1\" name=\"t\" color=\"Cyan\">"), HasSubstr("team.xml:1: malformed XML"));
}

}  // namespace
}  // namespace coulomb
