#include "coulomb/env/referee.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "env_fixtures.h"

namespace coulomb {
namespace {

template <typename Commands>
bool has(const Commands& c, RefereeCommand x) { return std::find(c.begin(), c.end(), x) != c.end(); }

struct Rig {
  Rig() : sim(test::msl()), referee(sim.scene(), 600.0) {
    RefereeCommands issued;
    referee.update(sim, -1, issued);  // first half, Magenta kicks off
    EXPECT_TRUE(has(issued, RefereeCommand::FirstHalf));
    EXPECT_TRUE(has(issued, RefereeCommand::KickOffMagenta));
    advance(sim.scene().setup_seconds + 0.1, -1);
    EXPECT_TRUE(referee.playing());
  }
  std::vector<RefereeCommand> advance(double seconds, int last_touch) {
    std::vector<RefereeCommand> all;
    const double until = sim.time() + seconds;
    while (sim.time() < until) {
      RefereeCommands issued;
      referee.update(sim, last_touch, issued);
      for (auto c : issued) all.push_back(c);
      for (int i = 0; i < sim.scene().physics.control_steps; ++i) sim.step();
    }
    return all;
  }
  RefereeCommands ball_at(const Vec2& p, int last_touch) {
    sim.set_ball(p, {0.0, 0.0});
    RefereeCommands issued;
    referee.update(sim, last_touch, issued);
    return issued;
  }
  Simulation sim;
  Referee referee;
};

TEST(Referee, StartsWithAKickOffAndStartsPlayAfterTheSetupTime) {
  Rig rig;  // the constructor checks FirstHalf, KickOffMagenta and Start
  EXPECT_EQ(rig.referee.last_command(), RefereeCommand::Start);
}

TEST(Referee, BallOverASideLineIsAThrowInForTheOtherTeam) {
  Rig rig;
  const RefereeCommands c = rig.ball_at({2.0, 6.4}, 0);  // Magenta touched it last
  EXPECT_TRUE(has(c, RefereeCommand::Stop));
  EXPECT_TRUE(has(c, RefereeCommand::ThrowinCyan));
  EXPECT_NEAR(rig.sim.ball_position().y(), 6.0 - 0.3, 1e-9);  // placed on the line
  EXPECT_EQ(rig.referee.stats().set_pieces[1][static_cast<int>(SetPiece::ThrowIn)], 1);
}

TEST(Referee, OverTheGoalLineIsAGoalKickIfTheAttackersTouchedItLast) {
  Rig rig;  // first half: Magenta (0) attacks +x
  const RefereeCommands c = rig.ball_at({9.4, 3.0}, 0);
  EXPECT_TRUE(has(c, RefereeCommand::GoalKickCyan));
  EXPECT_GT(rig.sim.ball_position().x(), 7.0);
}

TEST(Referee, OverTheGoalLineIsACornerIfTheDefendersTouchedItLast) {
  Rig rig;
  const RefereeCommands c = rig.ball_at({9.4, 3.0}, 1);
  EXPECT_TRUE(has(c, RefereeCommand::CornerMagenta));
  EXPECT_NEAR(rig.sim.ball_position().x(), 9.0 - 0.3, 1e-9);
  EXPECT_NEAR(rig.sim.ball_position().y(), 6.0 - 0.3, 1e-9);
}

TEST(Referee, AGoalCountsAndTheConcedingTeamKicksOff) {
  Rig rig;
  const RefereeCommands c = rig.ball_at({9.3, 0.2}, 0);
  EXPECT_TRUE(has(c, RefereeCommand::GoalMagenta));
  EXPECT_TRUE(has(c, RefereeCommand::KickOffCyan));
  EXPECT_EQ(rig.referee.stats().goals[0], 1);
  EXPECT_NEAR(rig.sim.ball_position().norm(), 0.0, 1e-9);
  EXPECT_FALSE(rig.referee.playing());
  const auto later = rig.advance(rig.sim.scene().setup_seconds + 0.1, -1);
  EXPECT_TRUE(has(later, RefereeCommand::Start));
}

TEST(Referee, AStalemateEndsInADroppedBall) {
  Rig rig;
  rig.sim.set_ball({3.0, 1.0}, {0.0, 0.0});
  const auto c = rig.advance(rig.sim.scene().stalemate_seconds + 0.5, -1);
  EXPECT_TRUE(has(c, RefereeCommand::DroppedBall));
  EXPECT_EQ(rig.referee.stats().dropped_balls, 1);
}

TEST(Referee, TeamsChangeEndsAtHalfTimeAndTheGameEnds) {
  Simulation sim(test::msl());
  Referee referee(sim.scene(), 20.0);
  std::vector<RefereeCommand> all;
  while (!referee.ended()) {
    RefereeCommands issued;
    referee.update(sim, -1, issued);
    for (auto c : issued) all.push_back(c);
    if (referee.half() == 2) {
      EXPECT_EQ(referee.attack_sign(0), -1);
    }
    for (int i = 0; i < sim.scene().physics.control_steps; ++i) sim.step();
  }
  EXPECT_TRUE(has(all, RefereeCommand::HalfTime));
  EXPECT_TRUE(has(all, RefereeCommand::SecondHalf));
  EXPECT_TRUE(has(all, RefereeCommand::KickOffCyan));
  EXPECT_TRUE(has(all, RefereeCommand::EndGame));
  EXPECT_NEAR(sim.time(), 20.0, 0.1);
}

TEST(Referee, TheNonKickingTeamIsKeptAtTheMinimumDistance) {
  Rig rig;
  rig.sim.set_robot_pose(7, {2.0, 5.0, 0.0});  // a Cyan robot right next to the throw-in spot
  rig.ball_at({2.0, 6.4}, 1);                  // Cyan touched last: Magenta's throw-in
  rig.sim.set_robot_pose(7, {2.0, 5.2, 0.0});
  rig.advance(rig.sim.scene().setup_seconds + 0.1, -1);
  const Pose2 p = rig.sim.robot_pose(7);
  EXPECT_GE(std::hypot(p.x - 2.0, p.y - 5.7), rig.sim.scene().min_distance);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Referee, InTheSecondHalfAGoalAtPlusXIsCyans) {
  Simulation sim(test::msl());
  Referee referee(sim.scene(), 20.0);
  while (referee.half() < 2 || !referee.playing()) {
    RefereeCommands issued;
    referee.update(sim, -1, issued);
    for (int i = 0; i < sim.scene().physics.control_steps; ++i) sim.step();
  }
  sim.set_ball({9.3, 0.1}, {0.0, 0.0});
  RefereeCommands issued;
  referee.update(sim, 1, issued);
  EXPECT_TRUE(has(issued, RefereeCommand::GoalCyan));
  EXPECT_TRUE(has(issued, RefereeCommand::KickOffMagenta));
  EXPECT_EQ(referee.stats().goals[1], 1);
}

}  // namespace
}  // namespace coulomb
