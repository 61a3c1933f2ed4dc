#include "coulomb/env/match.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coulomb/env/replay_log.h"
#include "coulomb/protocol/names.h"
#include "env_fixtures.h"

namespace coulomb {
namespace {

MatchConfig config(const std::string& away, std::uint64_t seed, double minutes) {
  MatchConfig c;
  c.scene = test::msl();
  c.home = load_team_file(test::kConfigs + "teams/baseline.xml");
  c.away = load_team_file(test::kConfigs + "teams/" + away + ".xml");
  c.seed = seed;
  c.minutes = minutes;
  return c;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("coulomb-" + std::to_string(::getpid()) + "-" + name)).string();
}

TEST(Match, OneSeedGivesAByteIdenticalReplayLog) {
  std::string logs[3];
  const std::uint64_t seeds[3] = {7, 7, 8};
  for (int i = 0; i < 3; ++i) {
    MatchConfig c = config("chaser", seeds[i], 0.5);
    c.log_path = temp("log" + std::to_string(i) + ".jsonl");
    Match(c).run();
    logs[i] = read(c.log_path);
    std::filesystem::remove(c.log_path);
  }
  ASSERT_GT(logs[0].size(), 100000u);
  EXPECT_EQ(logs[0], logs[1]);
  EXPECT_NE(logs[0], logs[2]);
}

TEST(Match, ALogWrittenToASymlinkOrADeviceLeavesItWhatItWas) {
  MatchConfig c = config("chaser", 7, 0.1);
  const std::string real = temp("real.jsonl"), link = temp("link.jsonl");
  std::filesystem::create_symlink(real, link);
  c.log_path = link;
  Match(c).run();
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_GT(read(real).size(), 1000u);
  std::filesystem::remove(link);
  std::filesystem::remove(real);
  c.log_path = "/dev/null";
  Match(c).run();
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/null"));
}

TEST(Match, TheStatisticsOfItsLogAreTheStatisticsItReports) {
  MatchConfig c = config("chaser", 3, 1.0);
  c.log_path = temp("stats.jsonl");
  const MatchResult live = Match(c).run();
  std::ifstream in(c.log_path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<PlayFrame> frames;
  while (std::getline(in, line)) frames.push_back(parse_frame_json(nlohmann::json::parse(line)));
  std::filesystem::remove(c.log_path);
  const MatchStatistics logged = statistics_of(frames, StatsRules::from(c.scene));
  EXPECT_EQ(format_statistics(logged, {"a", "b"}), format_statistics(live.play, {"a", "b"}));
  EXPECT_EQ(live.play.goals(), live.teams[0].goals + live.teams[1].goals);
  EXPECT_GT(live.play.robot_speed.count(), 1000);
}

TEST(Match, EveryAgentCommandsTheRobotTheSceneSimulates) {
  MatchConfig c = config("chaser", 1, 0.1);
  c.scene.robot.drive.motors.max_wheel_speed = 2.75;
  c.scene.robot.drive.top_speed = 3.25;
  c.scene.robot.drive.geometry.wheel_distance = 0.21;
  c.scene.robot.drive.kick_max_speed = 9.5;
  const Match m(c);
  for (int r = 0; r < kRobots; ++r) {
    EXPECT_EQ(m.agent(r).transfer().config().motors.max_wheel_speed, 2.75);
    EXPECT_EQ(m.agent(r).transfer().config().geometry.wheel_distance, 0.21);
    EXPECT_EQ(m.agent(r).low_level().max_speed, 3.25);
    EXPECT_EQ(m.agent(r).low_level().kick_max_speed, 9.5);
  }
}

TEST(Match, AnUnfinishedMatchLeavesNoLog) {
  MatchConfig c = config("chaser", 1, 0.5);
  c.log_path = temp("unfinished.jsonl");
  {
    Match m(c);
    for (int i = 0; i < 30; ++i) m.step();
  }
  EXPECT_FALSE(std::filesystem::exists(c.log_path));
  EXPECT_FALSE(std::filesystem::exists(c.log_path + ".partial"));
}

TEST(Match, TheBaselineBeatsTheKeeperOnlyTeamOverSeveralSeeds) {
  // Two minutes of MSL play (restarts, fouls) hold a goal or two: more wins than losses.
  int goals_for = 0, goals_against = 0, wins = 0, losses = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const MatchResult r = Match(config("keeper-only", seed, 2.0)).run();
    goals_for += r.teams[0].goals;
    goals_against += r.teams[1].goals;
    wins += r.teams[0].goals > r.teams[1].goals;
    losses += r.teams[0].goals < r.teams[1].goals;
  }
  EXPECT_GT(wins, losses);
  EXPECT_GT(goals_for, goals_against);
}

TEST(Match, UnderCameraLossTheGateRestartsTheOtherLayersDoNotAndTheMatchFinishes) {
  MatchConfig c = config("chaser", 3, 0.5);
  c.faults.push_back(parse_fault("camera-loss:m2:10-12"));
  Match m(c);
  const MatchResult r = m.run();
  EXPECT_NEAR(r.seconds, 30.0, 0.1);
  const AgentStack& m2 = m.agent(1);
  EXPECT_GE(m2.supervisor().restarts(LayerId::Gate), 1u);
  EXPECT_GE(m2.events().count(EventKind::MissedHeartbeat, LayerId::Gate), 1u);
  EXPECT_GE(m.input(1).opens(), 2);  // the camera driver was reopened
  for (LayerId other : {LayerId::Transfer, LayerId::Predict, LayerId::WorldModel, LayerId::Decision})
    EXPECT_EQ(m2.supervisor().restarts(other), 0u) << to_string(other);
  EXPECT_EQ(m2.supervisor().escalations(), 0u);
}

TEST(Match, AnExceptionInjectedIntoOneLayerRestartsThatLayerOnly) {
  MatchConfig c = config("chaser", 4, 0.5);
  c.faults.push_back(parse_fault("exception:c3:Predict:5-6"));
  Match m(c);
  m.run();
  const AgentStack& c3 = m.agent(kPlayersPerTeam + 2);
  EXPECT_EQ(c3.supervisor().restarts(LayerId::Predict), 1u);
  EXPECT_EQ(c3.events().count(EventKind::Exception, LayerId::Predict), 1u);
  EXPECT_EQ(c3.supervisor().restarts(LayerId::Decision), 0u);
}

TEST(Match, AnExceptionWindowThrowsOnceInEachRobotItNamesAllAsMuchAsOne) {
  MatchConfig c = config("chaser", 4, 0.5);
  c.faults.push_back(parse_fault("exception:all:Decision:5-8"));
  Match m(c);
  m.run();
  for (int r = 0; r < kRobots; ++r) {
    EXPECT_EQ(m.agent(r).events().count(EventKind::Exception, LayerId::Decision), 1u) << r;
    EXPECT_EQ(m.agent(r).supervisor().restarts(LayerId::Decision), 1u) << r;
  }
}

TEST(Match, ThePlayersLearnTheRefereesCommandsThroughTheirBaseStationOverTheIntranet) {
  // The kick-off at t = 0 reaches the players after the intranet's latency (0.05 s: the
  // second cycle after it), not at once; a player cut off from the intranet never hears it.
  MatchConfig c = config("chaser", 2, 0.2);
  c.faults.push_back(parse_fault("intranet-loss:c2:0-12"));
  Match m(c);
  const auto heard_kickoff = [&](int robot) { return m.agent(robot).trace().world.game.set_piece == SetPiece::KickOff; };
  ASSERT_TRUE(m.step());
  EXPECT_FALSE(heard_kickoff(0));
  std::array<int, kRobots> heard_at{};
  heard_at.fill(-1);
  for (int cycle = 2; cycle <= 10 && m.step(); ++cycle)
    for (int r = 0; r < kRobots; ++r)
      if (heard_at[static_cast<std::size_t>(r)] < 0 && heard_kickoff(r)) heard_at[static_cast<std::size_t>(r)] = cycle;
  const double latency_cycles = c.scene.intranet_latency / c.scene.control_period();
  for (int r = 0; r < kRobots; ++r) {
    if (r == kPlayersPerTeam + 1) {
      EXPECT_EQ(heard_at[static_cast<std::size_t>(r)], -1) << "c2 heard the kick-off with its intranet down";
      continue;
    }
    // The relay repeats the command every cycle for a second: a lost copy costs a cycle.
    EXPECT_GE(heard_at[static_cast<std::size_t>(r)], 1 + static_cast<int>(std::ceil(latency_cycles))) << r;
    EXPECT_LE(heard_at[static_cast<std::size_t>(r)], 6) << r;
  }
}

// Robots in other processes that never answer: every command is lost, counted per team, and
// a body with no command never drives.
struct SilentRobots : RemoteRobots {
  int exchanges{0};
  void exchange(Stamp, const std::array<const RawPercepts*, kRobots>& percepts, std::array<RemoteCycle, kRobots>& out) override {
    ++exchanges;
    for (const RawPercepts* p : percepts) EXPECT_TRUE(p->encoders.fresh);  // the devices' side is played
    for (RemoteCycle& cycle : out) cycle.answered = false;
  }
};

TEST(Match, ARemoteRobotThatNeverAnswersLosesEachCommandAndItsBodyCoasts) {
  MatchConfig c = config("chaser", 2, 0.1);
  SilentRobots silent;
  c.remote = &silent;
  Match m(c);
  double fastest = 0.0;  // the referee may carry a robot to its place; its wheels never drive it
  while (m.step())
    for (int robot = 0; robot < kRobots; ++robot) fastest = std::max(fastest, m.simulation().robot_velocity_world(robot).norm());
  const MatchResult r = m.result();
  EXPECT_EQ(silent.exchanges, r.cycles);
  EXPECT_EQ(r.teams[0].lost_commands, static_cast<std::size_t>(r.cycles) * kPlayersPerTeam);
  EXPECT_EQ(r.teams[1].lost_commands, static_cast<std::size_t>(r.cycles) * kPlayersPerTeam);
  EXPECT_LT(fastest, 0.05);
}

TEST(Match, RobotsInOtherProcessesTakeNoInjectedExceptionNorCorruptFrame) {
  SilentRobots silent;
  for (const char* fault : {"exception:m1:Decision:1-2", "corrupt-vision:c3:1-2"}) {
    MatchConfig c = config("chaser", 2, 0.1);
    c.remote = &silent;
    c.faults.push_back(parse_fault(fault));
    EXPECT_THROW(Match m(c), std::invalid_argument) << fault;
  }
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// A match with faults in both teams, so the supervisors, event logs and checkpoints have
// state worth branching.
MatchConfig faulty(std::uint64_t seed) {
  MatchConfig c = config("baseline", seed, 1.0);
  c.faults = {parse_fault("camera-loss:m2:10-13"), parse_fault("exception:c3:Predict:12-13"),
              parse_fault("intranet-loss:c1:8-16")};
  return c;
}

TEST(Match, ItsFaultsAreBrokenDownByKindChannelAndLayerAndAddUpToTheTotals) {
  MatchConfig c = config("chaser", 6, 0.4);
  c.faults = {parse_fault("corrupt-vision:m2:3-6"), parse_fault("exception:c4:Predict:8-9"), parse_fault("exception:m3:Decision:9-10")};
  const MatchResult r = Match(c).run();
  for (int team = 0; team < 2; ++team) {
    const TeamStats& s = r.teams[static_cast<std::size_t>(team)];
    std::size_t by_kind = 0, by_channel = 0, restarts = 0;
    for (const std::size_t n : s.faults_by_kind) by_kind += n;
    for (const std::size_t n : s.faults_by_channel) by_channel += n;
    for (const std::size_t n : s.restarts_by_layer) restarts += n;
    EXPECT_EQ(by_kind, s.faults);
    EXPECT_EQ(by_channel, s.faults);
    EXPECT_EQ(restarts, s.restarts);
  }
  const TeamStats &home = r.teams[0], &away = r.teams[1];
  EXPECT_GT(home.faults_by_kind[static_cast<std::size_t>(FaultKind::NotANumber)], 0u);  // the corrupt frames' NaN distances
  EXPECT_GT(home.faults_by_channel[static_cast<std::size_t>(Channel::Vision)], 0u);
  EXPECT_EQ(home.exceptions_by_layer[static_cast<std::size_t>(LayerId::Decision)], 1u);
  EXPECT_EQ(away.exceptions_by_layer[static_cast<std::size_t>(LayerId::Predict)], 1u);
  EXPECT_EQ(away.exceptions_by_layer[static_cast<std::size_t>(LayerId::Decision)], 0u);
  EXPECT_GE(away.restarts_by_layer[static_cast<std::size_t>(LayerId::Predict)], 1u);
}

TEST(Match, APowerFailureDestroysTheRobotsStackWhichBootsAgainFromItsCheckpointOnDisk) {
  MatchConfig c = config("chaser", 4, 0.4);
  c.faults = {parse_fault("power-failure:m3:6-11")};
  std::string logs[2];
  for (std::string& log : logs) {
    c.log_path = temp("power.jsonl");
    Match m(c);
    bool was_down = false;
    double fastest_down = 0.0;
    while (m.step()) {
      const double t = m.simulation().time();
      if (t > 6.1 && t < 10.9) {
        ASSERT_TRUE(m.robot_down(2)) << t;
        was_down = true;
        if (t > 8.0) fastest_down = std::max(fastest_down, m.frame().robots[2].wanted_speed);
      } else if (t > 11.1) {
        ASSERT_FALSE(m.robot_down(2)) << t;
      }
      for (int r = 0; r < kRobots; ++r) {
        if (r != 2) {
          ASSERT_FALSE(m.robot_down(r));
        }
      }
    }
    EXPECT_TRUE(was_down);
    EXPECT_EQ(fastest_down, 0.0);  // nothing commands its wheels
    EXPECT_EQ(m.agent(2).events().count(EventKind::CheckpointRestored), 1u);  // it booted from the file
    const MatchResult r = m.result();
    EXPECT_EQ(r.teams[0].power_failures, 1u);
    EXPECT_EQ(r.teams[0].checkpoint_restores, 1u);
    EXPECT_EQ(r.teams[1].power_failures, 0u);
    EXPECT_THROW(m.branch(), std::logic_error);
    log = read(c.log_path);
    std::filesystem::remove(c.log_path);
  }
  EXPECT_EQ(logs[0], logs[1]);  // a power cut is as reproducible as the rest
}

TEST(MatchBranch, ABranchPlaysOnByteForByteAsTheMatchAndLeavesTheMatchUntouched) {
  MatchConfig whole = faulty(3);
  whole.log_path = temp("whole.jsonl");
  Match(whole).run();
  const std::vector<std::string> expected = lines(read(whole.log_path));

  MatchConfig origin = faulty(3);
  origin.log_path = temp("origin.jsonl");
  Match m(origin);
  constexpr int kAt = 350;  // 11.7 s: m2 blind, c3's Predict just restarted, c1 cut off
  for (int i = 0; i < kAt; ++i) ASSERT_TRUE(m.step());
  BranchOptions options;
  options.log_path = temp("branch.jsonl");
  std::unique_ptr<Match> branch = m.branch(options);
  EXPECT_EQ(branch->cycles(), kAt);
  const MatchResult branched = branch->run();
  const MatchResult original = m.run();
  const std::vector<std::string> played = lines(read(options.log_path));

  ASSERT_GT(expected.size(), 1800u);  // a header and about 60 s at 30 Hz
  ASSERT_EQ(played.size(), expected.size() - kAt);
  EXPECT_EQ(played[0], expected[0]);  // the same header
  for (std::size_t i = 1; i < played.size(); ++i) ASSERT_EQ(played[i], expected[kAt + i]) << "cycle " << kAt + i;
  EXPECT_EQ(read(origin.log_path), read(whole.log_path));
  const mjModel& model = m.simulation().model();
  const mjData &a = m.simulation().data(), &b = branch->simulation().data();
  EXPECT_EQ(a.time, b.time);
  for (int i = 0; i < model.nq; ++i) ASSERT_EQ(a.qpos[i], b.qpos[i]) << "qpos " << i;  // unquantized, bit for bit
  for (int i = 0; i < model.nv; ++i) ASSERT_EQ(a.qvel[i], b.qvel[i]) << "qvel " << i;
  EXPECT_EQ(branched.teams[0].goals, original.teams[0].goals);
  EXPECT_EQ(branched.teams[1].goals, original.teams[1].goals);
  EXPECT_EQ(branched.teams[1].restarts, original.teams[1].restarts);
  EXPECT_GT(original.teams[1].restarts, 0u);
  EXPECT_EQ(branched.play.teams[0].passes_completed, original.play.teams[0].passes_completed);
  for (const std::string& f : {whole.log_path, origin.log_path, options.log_path}) std::filesystem::remove(f);
}

TEST(MatchBranch, ANoiseSeedPlaysTheSameStateOnWithOtherNoiseTheSameWayEachTime) {
  Match m(faulty(4));
  for (int i = 0; i < 600; ++i) ASSERT_TRUE(m.step());
  auto continuation = [&](std::optional<std::uint64_t> noise) {
    BranchOptions o;
    o.noise_seed = noise;
    std::unique_ptr<Match> b = m.branch(o);
    std::string frames;
    for (int i = 0; i < 150 && b->step(); ++i) {
      std::array<const CycleTrace*, kRobots> traces{};
      for (int r = 0; r < kRobots; ++r) traces[static_cast<std::size_t>(r)] = &b->agent(r).trace();
      append_replay_record(b->frame(), traces, frames);
    }
    return frames;
  };
  const std::string exact = continuation(std::nullopt);
  const std::string noisy = continuation(11);
  EXPECT_EQ(continuation(std::nullopt), exact);
  EXPECT_EQ(continuation(11), noisy);
  EXPECT_NE(noisy, exact);
  EXPECT_NE(continuation(12), noisy);
}

TEST(MatchBranch, ALocalDecisionForcedInTheBranchChangesTheBranchOnly) {
  Match m(config("baseline", 5, 0.5));
  for (int i = 0; i < 300; ++i) ASSERT_TRUE(m.step());
  std::unique_ptr<Match> forced = m.branch();
  std::unique_ptr<Match> free = m.branch();
  const int robot = 2;
  const std::size_t locals = forced->agent(robot).team().theta.locals().size();
  ASSERT_GT(locals, 1u);
  // Every strategy, the local decision the robot is not taking now.
  const int now = m.agent(robot).trace().decision.local;
  forced->agent(robot).set_local_override({~0u, now == 0 ? 1 : 0});
  double apart = 0.0;
  for (int i = 0; i < 90; ++i) {
    ASSERT_TRUE(forced->step());
    ASSERT_TRUE(free->step());
    ASSERT_TRUE(m.step());
    const Pose2 a = forced->simulation().robot_pose(robot), b = free->simulation().robot_pose(robot);
    apart = std::max(apart, std::hypot(a.x - b.x, a.y - b.y));
    const Pose2 c = m.simulation().robot_pose(robot);
    ASSERT_EQ(c.x, b.x);
    ASSERT_EQ(c.y, b.y);
  }
  EXPECT_GT(apart, 0.05);
}

TEST(MatchBranch, AMatchWithRobotsInOtherProcessesIsNotBranched) {
  MatchConfig c = config("chaser", 2, 0.1);
  SilentRobots silent;
  c.remote = &silent;
  Match m(c);
  ASSERT_TRUE(m.step());
  EXPECT_THROW(m.branch(), std::logic_error);
}

TEST(Match, FaultSpecificationsAreParsedOrRejected) {
  const FaultWindow f = parse_fault("motor-fault:c5:1.5-3");
  EXPECT_EQ(f.type, FaultType::MotorFault);
  EXPECT_EQ(f.robot, 9);
  EXPECT_EQ(f.from, 1.5);
  EXPECT_EQ(f.to, 3.0);
  EXPECT_EQ(parse_fault("intranet-loss:all:0-60").robot, -1);
  EXPECT_THROW(parse_fault("camera-loss:m7:1-2"), std::invalid_argument);
  EXPECT_THROW(parse_fault("meteor:m1:1-2"), std::invalid_argument);
  EXPECT_THROW(parse_fault("exception:m1:Brain:1-2"), std::invalid_argument);
  EXPECT_THROW(parse_fault("camera-loss:m1:5-2"), std::invalid_argument);
}

}  // namespace
}  // namespace coulomb

