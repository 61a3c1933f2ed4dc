#include "coulomb/stack/agent_stack.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "coulomb/gate/scripted_gate.h"
#include "coulomb/protocol/names.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

constexpr double kDt = 1.0 / 30.0;
const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

// A plausible frame: ball ahead, the opponent goal, a few robots; the ball drifts a little.
RawPercepts frame(int cycle, bool with_start) {
  RawPercepts p;
  p.vision_fresh = true;
  p.encoders.fresh = true;
  const double drift = 0.01 * cycle;
  p.vision.push_back({VisionId::Ball, 2.5 - drift, 20.0});
  p.vision.push_back({VisionId::OpGoalLeft, 7.0, 8.0});
  p.vision.push_back({VisionId::OpGoalRight, 7.0, -8.0});
  p.vision.push_back({VisionId::OpPlayer, 4.0, 40.0});
  p.vision.push_back({VisionId::TmPlayer, 3.0, -120.0});
  p.vision.push_back({VisionId::LeftOut, 4.0, 90.0});
  if (with_start) {
    p.referee.push_back(RefereeCommand::FirstHalf);
    p.referee.push_back(RefereeCommand::Start);
  }
  p.datagrams.push_back(encode_datagram(CoachDatagram{0, StrategyData{0}}));
  return p;
}

struct Rig {
  explicit Rig(AgentConfig config = {}, TeamFile team = load_team_file(kConfigs + "teams/baseline.xml")) {
    ScriptedGate g = make_scripted_gate();
    input = g.input;
    output = g.output;
    stack = std::make_unique<AgentStack>(config, std::move(team), std::move(g.gate));
  }
  const CycleTrace& step(int cycle, bool with_frame = true) {
    if (with_frame) input->push(frame(cycle, cycle == 0));
    return stack->cycle(Stamp::from_seconds(cycle * kDt));
  }
  ScriptedInput* input{nullptr};
  RecordingOutput* output{nullptr};
  std::unique_ptr<AgentStack> stack;
};

std::size_t restarts(const AgentStack& s, LayerId layer) { return s.supervisor().restarts(layer); }

TEST(AgentStack, RunsTheControlCycleEndToEnd) {
  Rig rig;
  const CycleTrace& t = rig.step(0);
  EXPECT_EQ(t.world.game.play, PlayState::Running);
  EXPECT_EQ(t.world.owner, BallOwner::Free);
  EXPECT_EQ(rig.stack->team().theta.locals()[static_cast<std::size_t>(t.decision.local)], "GotoBall");
  EXPECT_GT(t.fields[0].magnitude(), 0.0);
  EXPECT_GT(t.motion.speed, 0.0);
  ASSERT_EQ(rig.output->written().size(), 1u);
}

TEST(AgentStack, WithTeamReportsThePlayerTellsItsTeamWhatItSeesOwnsAndDoes) {
  AgentConfig config;
  config.team_reports = true;
  config.health_report_cycles = 3;
  config.player_number = 4;
  Rig rig(config);
  for (int cycle = 0; cycle < 4; ++cycle) {
    const CycleTrace& t = rig.step(cycle);
    const ActuatorCommand& sent = rig.output->written().back();
    ASSERT_EQ(sent.intranet.size(), cycle % 3 == 0 ? 4u : 3u) << cycle;  // Report every third cycle
    std::vector<PlayerDatagram> told;
    for (const RawDatagram& d : sent.intranet) {
      const auto decoded = decode_datagram(d);
      ASSERT_TRUE(decoded.has_value());
      EXPECT_EQ(decoded->sender, AgentType::Player);
      told.push_back(std::get<PlayerDatagram>(decoded->value));
      EXPECT_EQ(told.back().player_number, 4);
    }
    const auto& world = std::get<PlayerWorldData>(told[0].payload);
    const ArplObject& ball = t.world.object(ObjectKind::Ball);
    EXPECT_TRUE(world.ball_seen);
    EXPECT_NEAR(world.ball.distance, ball.distance, 1e-9);
    EXPECT_NEAR(world.ball.angle, ball.angle, 1e-9);
    EXPECT_FALSE(std::get<BallOwningData>(told[1].payload).owning);  // 2.5 m away
    const auto& decision = std::get<DecisionVectorData>(told[2].payload);
    EXPECT_EQ(decision.local, t.decision.local);
    EXPECT_NEAR(decision.decision_vector.distance, t.motion.decision_vector.norm(), 1e-9);
  }
}

