#include "coulomb/stack/snapshot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coulomb/core/errors.h"
#include "coulomb/gate/scripted_gate.h"
#include "coulomb/protocol/names.h"
#include "coulomb/params/team_file.h"
#include "coulomb/stack/agent_stack.h"

namespace coulomb {
namespace {

using ::testing::HasSubstr;

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

struct Expected {
  const char* snapshot;
  const char* strategy;
  const char* local;
  AtomicDecision atomic;
};
void PrintTo(const Expected& e, std::ostream* os) { *os << e.snapshot; }

class ShippedSnapshot : public ::testing::TestWithParam<Expected> {};

// Every shipped snapshot, run through the whole stack, takes the path its description names.
TEST_P(ShippedSnapshot, TraversesTheBaselineTreeToTheExpectedDecision) {
  const Expected& e = GetParam();
  const TeamFile team = load_team_file(kConfigs + "teams/baseline.xml");
  const Snapshot s = load_snapshot(kConfigs + "snapshots/" + e.snapshot + ".xml");
  AgentConfig config;
  config.player_number = s.player_number;
  config.role = s.role;
  ScriptedGate gate = make_scripted_gate();
  gate.input->push(snapshot_percepts(s, team.theta, Stamp{0}));
  AgentStack stack(config, team, std::move(gate.gate));
  const CycleTrace& t = stack.cycle(Stamp{0});
  EXPECT_EQ(team.theta.strategies()[static_cast<std::size_t>(t.decision.strategy)], e.strategy);
  EXPECT_EQ(team.theta.locals()[static_cast<std::size_t>(t.decision.local)], e.local);
  EXPECT_EQ(t.decision.atomic, e.atomic);
  EXPECT_TRUE(t.faults.empty());
  for (bool ok : t.layer_ok) EXPECT_TRUE(ok);
  ASSERT_FALSE(t.decision.path.empty());
  EXPECT_EQ(stack.tree().label(t.decision.path[t.decision.path.size() - 1]),
            std::string("atomic ") + to_string(e.atomic));
  EXPECT_EQ(gate.output->written().size(), 1u);
}

INSTANTIATE_TEST_SUITE_P(
    Baseline, ShippedSnapshot,
    ::testing::Values(Expected{"free-ball-attack", "Attack", "GotoBall", AtomicDecision::MoveNHandleOn},
                      Expected{"ball-held-shot", "Attack", "Shoot", AtomicDecision::Kick},
                      Expected{"opponent-ball-defend", "Defend", "Intercept", AtomicDecision::MoveNHandleOn},
                      Expected{"their-kickoff", "TheirSetPiece", "ReturnHome", AtomicDecision::Move},
                      Expected{"goalie-keeps", "Attack", "KeepGoal", AtomicDecision::Move},
                      Expected{"ball-lost", "Attack", "ReturnHome", AtomicDecision::Move}),
    [](const ::testing::TestParamInfo<Expected>& p) {
      std::string name = p.param.snapshot;
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

TEST(Snapshot, TheHeldBallIsShotWithTheKicker) {
  const TeamFile team = load_team_file(kConfigs + "teams/baseline.xml");
  const Snapshot s = load_snapshot(kConfigs + "snapshots/ball-held-shot.xml");
  ScriptedGate gate = make_scripted_gate();
  gate.input->push(snapshot_percepts(s, team.theta, Stamp{0}));
  AgentStack stack(AgentConfig{}, team, std::move(gate.gate));
  const CycleTrace& t = stack.cycle(Stamp{0});
  EXPECT_EQ(t.world.owner, BallOwner::Me);
  EXPECT_EQ(t.psi.chosen, VectorType::Kick);
  EXPECT_TRUE(t.actuators.kick);
  EXPECT_GT(t.actuators.kick_power, 0.0);
}

TEST(Snapshot, LosingTheBallSendsThePlayerToAPointInFrontOfItsOwnGoal) {
  const TeamFile team = load_team_file(kConfigs + "teams/baseline.xml");
  const Snapshot s = load_snapshot(kConfigs + "snapshots/ball-lost.xml");
  ScriptedGate gate = make_scripted_gate();
  gate.input->push(snapshot_percepts(s, team.theta, Stamp{0}));
  AgentStack stack(AgentConfig{}, team, std::move(gate.gate));
  const CycleTrace& t = stack.cycle(Stamp{0});
  const ArplObject& vp = t.world.object(ObjectKind::VirtualPoint);
  ASSERT_TRUE(vp.known());
  EXPECT_EQ(vp.source, ObjectSource::Tree);
  // The agent stands at (3, 2) facing +y; 5 m from the own goal (-9, 0) toward the centre is
  // (-4, 0): 7.28 m away at 106° in the agent frame.
  EXPECT_NEAR(vp.distance, 7.28, 0.15);
  EXPECT_NEAR(vp.angle, 106.0, 2.0);
  EXPECT_GT(t.motion.velocity.y(), 0.0);  // heading there
}

std::string error_of(const std::string& text) {
  try {
    parse_snapshot(text, "s.xml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Snapshot, BadInputNamesFileAndLine) {
  const std::string head =
      "<coulomb-snapshot format=\"1\" name=\"x\"><agent number=\"2\" role=\"Player\"/>\n"
      "<game referee=\"Start\" strategy=\"Attack\"/>\n<vision>\n";
  EXPECT_THAT(error_of(head + "<object id=\"Ball\" distance=\"nan\" angle=\"0\"/>\n</vision></coulomb-snapshot>"),
              HasSubstr("s.xml:4: 'distance' must be finite"));
  EXPECT_THAT(error_of(head + "<object id=\"Ballon\" distance=\"1\" angle=\"0\"/>\n</vision></coulomb-snapshot>"),
              HasSubstr("s.xml:4: unknown vision object id 'Ballon'"));
  EXPECT_THAT(error_of(head + "<object id=\"100\" distance=\"1\"/>\n</vision></coulomb-snapshot>"),
              HasSubstr("s.xml:4: <object> is missing attribute 'angle'"));
  EXPECT_THAT(error_of(head + "<object id=\"100\" distance=\"-2\" angle=\"0\"/>\n</vision></coulomb-snapshot>"),
              HasSubstr("s.xml:4: distance must not be negative"));
  EXPECT_THAT(error_of(head + "<object id=\"100\" distance=\"40\" angle=\"0\"/>\n</vision></coulomb-snapshot>"),
              HasSubstr("s.xml:4: distance beyond what a camera"));
  EXPECT_THAT(error_of(head + "<object id=\"100\" distance=\"4\" angle=\"400\"/>\n</vision></coulomb-snapshot>"),
              HasSubstr("s.xml:4: angle must lie within"));
  EXPECT_THAT(error_of(head + "</vision>\n<vision/></coulomb-snapshot>"), HasSubstr("s.xml:5: <vision> given twice"));
  EXPECT_THAT(error_of("<coulomb-snapshot format=\"1\" name=\"x\"><agent number=\"2\" role=\"Player\"/>\n"
                       "<game referee=\"Kickoff\" strategy=\"Attack\"/><vision/></coulomb-snapshot>"),
              HasSubstr("s.xml:2: unknown referee command 'Kickoff'"));
  EXPECT_THAT(error_of("<coulomb-snapshot format=\"1\" name=\"x\"><agent number=\"2\" role=\"Player\"/><vision/>"
                       "</coulomb-snapshot>"),
              HasSubstr("s.xml:1: snapshot has no <game"));
  EXPECT_THAT(error_of("<coulomb-snapshot format=\"1\" name=\"x\"><game referee=\"Start\" strategy=\"Attack\"/><vision/>"
                       "</coulomb-snapshot>"),
              HasSubstr("s.xml:1: snapshot has no <agent"));
}

TEST(Snapshot, CoachValuesMustBeWhatACoachCanSend) {
  const std::string head =
      "<coulomb-snapshot format=\"1\" name=\"x\"><agent number=\"2\" role=\"Player\"/>\n"
      "<game referee=\"Start\" strategy=\"Attack\"/><vision/>\n";
  EXPECT_THAT(error_of(head + "<coach bravity_move=\"1e308\"/></coulomb-snapshot>"),
              HasSubstr("s.xml:3: bravity_move must be in [0, 10]"));
  EXPECT_THAT(error_of(head + "<coach bravity_kick=\"-5\"/></coulomb-snapshot>"),
              HasSubstr("s.xml:3: bravity_kick must be in [0, 10]"));
  EXPECT_THAT(error_of(head + "<coach virtual_distance=\"1e308\" virtual_angle=\"0\"/></coulomb-snapshot>"),
              HasSubstr("s.xml:3: virtual_distance must be in [0, 30] m"));
  EXPECT_EQ(error_of(head + "<coach bravity_move=\"2\" bravity_kick=\"0\"/></coulomb-snapshot>"), "");
}

TEST(Snapshot, AStrategyTheTeamDoesNotHaveIsAnError) {
  const TeamFile team = load_team_file(kConfigs + "teams/baseline.xml");
  const Snapshot s = parse_snapshot(
      "<coulomb-snapshot format=\"1\" name=\"x\"><agent number=\"2\" role=\"Player\"/>\n\n"
      "<game referee=\"Start\" strategy=\"Tiki\"/><vision/></coulomb-snapshot>",
      "s.xml");
  try {
    snapshot_percepts(s, team.theta, Stamp{0});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.xml:3: strategy 'Tiki' is not in the team file"));
  }
}

}  // namespace
}  // namespace coulomb
