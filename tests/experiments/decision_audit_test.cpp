#include "decision_audit.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "coulomb/env/scene_config.h"

namespace coulomb {
namespace {

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

MatchConfig baseline_match(std::uint64_t seed, double minutes) {
  MatchConfig c;
  c.scene = load_scene_config(kConfigs + "scenes/msl.xml");
  c.home = load_team_file(kConfigs + "teams/baseline.xml");
  c.away = load_team_file(kConfigs + "teams/baseline.xml");
  c.seed = seed;
  c.minutes = minutes;
  return c;
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("coulomb-audit-" + std::to_string(::getpid()) + "-" + name)).string();
}

std::vector<std::string> log_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The robot's decision in the cycle after the match's current one, from an exact branch.
TreeDecision next_decision(const Match& m, int robot) {
  std::unique_ptr<Match> probe = m.branch();
  probe->step();
  return probe->agent(robot).trace().decision;
}

TEST(DecisionAudit, ForcingTheDecisionTheTreeTookReplaysTheMatchByteForByte) {
  MatchConfig whole = baseline_match(9, 0.5);
  whole.log_path = temp("whole.jsonl");
  Match(whole).run();
  const std::vector<std::string> expected = log_lines(whole.log_path);

  Match m(baseline_match(9, 0.5));
  constexpr int kAt = 240, kHorizon = 90, kRobot = 3;
  for (int i = 0; i < kAt; ++i) ASSERT_TRUE(m.step());
  const TreeDecision d = next_decision(m, kRobot);
  const std::string forced = temp("forced.jsonl");
  play_alternative(m, kRobot, d.strategy, d.local, d.local, std::nullopt, kHorizon, forced);
  const std::vector<std::string> played = log_lines(forced);
  ASSERT_EQ(played.size(), 1u + kHorizon);
  for (int i = 1; i <= kHorizon; ++i) ASSERT_EQ(played[static_cast<std::size_t>(i)], expected[static_cast<std::size_t>(kAt + i)]) << i;

  // Any other local decision in its place plays differently.
  const std::vector<int> locals = strategy_alternatives(m.agent(kRobot).tree(), d.strategy);
  const int other = locals.front() == d.local ? locals.back() : locals.front();
  ASSERT_NE(other, d.local);
  const std::string changed = temp("changed.jsonl");
  play_alternative(m, kRobot, d.strategy, d.local, other, std::nullopt, kHorizon, changed);
  const std::vector<std::string> elsewise = log_lines(changed);
  ASSERT_EQ(elsewise.size(), played.size());
  EXPECT_NE(elsewise, played);
  for (const std::string& f : {whole.log_path, forced, changed}) std::filesystem::remove(f);
}

TEST(DecisionAudit, TheAlternativesAreEveryLocalTheStrategyBlockCanTake) {
  const TeamFile team = load_team_file(kConfigs + "teams/baseline.xml");
  const auto tree = load_tree(team.tree_path, team.theta);
  const std::vector<int> attack = strategy_alternatives(*tree, team.theta.strategy_index("Attack"));
  for (const char* name : {"GotoBall", "Shoot", "Pass", "Dribble", "Support", "Cover", "Intercept", "KeepGoal", "ReturnHome"})
    EXPECT_NE(std::find(attack.begin(), attack.end(), team.theta.local_index(name)), attack.end()) << name;
  EXPECT_TRUE(std::is_sorted(attack.begin(), attack.end()));
  EXPECT_EQ(std::set<int>(attack.begin(), attack.end()).size(), attack.size());
}

TEST(DecisionAudit, DecisionsAreDrawnDistinctInOrderAndTheSameForOneSeed) {
  std::vector<std::vector<std::int64_t>> cycles = {{5, 6, 7, 8}, {}, {100, 200, 300}};
  const std::vector<DecisionSample> a = sample_decisions(cycles, 10, 4), b = sample_decisions(cycles, 10, 4);
  ASSERT_EQ(a.size(), 10u);
  std::set<std::tuple<int, std::int64_t, int>> seen;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].match, b[i].match);
    EXPECT_EQ(a[i].cycle, b[i].cycle);
    EXPECT_EQ(a[i].robot, b[i].robot);
    EXPECT_NE(a[i].match, 1);
    EXPECT_GE(a[i].robot, 1);
    EXPECT_LE(a[i].robot, 4);
    const auto& in = cycles[static_cast<std::size_t>(a[i].match)];
    EXPECT_NE(std::find(in.begin(), in.end(), a[i].cycle), in.end());
    EXPECT_TRUE(seen.insert({a[i].match, a[i].cycle, a[i].robot}).second);
    if (i > 0) {
      EXPECT_LE(std::make_pair(a[i - 1].match, a[i - 1].cycle), std::make_pair(a[i].match, a[i].cycle));
    }
  }
  EXPECT_EQ(sample_decisions(cycles, 1000, 4).size(), 7u * 4u);  // all there are
  const std::vector<DecisionSample> c = sample_decisions(cycles, 10, 5);
  bool differ = false;
  for (std::size_t i = 0; i < c.size(); ++i) differ = differ || c[i].cycle != a[i].cycle || c[i].robot != a[i].robot;
  EXPECT_TRUE(differ);
}

