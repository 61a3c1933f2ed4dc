#include "coulomb/env/match_stats.h"

#include <gtest/gtest.h>

#include <vector>

namespace coulomb {
namespace {

// A scripted game in the first half: Magenta (robots 0-4) attacks +x.
struct Script {
  std::vector<PlayFrame> frames;
  PlayFrame next;
  Script() {
    next.half = 1;
    next.playing = true;
    for (int r = 0; r < kFrameRobots; ++r) next.robots[static_cast<std::size_t>(r)] = {-8.0 + r, 5.0, 0.0, 0.0, 0.0, 0.0};
  }
  // One cycle with the ball at (x, y) and, optionally, a robot touching it.
  PlayFrame& cycle(double x, double y, int touch = -1) {
    next.t += 1.0 / 30;
    next.ball = {x, y, 0.11, 0.0, 0.0, 0.0};
    next.touch = touch;
    frames.push_back(next);
    next.issued.clear();
    next.calls.clear();
    next.kicker = -1;
    return frames.back();
  }
  MatchStatistics stats() const { return statistics_of(frames, StatsRules{}); }
};

TEST(MatchStats, APassIsATeammateReceivingAfterAtLeastOneAndAHalfMetres) {
  Script s;
  s.cycle(0.0, 0.0, 1);
  s.cycle(0.5, 0.0, 1);     // robot 1 takes the ball on to 0.5 m and lets it go there
  s.cycle(1.2, 0.0);
  s.cycle(2.1, 0.0, 2);     // 1.6 m later robot 2 receives: a pass
  s.cycle(2.4, 0.0, 3);     // 0.3 m on: a touch, not a pass
  s.cycle(4.5, 0.0, 7);     // an opponent: possession changes
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.teams[0].passes_completed, 1);
  EXPECT_EQ(m.teams[1].passes_completed, 0);
  EXPECT_EQ(m.possession_changes, 1);
}

TEST(MatchStats, GoalsAreShotsScramblesOrOwnGoalsByTheLastTouch) {
  Script s;
  s.cycle(4.0, 0.0, 1);  // a shot from 5 m
  s.cycle(8.0, 0.0);
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);
  s.cycle(7.5, 0.3, 2);  // from 1.5 m: a scramble
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);
  s.cycle(8.5, 0.0, 6);  // a Cyan defender touches last: an own goal for Magenta
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.teams[0].goals, 3);
  EXPECT_EQ(m.teams[0].goals_shot, 1);
  EXPECT_EQ(m.teams[0].goals_scramble, 1);
  EXPECT_EQ(m.teams[0].own_goals_for, 1);
}

TEST(MatchStats, EveryGoalIsListedWithItsMomentKindAndLastTouchForTheReplayViewer) {
  Script s;
  s.cycle(4.0, 0.0, 1);
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);
  s.cycle(8.5, 0.0, 6);  // Cyan's c2 plays it into its own net
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  const double own_goal_at = s.cycle(9.2, 0.0).t;
  MatchStatistics m = s.stats();
  ASSERT_EQ(m.goal_events.size(), 2u);
  EXPECT_EQ(m.goal_events[0].kind, GoalKind::Shot);
  EXPECT_EQ(m.goal_events[0].last_touch, 1);
  EXPECT_NEAR(m.goal_events[0].distance, 5.0, 1e-9);
  EXPECT_EQ(m.goal_events[1].kind, GoalKind::OwnGoal);
  EXPECT_EQ(m.goal_events[1].scorer, 0);
  EXPECT_DOUBLE_EQ(m.goal_events[1].t, own_goal_at);
  // Added up, a second match's goals keep their match.
  m.merge(s.stats());
  ASSERT_EQ(m.goal_events.size(), 4u);
  EXPECT_EQ(m.goal_events[3].match, 1);
  const std::string listed = format_goal_events(m, {"a.jsonl", "b.jsonl"}, {"home", "away"});
  EXPECT_NE(listed.find("a.jsonl#t=0.07&sel=m2  shot"), std::string::npos) << listed;
  EXPECT_NE(listed.find("b.jsonl#t=0.13&sel=c2  own goal  for home, last touch c2 at 0.5 m"), std::string::npos) << listed;
  EXPECT_NE(statistics_json(m, {"home", "away"}).find("\"kind\": \"own goal\""), std::string::npos);
}

