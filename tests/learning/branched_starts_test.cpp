#include "coulomb/learning/branched_starts.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace coulomb {
namespace {

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

MatchConfig baseline_match(std::uint64_t seed, double minutes) {
  MatchConfig c;
  c.scene = load_scene_config(kConfigs + "scenes/msl.xml");
  c.home = load_team_file(kConfigs + "teams/baseline.xml");
  c.away = c.home;
  c.seed = seed;
  c.minutes = minutes;
  return c;
}

TEST(StartPool, DrawsDistinctInPlayCyclesThatLeaveAWholeHorizonInTheirHalf) {
  const MatchConfig origin = baseline_match(3, 0.5);
  const double horizon = 2.0;
  const StartPool pool(origin, 0, 6, horizon, 7);
  ASSERT_EQ(pool.size(), 6);
  for (int k = 1; k < pool.size(); ++k) EXPECT_LT(pool.cycle(k - 1), pool.cycle(k));
  // The origin played again meets each start in play, a whole horizon before the end.
  Match m(origin);
  for (int k = 0; k < pool.size(); ++k) {
    while (m.cycles() < pool.cycle(k)) ASSERT_TRUE(m.step());
    EXPECT_TRUE(m.frame().playing) << "start " << k;
    const double t = m.simulation().time(), half = 0.5 * m.length();
    EXPECT_TRUE(t <= half - horizon || (t > half && t <= m.length() - horizon)) << "start " << k << " at " << t << " s";
  }
}

TEST(StartPool, TheDrawSeedChoosesTheStates) {
  const MatchConfig origin = baseline_match(3, 0.5);
  const StartPool a(origin, 0, 6, 2.0, 7), again(origin, 0, 6, 2.0, 7), other(origin, 0, 6, 2.0, 8);
  bool differs = false;
  for (int k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.cycle(k), again.cycle(k));
    differs = differs || a.cycle(k) != other.cycle(k);
  }
  EXPECT_TRUE(differs);
}

TEST(StartPool, EveryThetaIsPlayedFromTheSameStatesOnTheSameNoise) {
  const MatchConfig origin = baseline_match(5, 0.5);
  const StartPool pool(origin, 1, 4, 3.0, 11), rebuilt(origin, 1, 4, 3.0, 11);
  const Theta& baseline = origin.away.theta;
  Theta sluggish = baseline;  // robots that barely move toward the ball
  for (std::size_t i = 0; i < sluggish.size(); ++i)
    if (sluggish.info(i).name.rfind("charge.", 0) == 0) sluggish.set(i, 0.05 * sluggish.value(i));
  double baseline_sum = 0.0, sluggish_sum = 0.0;
  for (int k = 0; k < pool.size(); ++k) {
    const double v = pool.play(k, baseline, StartReward::Primary);
    EXPECT_EQ(v, pool.play(k, baseline, StartReward::Primary)) << "start " << k << ": a play changed the pool";
    EXPECT_EQ(v, rebuilt.play(k, baseline, StartReward::Primary)) << "start " << k;
    baseline_sum += v;
    sluggish_sum += pool.play(k, sluggish, StartReward::Primary);
  }
  EXPECT_NE(baseline_sum, sluggish_sum);  // the candidate's θ is the one that played
}

TEST(StartPool, AnOriginWithTooLittlePlayIsRefused) {
  try {
    StartPool(baseline_match(3, 0.1), 0, 200, 5.0, 1);
    ADD_FAILURE() << "200 starts were drawn from 6 s of play";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than the 200 starts asked for"), std::string::npos) << e.what();
  }
}

TEST(StartReward, GoalsAreTheGoalDifferenceOfTheHorizonOnly) {
  // Against a keeper alone the baseline scores within two minutes on this seed.
  MatchConfig c = baseline_match(2, 2.0);
  c.away = load_team_file(kConfigs + "teams/keeper-only.xml");
  const auto difference = [](const Match& m) { return m.referee().stats().goals[1] - m.referee().stats().goals[0]; };
  Match m(c);
  while (difference(m) == 0) ASSERT_TRUE(m.step()) << "no goal in the match";
  const int before = difference(m);
  const std::int64_t from = m.cycles();
  const int horizon = static_cast<int>(40.0 / c.scene.control_period());
  const double value = start_reward(StartReward::Goals, m, 1, horizon);
  // The same match played on to the horizon's end: only the goals in between count.
  Match again(c);
  while (again.cycles() < from + horizon && again.step()) {
  }
  EXPECT_EQ(value, difference(again) - before);
  EXPECT_NE(before, 0);
}

}  // namespace
}  // namespace coulomb