#include "coulomb/env/parallel_matches.h"

namespace coulomb {
namespace {

TEST(ParallelMatches, WorkerProcessesGiveTheSameOutcomesAsOneProcess) {
  const std::string baseline = test::kConfigs + "teams/baseline.xml", keeper = test::kConfigs + "teams/keeper-only.xml";
  std::vector<MatchSpec> specs;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    specs.push_back({baseline, keeper, seed});
    specs.push_back({keeper, baseline, seed});
  }
  const auto serial = play_matches(specs, test::msl(), 0.4, 1);
  const auto parallel = play_matches(specs, test::msl(), 0.4, 2);
  ASSERT_EQ(serial.size(), parallel.size());
  int goals = 0;
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].home_goals, parallel[i].home_goals) << i;
    EXPECT_EQ(serial[i].away_goals, parallel[i].away_goals) << i;
    EXPECT_EQ(serial[i].measures, parallel[i].measures) << i;  // the soccer measures travel too
    EXPECT_EQ(outcome_numbers(serial[i]), outcome_numbers(parallel[i])) << i;  // and the supervisors' counts
    goals += serial[i].home_goals + serial[i].away_goals;
  }
  EXPECT_GT(goals, 0);  // the comparison is not between two sets of 0:0 draws
  EXPECT_GT(serial[0].measure(0, OutcomeMeasure::PossessionTenths), 0);
}