TEST(AgentStack, WithoutTeamReportsNothingGoesOnTheIntranet) {
  Rig rig;
  rig.step(0);
  EXPECT_TRUE(rig.output->written().back().intranet.empty());
}

TEST(AgentStack, SameInputsGiveByteIdenticalCommands) {
  Rig a, b;
  for (int c = 0; c < 90; ++c) {
    a.step(c);
    b.step(c);
  }
  ASSERT_EQ(a.output->written().size(), b.output->written().size());
  for (std::size_t i = 0; i < a.output->written().size(); ++i) {
    const ActuatorCommand& x = a.output->written()[i];
    const ActuatorCommand& y = b.output->written()[i];
    EXPECT_EQ(std::memcmp(x.wheel_speeds.data(), y.wheel_speeds.data(), sizeof x.wheel_speeds), 0) << i;
    EXPECT_EQ(x.kick, y.kick);
  }
}

TEST(AgentStack, AnExceptionInOneLayerRestartsOnlyThatLayerAndTheCycleGoesOn) {
  Rig rig;
  for (int c = 0; c < 10; ++c) rig.step(c);
  rig.stack->inject_exception(LayerId::Decision, 1);
  const CycleTrace& failed = rig.step(10);
  EXPECT_FALSE(failed.layer_ok[static_cast<int>(LayerId::Decision)]);
  EXPECT_TRUE(failed.layer_ok[static_cast<int>(LayerId::Gate)]);
  EXPECT_TRUE(failed.layer_ok[static_cast<int>(LayerId::Transfer)]);
  EXPECT_TRUE(failed.motion.emergency);  // the safe fallback this cycle
  EXPECT_EQ(restarts(*rig.stack, LayerId::Decision), 1u);
  for (LayerId other : {LayerId::Gate, LayerId::Transfer, LayerId::Predict, LayerId::WorldModel})
    EXPECT_EQ(restarts(*rig.stack, other), 0u) << to_string(other);
  const CycleTrace& next = rig.step(11);
  EXPECT_TRUE(next.layer_ok[static_cast<int>(LayerId::Decision)]);
  EXPECT_GT(next.motion.speed, 0.0);
  EXPECT_EQ(rig.output->written().size(), 12u);
}

TEST(AgentStack, CameraLossRestartsTheGateAndNothingElse) {
  Rig rig;
  for (int c = 0; c < 30; ++c) rig.step(c);
  const int opens_before = rig.input->opens();
  for (int c = 30; c < 60; ++c) rig.step(c, false);  // one second without a frame
  EXPECT_GE(restarts(*rig.stack, LayerId::Gate), 1u);
  EXPECT_GT(rig.input->opens(), opens_before);
  for (LayerId other : {LayerId::Transfer, LayerId::Predict, LayerId::WorldModel, LayerId::Decision})
    EXPECT_EQ(restarts(*rig.stack, other), 0u) << to_string(other);
  EXPECT_GE(rig.stack->events().count(EventKind::MissedHeartbeat, LayerId::Gate), 1u);
  const CycleTrace& back = rig.step(60);  // frames again
  EXPECT_TRUE(back.world.object(ObjectKind::Ball).visible);
}