TEST(DecisionAudit, DecisionCyclesAreInPlayAndLeaveTheHorizon) {
  const MatchConfig c = baseline_match(3, 0.5);
  const std::vector<std::int64_t> cycles = decision_cycles(c, 3.0);
  ASSERT_GT(cycles.size(), 300u);
  EXPECT_TRUE(std::is_sorted(cycles.begin(), cycles.end()));
  EXPECT_LE(cycles.back(), static_cast<std::int64_t>((30.0 - 3.0) * 30) + 1);
  Match m(c);
  std::size_t next = 0;
  while (next < cycles.size()) {
    if (m.cycles() == cycles[next]) {
      EXPECT_TRUE(m.frame().playing) << cycles[next];
      ++next;
    }
    ASSERT_TRUE(m.step());
  }
}

TEST(DecisionAudit, AJudgedDecisionHasItsAlternativesValuedAndAVerdictByTheMargin) {
  const MatchConfig c = baseline_match(11, 0.5);
  AuditSettings s;
  s.horizon = 1.0;
  s.noise_seeds = 2;
  s.margin = 0.01;
  const std::vector<DecisionSample> samples = {{0, 300, 2}, {0, 450, 4}};
  int hooked = 0;
  const std::vector<JudgedDecision> judged =
      judge_match(c, samples, s, [&](const Match& at, const JudgedDecision& d, int horizon) {
        ++hooked;
        EXPECT_EQ(at.cycles(), d.at.cycle);
        EXPECT_EQ(horizon, 30);
      });
  ASSERT_EQ(judged.size(), 2u);
  int poor = 0;
  for (const JudgedDecision& d : judged) {
    ASSERT_GT(d.alternatives.size(), 1u);
    double best = -1e9, taken = 0.0;
    for (const AlternativeValue& a : d.alternatives) {
      ASSERT_EQ(a.values.size(), 2u);
      EXPECT_DOUBLE_EQ(a.mean, (a.values[0] + a.values[1]) / 2);
      best = std::max(best, a.mean);
      if (a.local == d.taken) taken = a.mean;
    }
    if (best - taken <= 1e-12) {  // the tree's decision was the best: nothing to confirm
      EXPECT_EQ(d.best, d.taken);
      EXPECT_TRUE(d.confirm_best.empty());
      EXPECT_EQ(d.regret, 0.0);
    } else {  // the pick played again on two fresh seeds, with the tree's decision
      EXPECT_NE(d.best, d.taken);
      ASSERT_EQ(d.confirm_best.size(), 2u);
      ASSERT_EQ(d.confirm_taken.size(), 2u);
      const double fresh = (d.confirm_best[0] - d.confirm_taken[0] + d.confirm_best[1] - d.confirm_taken[1]) / 2;
      EXPECT_DOUBLE_EQ(d.regret, std::max(0.0, fresh));
      EXPECT_TRUE(std::isfinite(d.regret_error));
    }
    EXPECT_EQ(d.verdict, d.regret <= 1e-12 ? Verdict::Best : d.regret <= 0.01 ? Verdict::Acceptable : Verdict::Poor);
    poor += d.verdict == Verdict::Poor;
  }
  EXPECT_EQ(hooked, poor);
  // The same settings judge the same way: every value is seeded.
  const std::vector<JudgedDecision> again = judge_match(c, samples, s);
  for (std::size_t i = 0; i < judged.size(); ++i)
    for (std::size_t k = 0; k < judged[i].alternatives.size(); ++k)
      EXPECT_EQ(judged[i].alternatives[k].values, again[i].alternatives[k].values);
}

TEST(DecisionAudit, TheKeeperIsNotJudged) {
  AuditSettings s;
  EXPECT_THROW(judge_match(baseline_match(1, 0.2), {{0, 10, 0}}, s), std::invalid_argument);
  EXPECT_THROW(judge_match(baseline_match(1, 0.2), {{0, 10, 6}}, s), std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
