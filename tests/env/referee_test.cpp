#include "coulomb/env/referee.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "coulomb/env/field_frame.h"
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

TEST(Referee, ARobotStillInTheWayWhenTheSetUpTimeIsOutIsMovedOutOfItNeverIntoAnOverlap) {
  Rig rig;
  rig.sim.set_robot_pose(7, {2.0, 5.0, 0.0});  // a Cyan robot right next to the throw-in spot
  rig.sim.set_robot_pose(8, {2.0, 1.6, 0.0});  // and one where the first would go
  rig.ball_at({2.0, 6.4}, 1);                  // Cyan touched last: Magenta's throw-in
  const auto early = rig.advance(rig.sim.scene().setup_seconds - 0.2, -1);
  EXPECT_FALSE(has(early, RefereeCommand::Start));  // it waits for the robots ...
  const auto later = rig.advance(0.4, -1);
  EXPECT_TRUE(has(later, RefereeCommand::Start));   // ... until the set-up time is out
  const double R = rig.sim.scene().robot.radius;
  const Pose2 p = rig.sim.robot_pose(7);
  EXPECT_GE(std::hypot(p.x - 2.0, p.y - 5.7) - R, rig.sim.scene().min_distance);
  for (int a = 0; a < kRobots; ++a)
    for (int b = a + 1; b < kRobots; ++b) {
      const Pose2 pa = rig.sim.robot_pose(a), pb = rig.sim.robot_pose(b);
      EXPECT_GE(std::hypot(pa.x - pb.x, pa.y - pb.y), 2 * R) << a << " and " << b << " overlap";
    }
  EXPECT_EQ(rig.referee.stats().repositioned, 1);
}

TEST(Referee, ARobotMovedOutOfTheWayIsPlacedInsideTheLinesNotBehindThem) {
  Rig rig;
  rig.sim.set_robot_pose(7, {8.9, 4.5, 0.0});  // a Cyan robot by the corner, inside the distance
  rig.ball_at({9.4, 4.0}, 1);                  // Cyan touched last: Magenta's corner
  rig.advance(rig.sim.scene().setup_seconds + 0.2, -1);
  const Pose2 p = rig.sim.robot_pose(7);
  const double R = rig.sim.scene().robot.radius;
  const Vec2 spot = rig.sim.ball_position();
  EXPECT_GE(std::hypot(p.x - spot.x(), p.y - spot.y()) - R, rig.sim.scene().min_distance);
  EXPECT_LE(std::abs(p.x), rig.sim.scene().field.length / 2 - R + 1e-9);
  EXPECT_LE(std::abs(p.y), rig.sim.scene().field.width / 2 - R + 1e-9);
}

TEST(Referee, PlayStartsAsSoonAsEveryRobotStandsLegally) {
  Rig rig;
  for (int r = 0; r < kRobots; ++r) rig.sim.set_robot_pose(r, {-8.0 + 1.6 * r, -5.0, 0.0});
  rig.ball_at({2.0, 6.4}, 1);  // a throw-in far from everybody
  const auto c = rig.advance(rig.sim.scene().min_setup_seconds + 0.1, -1);
  EXPECT_TRUE(has(c, RefereeCommand::Start));
  EXPECT_EQ(rig.referee.stats().repositioned, 0);
}

TEST(Referee, AfterAGoalTheKickOffWaitsForEveryRobotInItsOwnHalf) {
  Rig rig;  // first half: Magenta defends -x; a goal for Magenta, Cyan kicks off
  rig.ball_at({9.3, 0.2}, 0);
  rig.sim.set_robot_pose(6, {-4.0, 2.0, 0.0});  // a Cyan robot in Magenta's half
  const auto early = rig.advance(rig.sim.scene().setup_seconds - 0.2, -1);
  EXPECT_FALSE(has(early, RefereeCommand::Start));
  rig.sim.set_robot_pose(6, {3.0, 2.0, 0.0});  // it drives back
  for (int r = 0; r < kPlayersPerTeam; ++r) {  // and Magenta stays clear of the circle
    const Pose2 p = rig.sim.robot_pose(r);
    if (std::hypot(p.x, p.y) < 3.5 || p.x > 0) rig.sim.set_robot_pose(r, {-4.0, -4.0 + 1.5 * r, 0.0});
  }
  EXPECT_TRUE(has(rig.advance(0.2, -1), RefereeCommand::Start));
}

