#include "coulomb/learning/evaluation_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace coulomb {
namespace {

TEST(SignTest, MatchesTheBinomialByHand) {
  EXPECT_DOUBLE_EQ(sign_test_p_value(0, 0), 1.0);
  EXPECT_NEAR(sign_test_p_value(5, 0), 2.0 / 32.0, 1e-12);  // 2 * 0.5^5
  EXPECT_NEAR(sign_test_p_value(3, 3), 1.0, 1e-12);
  // 9 wins, 1 loss: 2 * (1 + 10) / 1024.
  EXPECT_NEAR(sign_test_p_value(9, 1), 22.0 / 1024.0, 1e-12);
  EXPECT_NEAR(sign_test_p_value(1, 9), 22.0 / 1024.0, 1e-12);
  EXPECT_LT(sign_test_p_value(130, 70), 1e-4);
}

TEST(Bootstrap, CoversTheMeanOfSyntheticOutcomesAndNarrowsWithMoreData) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.4, 1.5);
  std::vector<double> small, large;
  for (int i = 0; i < 40; ++i) small.push_back(noise(rng));
  for (int i = 0; i < 1000; ++i) large.push_back(noise(rng));
  const Interval a = bootstrap_mean_interval(small, 0.95, 4000, 1);
  const Interval b = bootstrap_mean_interval(large, 0.95, 4000, 1);
  EXPECT_LT(b.high - b.low, a.high - a.low);
  EXPECT_LT(b.low, 0.4);
  EXPECT_GT(b.high, 0.4);
  EXPECT_GT(b.low, 0.0);  // 1000 samples of a true mean 0.4: the interval excludes 0
  // Same seed, same interval.
  const Interval again = bootstrap_mean_interval(small, 0.95, 4000, 1);
  EXPECT_EQ(a.low, again.low);
  EXPECT_EQ(a.high, again.high);
}

TEST(Bootstrap, AConstantSampleHasAPointInterval) {
  const Interval i = bootstrap_mean_interval({1.0, 1.0, 1.0}, 0.95, 100, 3);
  EXPECT_DOUBLE_EQ(i.low, 1.0);
  EXPECT_DOUBLE_EQ(i.high, 1.0);
}

TEST(BradleyTerry, RecoversTheOrderAndTheRatioOfTwoTeams) {
  // A beat B 30 times of 40: strength ratio 3, i.e. 400 log10(3) ~ 191 Elo points apart.
  const std::vector<double> r = bradley_terry_ratings({{0, 30}, {10, 0}});
  EXPECT_NEAR(r[0] - r[1], 400.0 * std::log10(3.0), 1e-6);
  EXPECT_NEAR(r[0] + r[1], 0.0, 1e-9);
}

TEST(BradleyTerry, OrdersALadder) {
  const std::vector<double> r = bradley_terry_ratings({{0, 8, 10}, {2, 0, 9}, {0, 1, 0}});
  EXPECT_GT(r[0], r[1]);
  EXPECT_GT(r[1], r[2]);
}

}  // namespace
}  // namespace coulomb
