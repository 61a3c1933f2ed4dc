#include "coulomb/learning/mdp_solvers.h"

#include <gtest/gtest.h>

namespace coulomb {
namespace {

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

// Two states solved by hand. In "a", "safe" stays in a for reward 1; "risky" goes to the
// terminal "end" for reward 5. With gamma = 0.5: V(a) = max(1 + 0.5 V(a), 5) -> safe gives
// V = 2, risky gives 5, so pi(a) = risky, Q(a, safe) = 1 + 0.5 * 5 = 3.5.
const char* kTwoStates = R"(<coulomb-mdp format="1" name="two" gamma="0.5">
  <state name="a"/><state name="end" terminal="true"/>
  <action name="safe"/><action name="risky"/>
  <transition from="a" action="safe" to="a" probability="1" reward="1"/>
  <transition from="a" action="risky" to="end" probability="1" reward="5"/>
</coulomb-mdp>)";

TEST(ValueIteration, SolvesATwoStateMdpByHand) {
  const FiniteMdp m = parse_mdp(kTwoStates, "two.xml");
  const MdpSolution s = value_iteration(m, {0.5, 1e-12, 10000});
  EXPECT_TRUE(s.converged);
  EXPECT_NEAR(s.value[0], 5.0, 1e-9);
  EXPECT_NEAR(s.q[0][0], 3.5, 1e-9);
  EXPECT_NEAR(s.q[0][1], 5.0, 1e-9);
  EXPECT_EQ(s.policy[0], 1);
  EXPECT_EQ(s.policy[1], -1);
  EXPECT_EQ(s.value[1], 0.0);
}

TEST(ValueIteration, AHigherDiscountMakesPatienceWorthIt) {
  const FiniteMdp m = parse_mdp(kTwoStates, "two.xml");
  // gamma = 0.9: safe forever is worth 1 / (1 - 0.9) = 10 > 5.
  const MdpSolution s = value_iteration(m, {0.9, 1e-12, 100000});
  EXPECT_NEAR(s.value[0], 10.0, 1e-8);
  EXPECT_EQ(s.policy[0], 0);
}

TEST(ValueIteration, TheCorridorGoesForward) {
  const FiniteMdp m = load_mdp(kConfigs + "mdps/corridor.xml");
  const MdpSolution s = value_iteration(m, {m.gamma, 1e-12, 100000});
  for (int st = 0; st < 3; ++st) EXPECT_EQ(s.policy[static_cast<std::size_t>(st)], 0) << st;
  // Bellman optimality holds at the fixed point.
  for (int st = 0; st < 3; ++st) {
    double q = 0.0;
    for (const MdpTransition& t : m.outcomes[static_cast<std::size_t>(st)][0]) q += t.probability * (t.reward + m.gamma * s.value[static_cast<std::size_t>(t.next)]);
    EXPECT_NEAR(q, s.value[static_cast<std::size_t>(st)], 1e-9);
  }
}

TEST(PolicyEvaluation, MatchesTheLinearSystemSolvedByHand) {
  const FiniteMdp m = parse_mdp(kTwoStates, "two.xml");
  // pi(a) = 50/50: V = 0.5 (1 + 0.5 V) + 0.5 * 5  =>  V = 3 / 0.75 = 4.
  const MdpSolution s = evaluate_policy(m, uniform_policy(m), {0.5, 1e-12, 10000});
  EXPECT_NEAR(s.value[0], 4.0, 1e-9);
  EXPECT_NEAR(s.q[0][0], 3.0, 1e-9);
  EXPECT_NEAR(s.q[0][1], 5.0, 1e-9);
}

TEST(QLearning, ReachesTheValueIterationPolicyOnTheCorridor) {
  const FiniteMdp m = load_mdp(kConfigs + "mdps/corridor.xml");
  const MdpSolution exact = value_iteration(m, {m.gamma, 1e-12, 100000});
  QLearningOptions o;
  o.gamma = m.gamma;
  o.episodes = 20000;
  o.seed = 11;
  const MdpSolution learned = q_learning(m, o);
  EXPECT_EQ(learned.policy, exact.policy);
  for (int st = 0; st < 3; ++st) EXPECT_NEAR(learned.value[static_cast<std::size_t>(st)], exact.value[static_cast<std::size_t>(st)], 0.3) << st;
}

TEST(QLearning, OneSeedGivesTheSameQ) {
  const FiniteMdp m = load_mdp(kConfigs + "mdps/corridor.xml");
  QLearningOptions o;
  o.episodes = 300;
  EXPECT_EQ(q_learning(m, o).q, q_learning(m, o).q);
  QLearningOptions other = o;
  other.seed = 2;
  EXPECT_NE(q_learning(m, o).q, q_learning(m, other).q);
}

}  // namespace
}  // namespace coulomb