struct Playing : Rig {
  // Everyone away from the ball, in play, the restart's protection over.
  Playing() {
    for (int r = 0; r < kRobots; ++r) set(r, {-8.0 + 1.6 * r, -5.0});
    sim.set_ball({0.0, 3.0}, {0.0, 0.0});
    advance(sim.scene().restart_seconds + 0.1, -1);
  }
  void set(int r, Vec2 p) { sim.set_robot_pose(r, {p.x(), p.y(), 0.0}); }
  // One cycle with robot `driver` driving at `v` (field frame), the others still.
  RefereeCalls drive(int driver, Vec2 v, const RefereeInput& in = {}) {
    RefereeCalls calls;
    RefereeCommands issued;
    referee.update(sim, in, issued, calls);
    for (int i = 0; i < sim.scene().physics.control_steps; ++i) {
      for (int r = 0; r < kRobots; ++r) sim.command_robot(r, r == driver ? v.x() : 0.0, r == driver ? v.y() : 0.0, 0.0);
      sim.step();
    }
    return calls;
  }
};

TEST(Referee, DrivingIntoAnOpponentFastIsChargingAndGivesTheOtherTeamAFreeKick) {
  Playing rig;
  rig.set(1, {0.0, 0.0});
  rig.set(6, {2.0, 0.0});
  RefereeCalls seen;
  for (int k = 0; k < 40 && seen.empty(); ++k) seen = rig.drive(1, {2.5, 0.0});
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].foul, Foul::Pushing);
  EXPECT_EQ(seen[0].offender, 1);
  EXPECT_EQ(seen[0].victim, 6);
  EXPECT_EQ(seen[0].restart, SetPiece::FreeKick);
  EXPECT_GT(seen[0].impulse, rig.sim.scene().push_speed * rig.sim.scene().robot.mass);
  EXPECT_EQ(rig.referee.last_command(), RefereeCommand::FreeKickCyan);
  // Where it happened, beside the two robots (never inside one).
  EXPECT_LT(std::hypot(rig.sim.ball_position().x() - seen[0].x, rig.sim.ball_position().y() - seen[0].y), 0.8);
  EXPECT_EQ(rig.referee.stats().fouls[0][static_cast<std::size_t>(Foul::Pushing)], 1);
}

TEST(Referee, ABumpAtWalkingPaceIsNoFoul) {
  Playing rig;
  rig.set(1, {0.0, 0.0});
  rig.set(6, {1.0, 0.0});
  for (int k = 0; k < 20; ++k) EXPECT_TRUE(rig.drive(1, {0.4, 0.0}).empty()) << "cycle " << k;
}

TEST(Referee, CarryingTheBallBeyondTheLimitIsAFoul) {
  Playing rig;
  rig.set(2, {-3.0, 0.0});
  RefereeInput holding{0, 2, 2};
  RefereeCalls seen;
  for (int k = 0; k < 90 && seen.empty(); ++k) seen = rig.drive(2, {2.0, 0.0}, holding);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].foul, Foul::Carrying);
  EXPECT_EQ(seen[0].offender, 2);
  EXPECT_NEAR(rig.sim.robot_pose(2).x, -3.0 + rig.sim.scene().carry_limit, 0.2);
  EXPECT_EQ(rig.referee.last_command(), RefereeCommand::FreeKickCyan);
}

TEST(Referee, AFieldPlayerInItsOwnGoalAreaIsAFoulButTheKeeperIsNot) {
  Playing rig;
  rig.set(0, {-8.8, 0.5});  // Magenta's keeper, first half: own goal at -x
  for (int k = 0; k < 45; ++k) EXPECT_TRUE(rig.drive(-1, {0.0, 0.0}).empty());
  rig.set(3, {-8.7, -0.8});  // a Magenta defender
  RefereeCalls seen;
  for (int k = 0; k < 45 && seen.empty(); ++k) seen = rig.drive(-1, {0.0, 0.0});
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].foul, Foul::GoalAreaDefender);
  EXPECT_EQ(rig.referee.last_command(), RefereeCommand::FreeKickCyan);
}

// A free kick to Magenta at the edge of Cyan's penalty area (a Cyan defender stayed in its goal
// area), with Cyan's keeper (robot 5, defending +x in the first half) at `keeper`.
struct FreeKickNearCyansGoal : Playing {
  explicit FreeKickNearCyansGoal(Vec2 keeper) {
    set(5, keeper);
    set(8, {8.7, -0.8});
    RefereeCalls seen;
    for (int k = 0; k < 45 && seen.empty(); ++k) seen = drive(-1, {0.0, 0.0});
    EXPECT_EQ(seen.size(), 1u);
    EXPECT_EQ(referee.last_command(), RefereeCommand::FreeKickMagenta);
    set(8, {3.0, -5.0});  // the defender leaves the distance
  }
  double keeper_to_ball() const {
    const Pose2 k = sim.robot_pose(5);
    return std::hypot(k.x - sim.ball_position().x(), k.y - sim.ball_position().y()) - sim.scene().robot.radius;
  }
};