TEST(AgentStack, EscalationRestartsTheStackFromTheCheckpoint) {
  AgentConfig config;
  config.supervisor.max_restarts = 2;
  Rig rig(config);
  for (int c = 0; c < 45; ++c) rig.step(c);  // Start was received at cycle 0; checkpoints taken
  ASSERT_EQ(rig.stack->trace().world.game.play, PlayState::Running);
  rig.stack->inject_exception(LayerId::Transfer, 3);
  for (int c = 45; c < 48; ++c) rig.step(c);
  EXPECT_EQ(rig.stack->supervisor().escalations(), 1u);
  EXPECT_EQ(rig.stack->events().count(EventKind::CheckpointRestored), 1u);
  // A fresh Transfer layer would think the game is stopped; the checkpoint says it runs.
  const CycleTrace& t = rig.step(48);
  EXPECT_EQ(t.world.game.play, PlayState::Running);
  EXPECT_EQ(t.world.game.half, Half::First);
}

TEST(AgentStack, ARebootedRobotResumesFromTheCheckpointOnDisk) {
  const auto dir = std::filesystem::temp_directory_path() / ("coulomb-resume-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  AgentConfig config;
  config.checkpoint_path = (dir / "agent.ckpt").string();
  {
    Rig first(config);
    for (int c = 0; c < 40; ++c) first.step(c);  // Start at cycle 0; checkpoints at 0 and ~1 s
    ASSERT_EQ(first.stack->trace().world.game.play, PlayState::Running);
  }
  {
    Rig second(config);  // a new process: nothing in memory, and no Start in its frames
    EXPECT_EQ(second.stack->events().count(EventKind::CheckpointRestored), 1u);
    second.input->push(frame(1, false));
    const CycleTrace& t = second.stack->cycle(Stamp::from_seconds(0.0));
    EXPECT_EQ(t.world.game.play, PlayState::Running);
    EXPECT_EQ(t.world.game.half, Half::First);
  }  // its checkpoint writer is done once it is gone
  std::filesystem::remove_all(dir);
}

TEST(AgentStack, AChangedTreeIsPickedUpAndABrokenOneRejected) {
  const auto dir = std::filesystem::temp_directory_path() / ("coulomb-stack-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string tree_path = (dir / "tree.xml").string();
  std::filesystem::copy_file(kConfigs + "trees/baseline.xml", tree_path, std::filesystem::copy_options::overwrite_existing);
  TeamFile team = load_team_file(kConfigs + "teams/baseline.xml");
  team.tree_path = tree_path;
  AgentConfig config;
  config.tree_poll_cycles = 1;
  Rig rig(config, team);
  rig.step(0);
  EXPECT_EQ(rig.stack->trace().decision.atomic, AtomicDecision::MoveNHandleOn);

  auto rewrite = [&](const std::string& from, const std::string& to, int bump) {
    std::ifstream in(tree_path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find(from), from.size(), to);
    std::ofstream(tree_path) << text;
    std::filesystem::last_write_time(tree_path, std::filesystem::last_write_time(tree_path) + std::chrono::seconds(bump));
  };
  rewrite("<atomic name=\"MoveNHandleOn\"/>\n  </local>", "<atomic name=\"Move\"/>\n  </local>", 1);
  rig.step(1);
  EXPECT_EQ(rig.stack->events().count(EventKind::TreeReloaded), 1u);
  EXPECT_EQ(rig.stack->trace().decision.atomic, AtomicDecision::Move);

  rewrite("<atomic name=\"Move\"/>\n  </local>", "<atomic name=\"Moonwalk\"/>\n  </local>", 2);
  rig.step(2);
  EXPECT_EQ(rig.stack->events().count(EventKind::TreeRejected), 1u);
  EXPECT_NE(rig.stack->events().events().back().detail.find("unknown atomic decision 'Moonwalk'"), std::string::npos);
  EXPECT_EQ(rig.stack->trace().decision.atomic, AtomicDecision::Move);  // the last good tree
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coulomb
