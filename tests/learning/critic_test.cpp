#include "coulomb/learning/critic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coulomb {
namespace {

std::vector<double> one_hot(int i, int n) {
  std::vector<double> s(static_cast<std::size_t>(n), 0.0);
  s[static_cast<std::size_t>(i)] = 1.0;
  return s;
}

TEST(Critic, ATdUpdateOfALinearCriticIsTheTabularRule) {
  Critic critic(3, 0, 1);  // linear, weights 0
  const double delta = critic.td_update(one_hot(0, 3), 1.0, one_hot(1, 3), false, 0.9, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(delta, 1.0);                         // r + γ·0 − 0
  EXPECT_DOUBLE_EQ(critic.value(one_hot(0, 3)), 0.5);   // V(s) += α δ
  EXPECT_DOUBLE_EQ(critic.value(one_hot(1, 3)), 0.0);
  // Now V(s1) = 0 and V(s0) = 0.5: from s0 again, δ = 1 + 0.9·0 − 0.5.
  EXPECT_DOUBLE_EQ(critic.td_update(one_hot(0, 3), 1.0, one_hot(1, 3), false, 0.9, 0.0, 0.5), 0.5);
}

TEST(Critic, TdLambdaOnAChainLearnsTheDiscountedReturn) {
  // s0 -> s1 -> s2 -> s3 -> s4 -> end, reward 1 on leaving s4: V(s_k) = γ^(4-k).
  const int n = 5;
  const double gamma = 0.9;
  for (double lambda : {0.0, 0.8}) {
    Critic critic(n, 0, 1);
    for (int episode = 0; episode < 400; ++episode)
      for (int s = 0; s < n; ++s)
        critic.td_update(one_hot(s, n), s == n - 1 ? 1.0 : 0.0, one_hot(std::min(s + 1, n - 1), n), s == n - 1, gamma, lambda, 0.1);
    for (int s = 0; s < n; ++s) EXPECT_NEAR(critic.value(one_hot(s, n)), std::pow(gamma, n - 1 - s), 1e-3) << "lambda " << lambda;
  }
}

TEST(Critic, ANetworkCriticFitsTheChainToo) {
  const int n = 5;
  Critic critic(n, 8, 42);
  for (int episode = 0; episode < 1500; ++episode)
    for (int s = 0; s < n; ++s)
      critic.td_update(one_hot(s, n), s == n - 1 ? 1.0 : 0.0, one_hot(std::min(s + 1, n - 1), n), s == n - 1, 0.9, 0.5, 0.05);
  for (int s = 0; s < n; ++s) EXPECT_NEAR(critic.value(one_hot(s, n)), std::pow(0.9, n - 1 - s), 0.05);
}

TEST(Critic, WeightsComeFromTheSeedAndRoundTrip) {
  Critic a(4, 6, 7), b(4, 6, 7), c(4, 6, 8);
  EXPECT_EQ(a.weights(), b.weights());
  EXPECT_NE(a.weights(), c.weights());
  c.set_weights(a.weights());
  EXPECT_EQ(c.value({0.1, -0.2, 0.3, 0.4}), a.value({0.1, -0.2, 0.3, 0.4}));
  EXPECT_THROW(c.set_weights({1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