TEST(Referee, AtAFreeKickNearItsGoalTheKeeperMayStayOnItsGoalLineWithinTheDistance) {
  FreeKickNearCyansGoal rig({8.8, 0.3});
  ASSERT_LT(rig.keeper_to_ball(), rig.sim.scene().min_distance);
  const auto c = rig.advance(rig.sim.scene().setup_seconds + 0.2, -1);
  EXPECT_TRUE(has(c, RefereeCommand::Start));
  EXPECT_NEAR(rig.sim.robot_pose(5).x, 8.8, 0.05);  // not moved away
  EXPECT_NEAR(rig.sim.robot_pose(5).y, 0.3, 0.05);
  EXPECT_EQ(rig.referee.stats().repositioned, 0);
}

TEST(Referee, AKeeperWithinTheDistanceOffItsGoalLineIsMovedOntoIt) {
  FreeKickNearCyansGoal rig({7.7, 0.0});
  ASSERT_LT(rig.keeper_to_ball(), rig.sim.scene().min_distance);
  rig.advance(rig.sim.scene().setup_seconds + 0.2, -1);
  const Pose2 k = rig.sim.robot_pose(5);
  EXPECT_GE(k.x, rig.sim.scene().field.length / 2 - kKeeperOnGoalLine);
  EXPECT_LE(std::abs(k.y), rig.sim.scene().field.goal_width / 2);
  EXPECT_EQ(rig.referee.stats().repositioned, 1);
}

TEST(Referee, TheTakerIsProtectedUntilTheBallIsInPlay) {
  Playing rig;
  rig.ball_at({2.0, 6.4}, 1);  // Magenta's throw-in
  rig.advance(rig.sim.scene().min_setup_seconds + 0.1, -1);
  ASSERT_TRUE(rig.referee.restart_protected());
  RefereeCalls calls;
  RefereeCommands issued;
  rig.referee.update(rig.sim, {1, 7, -1}, issued, calls);  // Cyan's robot 7 plays it first
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].foul, Foul::Encroachment);
  EXPECT_TRUE(has(issued, RefereeCommand::ThrowinMagenta));  // retaken
  rig.advance(rig.sim.scene().min_setup_seconds + 0.1, -1);
  rig.sim.set_ball({2.5, 5.7}, {0.0, 0.0});  // the taker plays it half a metre
  rig.advance(0.05, -1);
  EXPECT_FALSE(rig.referee.restart_protected());
}

TEST(Referee, TheBallIsPlacedBesideARobotStandingOnItsSpot) {
  Rig rig;
  rig.sim.set_robot_pose(4, {2.0, 5.7, 0.0});  // a Magenta robot on the throw-in spot
  rig.ball_at({2.0, 6.4}, 1);
  const Pose2 p = rig.sim.robot_pose(4);
  const Vec2 b = rig.sim.ball_position();
  EXPECT_GE(std::hypot(p.x - b.x(), p.y - b.y()), rig.sim.scene().robot.radius + rig.sim.scene().ball.radius);
}

TEST(Referee, TheBallIsPlacedOnTheFieldsSideOfAKeeperStandingOnItsGoalKickSpot) {
  Rig rig;
  const double L = rig.sim.scene().field.length / 2;
  // Cyan's goal kick, from 1 m in front of the goal Magenta shot wide of.
  rig.sim.set_robot_pose(5, {L - 1.0, 0.0, kPi});  // its keeper on the spot, facing the field
  rig.ball_at({L + 0.3, 2.0}, 0);                  // Magenta's ball over Cyan's goal line
  const Vec2 b = rig.sim.ball_position();
  ASSERT_NEAR(std::abs(b.y()), 0.0, 0.5);
  EXPECT_LT(b.x(), L - 1.0 - rig.sim.scene().robot.radius);  // in front of the keeper, not between it and its goal
  // A keeper a little in front of its spot leaves the goal side free first: the ball still goes
  // in front of it.
  Rig again;
  again.sim.set_robot_pose(5, {L - 1.1, 0.0, kPi});
  again.ball_at({L + 0.3, -2.0}, 0);
  EXPECT_LT(again.sim.ball_position().x(), L - 1.1 - again.sim.scene().robot.radius)
      << "keeper at " << again.sim.robot_pose(5).x << "," << again.sim.robot_pose(5).y << " ball " << again.sim.ball_position().transpose();
}

