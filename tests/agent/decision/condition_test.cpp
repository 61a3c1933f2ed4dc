#include "coulomb/decision/condition.h"

#include <gtest/gtest.h>

#include "test_world.h"

namespace coulomb {
namespace {

bool holds(const std::string& test, const ArplWorld& w) { return Condition::compile(test).evaluate(w); }

ArplWorld attack_world() {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 2.0, -15.0);          // Near
  test::place(w, ObjectKind::OppGoal, 0, 8.0, 5.0);         // Far
  test::place(w, ObjectKind::Opponent, 0, 5.0, 40.0);
  test::place(w, ObjectKind::Opponent, 3, 1.2, -80.0);      // the nearest opponent
  w.owner = BallOwner::Free;
  w.game.play = PlayState::Running;
  w.game.goals_for = 2;
  w.game.goals_against = 1;
  return w;
}

TEST(Condition, ComparesFuzzyDistances) {
  const ArplWorld w = attack_world();
  EXPECT_TRUE(holds("ball <= Near", w));
  EXPECT_FALSE(holds("ball < Near", w));
  EXPECT_TRUE(holds("opp_goal > Middle", w));
  EXPECT_TRUE(holds("opponent <= SoNear", w));  // the nearest of the opponents
  EXPECT_TRUE(holds("own_goal == Infinite", w));  // not seen at all
}

TEST(Condition, ComparesNumbersAndOtherOperands) {
  const ArplWorld w = attack_world();
  EXPECT_TRUE(holds("ball.abs_angle < 20", w));
  EXPECT_TRUE(holds("ball.angle < -10.5", w));
  EXPECT_TRUE(holds("opponent.distance < ball.distance", w));
  EXPECT_TRUE(holds("goal_difference >= 1", w));
  // Unknown objects have no distance or angle: every numeric comparison on them is false.
  EXPECT_FALSE(holds("own_goal.distance < 100", w));
  EXPECT_FALSE(holds("own_goal.distance > 100", w));
  EXPECT_FALSE(holds("own_goal.abs_angle < 20", w));
  EXPECT_FALSE(holds("own_goal.angle != 0", w));
}

TEST(Condition, ComparesGameStateNames) {
  const ArplWorld w = attack_world();
  EXPECT_TRUE(holds("owner == Free", w));
  EXPECT_TRUE(holds("owner != Me", w));
  EXPECT_TRUE(holds("play == Running and setpiece == None", w));
  EXPECT_TRUE(holds("role == Player", w));
}

TEST(Condition, CombinesWithAndOrNotAndParentheses) {
  const ArplWorld w = attack_world();
  EXPECT_TRUE(holds("not owner == Me and (ball <= Near or opp_goal <= Near)", w));
  EXPECT_FALSE(holds("not (ball <= Near)", w));
  EXPECT_TRUE(holds("owner == Me or owner == Free and ball.visible", w));  // and binds tighter
  EXPECT_TRUE(holds("ball.known and not virtual_point.known", w));
  EXPECT_FALSE(holds("handler", w));
}

TEST(Condition, NestingAndLengthAreBoundedSoAHostileTestCannotOverflowTheStack) {
  const ArplWorld w = attack_world();
  const int deepest = kMaxConditionNesting;
  EXPECT_TRUE(holds(std::string(deepest, '(') + "ball <= Near" + std::string(deepest, ')'), w));
  EXPECT_THROW(Condition::compile(std::string(deepest + 1, '(') + "ball <= Near" + std::string(deepest + 1, ')')),
               ConditionError);
  // What crashed the parser before the limit: 20 000 parentheses, 100 000 'not's.
  EXPECT_THROW(Condition::compile(std::string(20000, '(') + "handler" + std::string(20000, ')')), ConditionError);
  std::string nots;
  for (int i = 0; i < 100000; ++i) nots += "not ";
  EXPECT_THROW(Condition::compile(nots + "handler"), ConditionError);
  // A long chain of 'and's evaluates by recursion too: the length bounds it.
  std::string chain = "handler";
  while (chain.size() <= kMaxConditionLength) chain += " and handler";
  EXPECT_THROW(Condition::compile(chain), ConditionError);
}

TEST(Condition, ReportsTheColumnOfTheFirstDefect) {
  auto column_of = [](const std::string& text) {
    try {
      Condition::compile(text);
    } catch (const ConditionError& e) {
      return static_cast<int>(e.column());
    }
    return -1;
  };
  EXPECT_EQ(column_of("bal <= Near"), 0);
  EXPECT_EQ(column_of("ball <= Nearish"), 8);
  EXPECT_EQ(column_of("ball.colour"), 5);
  EXPECT_EQ(column_of("owner < Me"), 6);
  EXPECT_EQ(column_of("owner == Goalkeeper"), 9);
  EXPECT_EQ(column_of("(ball <= Near"), 13);
  EXPECT_EQ(column_of("ball <= Near )"), 13);
  EXPECT_EQ(column_of("ball"), 4);
  EXPECT_EQ(column_of("ball.distance < nan"), 16);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Condition, ReadsShirtNumberBallRankCarriedDistanceAndThePassTarget) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 3.0, 0.0);
  test::place(w, ObjectKind::Teammate, 2, 4.0, 90.0);
  w.player = 3;
  w.ball_rank = 1;
  w.carried = 2.5;
  EXPECT_TRUE(Condition::compile("player == 3 and ball_rank == 1").evaluate(w));
  EXPECT_TRUE(Condition::compile("carried > 2.2").evaluate(w));
  EXPECT_FALSE(Condition::compile("pass_target.known").evaluate(w));  // the World Model chose none
  w.pass_target = 2;
  EXPECT_TRUE(Condition::compile("pass_target.known and pass_target.distance > 3.9").evaluate(w));
  // to_ball: the teammate is 5 m from the ball (3-4-5).
  EXPECT_TRUE(Condition::compile("teammate.to_ball > 4.99 and teammate.to_ball < 5.01").evaluate(w));
  EXPECT_THROW(Condition::compile("pass_target.speed > 1"), ConditionError);
}

}  // namespace
}  // namespace coulomb
