#include "coulomb/learning/tabular_learning.h"

#include <gtest/gtest.h>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

// Two states: in A, "now" pays 1 and ends; "wait" pays 0 and leads to B, where "take" pays 5
// and ends. With γ = 0.9 waiting is worth 4.5: both methods must learn to wait.
constexpr int kA = 0, kB = 1, kNow = 0, kWait = 1, kTake = 2;

TabularSpace chain() {
  TabularSpace s;
  s.state_names = {"A", "B"};
  s.action_names = {"now", "wait", "take"};
  s.available = [](int state, int action) { return state == kA ? action != kTake : action == kTake; };
  return s;
}

void play_the_chain(TabularLearning& t) {
  t.learn(kB, kTake, 5.0, t.end());
  t.learn(kA, kWait, 0.0, kB);
  t.learn(kA, kNow, 1.0, t.end());
}

TEST(TabularLearning, ValueIterationOnTheCountedModelAndQLearningBothLearnToWait) {
  for (bool q : {false, true}) {
    TabularLearning t(chain(), q, 0.9, 1.0, 1);
    play_the_chain(t);
    t.solve();
    EXPECT_EQ(t.greedy(kA), kWait) << q;
    EXPECT_EQ(t.greedy(kB), kTake) << q;
    EXPECT_NEAR(t.worth(kA, kWait), 4.5, 1e-9) << q;
    EXPECT_EQ(t.visits(kA, kNow), 1.0);
    EXPECT_EQ(t.visited_pairs(), 3);
  }
}

TEST(TabularLearning, TooFewVisitsLeaveTheChoiceToTheFallback) {
  TabularLearning t(chain(), false, 0.9, 1.0, 2);  // two tries before the policy may act
  play_the_chain(t);
  t.solve();
  EXPECT_EQ(t.greedy(kA), -1);
  std::mt19937_64 rng(1);
  EXPECT_EQ(t.choose(kA, kNow, 0.0, rng), kNow);
  EXPECT_EQ(t.choose(kA, kTake, 0.0, rng), -1);  // a fallback the state does not have
  EXPECT_TRUE(t.model("chain").terminal[kA]);
}

TEST(TabularLearning, ACheckpointRestoresEverythingAndAnImpossiblePolicyIsRefused) {
  TabularLearning t(chain(), false, 0.9, 1.0, 1);
  play_the_chain(t);
  t.solve();
  LearnerState saved;
  t.save(saved);
  TabularLearning back(chain(), false, 0.9, 1.0, 1);
  back.load(LearnerState::parse(saved.text(), "state.txt"), "state.txt");
  LearnerState again;
  back.save(again);
  EXPECT_EQ(again.text(), saved.text());
  std::string text = saved.text();
  const auto at = text.find("policy ");
  text.replace(at, text.find('\n', at) - at, "policy 2 2");  // "take" in A
  EXPECT_THROW(back.load(LearnerState::parse(text, "state.txt"), "state.txt"), ConfigError);
}

}  // namespace
}  // namespace coulomb