TEST(MatchStats, AShotOnTargetThatADefenderDeflectsInIsTheShootersGoalNotAnOwnGoal) {
  Script s;
  PlayFrame& kick = s.cycle(5.0, 0.0, 1);
  kick.kicker = 1;
  kick.ball = {5.0, 0.0, 0.11, 6.0, 0.0, 0.0};
  s.cycle(8.6, 0.0, 5);  // the keeper gets a touch on it ...
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);     // ... and it goes in
  s.cycle(8.5, 0.0, 6);  // a defender's own play into the net is an own goal
  s.next.holder = 6;
  s.cycle(8.6, 0.0, 6);
  s.next.holder = -1;
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.teams[0].goals, 2);
  EXPECT_EQ(m.teams[0].goals_shot, 1);
  EXPECT_EQ(m.teams[0].own_goals_for, 1);
}

TEST(MatchStats, AShotKickedPointBlankPastADefendersMouthIsStillTheShootersOnceItIsOff) {
  Script s;
  s.next.holder = 1;
  s.cycle(7.3, 0.0, 1);
  // Kicked with the defender's mouth against the ball: the kick's frame finds it held there.
  s.next.holder = 6;
  PlayFrame& kick = s.cycle(7.6, 0.0, 6);
  kick.kicker = 1;
  kick.ball = {7.6, 0.0, 0.11, 5.0, 0.5, 0.0};
  s.next.holder = -1;
  s.cycle(8.2, 0.1, 7);  // off another defender ...
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.2);  // ... and in
  // Held by a defender in a later cycle, the shot is over: what goes in then is theirs.
  s.next.holder = 1;
  s.cycle(6.0, 0.0, 1);
  PlayFrame& second = s.cycle(6.0, 0.0, 1);
  second.kicker = 1;
  second.ball = {6.0, 0.0, 0.11, 5.0, 0.0, 0.0};
  s.next.holder = 6;
  s.cycle(7.0, 0.0, 6);
  s.next.holder = -1;
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.0);
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.teams[0].goals, 2);
  EXPECT_EQ(m.teams[0].goals_scramble, 1);  // from 1.4 m: the shooter's, a scramble
  EXPECT_EQ(m.teams[0].own_goals_for, 1);
}

TEST(MatchStats, AShotFromBesideTheLineThatCrossesItInTheCycleItIsKickedIsStillAShot) {
  Script s;
  s.cycle(8.85, 0.5, 1);
  // Kicked from 0.15 m out, the keeper touching it on the way: the frame, at the cycle's
  // end, already holds the ball beyond the line.
  PlayFrame& kick = s.cycle(9.01, 0.42, 5);
  kick.kicker = 1;
  kick.ball = {9.01, 0.42, 0.11, 2.4, -0.5, 0.0};
  s.next.issued.push_back(RefereeCommand::GoalMagenta);
  s.cycle(9.2, 0.4);
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.teams[0].shots_on_target, 1);
  EXPECT_EQ(m.teams[0].goals, 1);
  EXPECT_EQ(m.teams[0].own_goals_for, 0);  // the keeper's touch deflected a shot
  EXPECT_EQ(m.teams[0].goals_scramble, 1);
}

TEST(MatchStats, AKickAimedBetweenThePostsIsAShotAndTheKeepersTouchASave) {
  Script s;
  PlayFrame& kick = s.cycle(3.0, 0.0, 1);
  kick.kicker = 1;
  kick.ball = {3.0, 0.0, 0.11, 6.0, 0.3, 0.0};  // heading for y = 0.3 at the line
  s.cycle(8.0, 0.25, 5);  // Cyan's keeper (robot 5) stops it
  PlayFrame& wide = s.cycle(3.0, 0.0, 2);
  wide.kicker = 2;
  wide.ball = {3.0, 0.0, 0.11, 6.0, 3.0, 0.0};  // 3 m wide
  PlayFrame& high = s.cycle(3.0, 0.0, 3);
  high.kicker = 3;
  high.ball = {3.0, 0.0, 0.11, 6.0, 0.0, 6.0};  // over the bar
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.teams[0].shots, 2);
  EXPECT_EQ(m.teams[0].shots_on_target, 1);
  EXPECT_EQ(m.teams[1].saves, 1);
  EXPECT_EQ(m.teams[0].passes_attempted, 1);
}