TEST(Referee, ABallPushedOffItsSpotGoesBackAtRestNeverIntoARobotAndPlayWaitsForIt) {
  Rig rig;
  rig.sim.set_robot_pose(4, {2.0, 5.7, 0.0});
  rig.ball_at({2.0, 6.4}, 1);  // a throw-in for Magenta: the ball goes beside the robot
  ASSERT_FALSE(rig.referee.playing());
  const Vec2 spot = rig.sim.ball_position();
  // A taker stands on the spot with the ball pushed 0.3 m off it: the ball is left alone (put
  // back, it would be inside the taker's body, and the contact would shoot it out), and play
  // does not restart while it lies off its spot, though every robot stands legally.
  rig.sim.set_robot_pose(4, {spot.x(), spot.y(), 0.0});
  rig.sim.set_robot_pose(7, {4.5, -4.0, 0.0});  // the one Cyan robot within the distance
  const Vec2 pushed = spot + Vec2(0.3, -0.3);
  rig.sim.set_ball(pushed, {0.0, 0.0});
  rig.advance(rig.sim.scene().min_setup_seconds + 0.5, 1);
  EXPECT_FALSE(rig.referee.playing());
  EXPECT_LT((rig.sim.ball_position() - pushed).norm(), 0.01);
  // Once the spot is free the ball is put back on it, and play restarts.
  rig.sim.set_robot_pose(4, {spot.x() - 1.5, spot.y() - 1.5, 0.0});
  const std::vector<RefereeCommand> issued = rig.advance(0.1, 1);
  EXPECT_TRUE(has(issued, RefereeCommand::Start));
  EXPECT_LT((rig.sim.ball_position() - spot).norm(), 0.01);
}

TEST(Referee, AtTheSetUpsEndABallStillOffItsSpotIsPlacedBesideTheRobotOnItAndPlayStartsWithItLyingThere) {
  Rig rig;
  rig.sim.set_robot_pose(4, {2.0, 5.7, 0.0});
  rig.ball_at({2.0, 6.4}, 1);  // a throw-in for Magenta
  const Vec2 spot = rig.sim.ball_position();
  rig.sim.set_robot_pose(4, {spot.x(), spot.y(), 0.0});  // the taker stays on the spot
  rig.sim.set_robot_pose(7, {4.5, -4.0, 0.0});
  rig.sim.set_ball(spot + Vec2(0.3, -0.3), {0.0, 0.0});
  const double reach = rig.sim.scene().robot.radius + rig.sim.scene().ball.radius;
  Vec2 before_start(0.0, 0.0);
  bool started = false;
  for (int cycle = 0; cycle < 300 && !started; ++cycle) {
    const Vec2 lying = rig.sim.ball_position();  // where the ball lay through the last cycle
    RefereeCommands issued;
    rig.referee.update(rig.sim, 1, issued);
    started = has(issued, RefereeCommand::Start);
    if (started) before_start = lying;
    for (int i = 0; i < rig.sim.scene().physics.control_steps; ++i) rig.sim.step();
  }
  ASSERT_TRUE(started);
  const Pose2 taker = rig.sim.robot_pose(4);
  EXPECT_GE((before_start - Vec2(taker.x, taker.y)).norm(), reach);  // beside the taker, not in it
  EXPECT_LT((before_start - rig.sim.ball_position()).norm(), 0.05);   // and still there at Start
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

namespace coulomb {
namespace {

TEST(Referee, ARobotStrandedBeyondTheLinesIsBroughtBackToALegalPlace) {
  Rig rig;
  for (int r = 0; r < kRobots; ++r) rig.sim.set_robot_pose(r, {-8.0 + 1.6 * r, 5.0, 0.0});
  rig.sim.set_robot_pose(8, {-9.75, -6.75, 0.0});  // Cyan, in the corner behind the lines
  ASSERT_TRUE(has(rig.ball_at({-8.5, -6.4}, 1), RefereeCommand::ThrowinMagenta));
  rig.advance(rig.sim.scene().setup_seconds + 0.2, -1);
  const Pose2 p = rig.sim.robot_pose(8);
  const Vec2 b = rig.sim.ball_position();
  EXPECT_GE(std::hypot(p.x - b.x(), p.y - b.y()) - rig.sim.scene().robot.radius, rig.sim.scene().min_distance);
}

}  // namespace
}  // namespace coulomb