TEST(ParallelMatches, AnOutcomeIsItsMatchsScoreAndSoccerMeasures) {
  MatchConfig c;
  c.scene = test::msl();
  c.home = load_team_file(test::kConfigs + "teams/baseline.xml");
  c.away = load_team_file(test::kConfigs + "teams/keeper-only.xml");
  c.seed = 2;
  c.minutes = 0.5;
  const MatchResult r = Match(c).run();
  const MatchOutcome o = outcome_of(r);
  EXPECT_EQ(o.home_goals, r.teams[0].goals);
  EXPECT_EQ(o.away_goals, r.teams[1].goals);
  for (int t = 0; t < 2; ++t) {
    const TeamPlayStats& p = r.play.teams[static_cast<std::size_t>(t)];
    EXPECT_EQ(o.measure(t, OutcomeMeasure::Shots), p.shots);
    EXPECT_EQ(o.measure(t, OutcomeMeasure::ShotsOnTarget), p.shots_on_target);
    EXPECT_EQ(o.measure(t, OutcomeMeasure::PassesCompleted), p.passes_completed);
    EXPECT_EQ(o.measure(t, OutcomeMeasure::PassesAttempted), p.passes_attempted);
    int fouls = 0;
    for (const int f : p.fouls) fouls += f;
    EXPECT_EQ(o.measure(t, OutcomeMeasure::Fouls), fouls);
    EXPECT_EQ(o.measure(t, OutcomeMeasure::PossessionTenths), static_cast<int>(std::lround(10.0 * p.possession_seconds)));
  }
  for (int t = 0; t < 2; ++t) {
    const TeamStats& stack = r.teams[static_cast<std::size_t>(t)];
    const TeamFaultCounts& f = o.faults[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < f.by_kind.size(); ++k) EXPECT_EQ(f.by_kind[k], static_cast<int>(stack.faults_by_kind[k])) << k;
    for (std::size_t k = 0; k < f.restarts.size(); ++k) EXPECT_EQ(f.restarts[k], static_cast<int>(stack.restarts_by_layer[k])) << k;
    for (std::size_t k = 0; k < f.exceptions.size(); ++k)
      EXPECT_EQ(f.exceptions[k], static_cast<int>(stack.exceptions_by_layer[k])) << k;
    EXPECT_EQ(f.stack_restarts, static_cast<int>(stack.escalations));
  }
  EXPECT_GT(o.faults[0].by_kind[static_cast<std::size_t>(FaultKind::PredictionDiscrepancy)], 0);  // the sensors' noise
  const MatchOutcome back = outcome_from_numbers(outcome_numbers(o));
  EXPECT_EQ(outcome_numbers(back), outcome_numbers(o));
  EXPECT_EQ(back.home_goals, o.home_goals);
  EXPECT_EQ(back.away_goals, o.away_goals);
  EXPECT_EQ(back.measures, o.measures);
}

}  // namespace
}  // namespace coulomb