TEST(MatchStats, ACarryBeyondTheLimitIsCountedAndSoIsTheCall) {
  Script s;
  for (int k = 0; k <= 40; ++k) {  // robot 1 carries the ball 4 m
    s.next.holder = 1;
    s.next.robots[1].x = 0.1 * k;
    s.cycle(0.1 * k + 0.3, 0.0, 1);
  }
  s.next.holder = -1;
  s.cycle(5.0, 0.0);
  for (int k = 0; k <= 40; ++k) {  // robot 6 too, and the referee calls it
    s.next.holder = 6;
    s.next.robots[6].x = -0.1 * k;
    if (k == 35) s.next.calls.push_back({Foul::Carrying, 6, -1, 0.0, 0.0, SetPiece::FreeKick, 0.0});
    s.cycle(-0.1 * k - 0.3, 0.0, 6);
  }
  const MatchStatistics m = s.stats();  // the second carry ends with the match
  EXPECT_EQ(m.teams[0].carries_over_limit, 1);
  EXPECT_EQ(m.teams[0].carries_over_limit_uncalled, 1);
  EXPECT_EQ(m.teams[1].carries_over_limit, 1);
  EXPECT_EQ(m.teams[1].carries_over_limit_uncalled, 0);
  EXPECT_EQ(m.teams[1].fouls[static_cast<std::size_t>(Foul::Carrying)], 1);
  EXPECT_NEAR(m.longest_carry, 4.0, 1e-9);
}

TEST(MatchStats, ACarryOfTheLimitReadFromMillimetreFramesIsNotOverItButTwoMillimetresMoreIs) {
  // Rounded to the log's millimetre, a carry the referee measured at exactly 3 m read 3.0001 m.
  auto carry = [](double metres) {
    Script s;
    s.next.holder = 1;
    s.next.robots[1].x = 0.0;
    s.cycle(0.3, 0.0, 1);
    s.next.robots[1].x = metres;
    s.cycle(metres + 0.3, 0.0, 1);
    s.next.holder = -1;
    s.cycle(metres + 1.0, 0.0);
    return s.stats().teams[0].carries_over_limit;
  };
  EXPECT_EQ(carry(3.0001), 0);
  EXPECT_EQ(carry(3.002), 1);
}

TEST(MatchStats, ARestartWithAnOpponentInsideTheDistanceAtStartIsAnEncroachment) {
  Script s;
  s.next.playing = false;
  s.next.issued.push_back(RefereeCommand::FreeKickMagenta);
  s.cycle(0.0, 0.0);
  s.next.robots[6] = {2.5, 0.0, 0.0, 0.0, 0.0, 0.0};  // body 2.25 m from the ball
  s.next.issued.push_back(RefereeCommand::Start);
  s.next.playing = true;
  s.cycle(0.0, 0.0);
  s.cycle(0.0, 0.0, 6);  // and the opponent touches it first
  s.next.playing = false;
  s.next.issued.push_back(RefereeCommand::ThrowinCyan);
  s.cycle(0.0, 0.0);
  s.next.robots[6] = {-8.0 + 6, 5.0, 0.0, 0.0, 0.0, 0.0};
  for (int r = 0; r < 5; ++r) s.next.robots[static_cast<std::size_t>(r)].y = 5.0;  // Magenta 5 m away
  s.next.issued.push_back(RefereeCommand::Start);
  s.next.playing = true;
  s.cycle(0.0, 0.0);
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.restarts, 2);
  EXPECT_EQ(m.restarts_encroached, 1);
  EXPECT_EQ(m.restarts_opponent_first, 1);
  EXPECT_EQ(m.teams[0].restarts[static_cast<std::size_t>(SetPiece::FreeKick)], 1);
}

TEST(MatchStats, TheKeeperOnItsGoalLineMayStandWithinTheDistance) {
  Script s;  // first half: Cyan's keeper (robot 5) defends +x
  auto free_kick_with_keeper_at = [&](double x, double y) {
    s.next.playing = false;
    s.next.issued.push_back(RefereeCommand::FreeKickMagenta);
    s.cycle(6.75, 0.5);
    s.next.robots[5] = {x, y, 0.0, 0.0, 0.0, 0.0};
    s.next.issued.push_back(RefereeCommand::Start);
    s.next.playing = true;
    s.cycle(6.75, 0.5);
  };
  free_kick_with_keeper_at(8.8, 0.3);  // on its line, 2.1 m from the ball (Law 13)
  EXPECT_EQ(s.stats().restarts_encroached, 0);
  free_kick_with_keeper_at(7.7, 0.0);  // off its line, as near: encroaching
  EXPECT_EQ(s.stats().restarts_encroached, 1);
}

TEST(MatchStats, TheDistanceAtStartIsToTheRestartSpotNotToABallAlreadyKicked) {
  Script s;
  s.next.playing = false;
  s.next.issued.push_back(RefereeCommand::GoalKickMagenta);
  s.cycle(-8.0, 0.0);
  for (int r = 5; r < kFrameRobots; ++r) s.next.robots[static_cast<std::size_t>(r)] = {-4.6, -2.0 + r - 5, 0.0, 0.0, 0.0, 0.0};
  s.next.robots[7] = {-4.6, 0.0, 0.0, 0.0, 0.0, 0.0};  // body 3.15 m from the spot
  s.next.issued.push_back(RefereeCommand::Start);
  s.next.playing = true;
  s.cycle(-7.7, 0.0, 0);  // the keeper kicked within the Start cycle: the ball is 2.85 m from the body
  EXPECT_EQ(s.stats().restarts_encroached, 0);
}

TEST(MatchStats, StuckRobotsContactsAndRobotsBehindTheGoalLine) {
  Script s;
  s.next.robots[2] = {9.3, 0.2, 0.0, 0.0, 0.0, 2.0};  // in the goal, wanting 2 m/s, not moving
  for (int k = 0; k < 100; ++k) {  // 3.3 s
    s.next.contacts = (k >= 1 && k < 10) || k > 20 ? std::uint64_t{1} << pair_index(1, 6) : 0;  // touch, part, touch again
    s.cycle(0.0, 0.0);
  }
  const MatchStatistics m = s.stats();
  EXPECT_EQ(m.stuck_episodes, 1);
  EXPECT_EQ(m.robot_contacts, 2);
  EXPECT_NEAR(100.0 * static_cast<double>(m.in_goal_cycles) / static_cast<double>(m.field_player_cycles), 100.0 / 8, 1.0);  // one of eight field players
  EXPECT_EQ(m.in_goal_cycles, m.behind_line_cycles);
}

TEST(MatchStats, KinematicsPercentilesComeFromTheFrames) {
  Script s;
  for (int k = 0; k < 300; ++k) {
    for (int r = 0; r < kFrameRobots; ++r) s.next.robots[static_cast<std::size_t>(r)].vx = r < 9 ? 1.0 : 3.0 + 0.1 * (k % 2);
    s.cycle(0.0, 0.0);
  }
  const MatchStatistics m = s.stats();
  EXPECT_NEAR(m.robot_speed.percentile(50), 1.0, 0.011);
  EXPECT_NEAR(m.robot_speed.percentile(99), 3.1, 0.011);
  // Robot 9 changes speed by 0.1 m/s every 1/30 s: 3 m/s^2, one robot in ten.
  EXPECT_NEAR(m.robot_acceleration.percentile(95), 3.0, 0.02);
  EXPECT_NEAR(m.robot_acceleration.percentile(50), 0.0, 0.011);
}

TEST(Histogram, MergesAndReportsPercentilesToTheBin) {
  Histogram a(0.5, 10.0), b(0.5, 10.0);
  for (int i = 0; i < 90; ++i) a.add(1.2);
  for (int i = 0; i < 10; ++i) b.add(7.7);
  a.merge(b);
  EXPECT_EQ(a.count(), 100);
  EXPECT_DOUBLE_EQ(a.percentile(50), 1.5);
  EXPECT_DOUBLE_EQ(a.percentile(95), 7.7);  // capped at the largest value seen
  EXPECT_DOUBLE_EQ(a.max(), 7.7);
  EXPECT_EQ(Histogram(1.0, 2.0).percentile(50), 0.0);
}

}  // namespace
}  // namespace coulomb
