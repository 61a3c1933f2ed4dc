#include "coulomb/params/theta.h"

#include <gtest/gtest.h>

namespace coulomb {
namespace {

TEST(Theta, NamesEveryParameterAndKeepsTypedAndFlatViewsInStep) {
  Theta t({"GotoBall", "Shoot"}, {"Attack"});
  EXPECT_EQ(t.size(), 2u * kVectorTypeCount * kObjectKindCount + 1 + kVectorTypeCount + kPsiParamCount + kArplParamCount +
                          kPsiChoiceStates);
  t.set_charge(1, VectorType::Kick, ObjectKind::OppGoal, -7.5);
  const int i = t.index_of("charge.Shoot.kick.OppGoal");
  ASSERT_GE(i, 0);
  EXPECT_EQ(t.value(static_cast<std::size_t>(i)), -7.5);
  t.set(static_cast<std::size_t>(t.index_of("risk.Attack.move")), 2.5);
  EXPECT_EQ(t.risk(0, VectorType::Move), 2.5);
  t.set(static_cast<std::size_t>(t.index_of("psi.kick_ratio")), 1.7);
  EXPECT_EQ(t.psi(PsiParam::KickRatio), 1.7);
  EXPECT_EQ(t.index_of("charge.Dance.move.Ball"), -1);
}

TEST(Theta, EveryParameterHasBoundsThatAreEnforced) {
  Theta t({"GotoBall"}, {"Attack"});
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Bounds b = t.info(i).bounds;
    EXPECT_LE(b.lower, b.upper) << t.info(i).name;
    EXPECT_TRUE(b.contains(t.value(i))) << t.info(i).name;
  }
  EXPECT_THROW(t.set_charge(0, VectorType::Move, ObjectKind::Ball, 1e6), std::out_of_range);
  EXPECT_THROW(t.set_agent_charge(std::nan("")), std::out_of_range);
  EXPECT_THROW(t.set_values(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(Theta, ArplBoundsAreNotLearnableUnlessAsked) {
  Theta t({"GotoBall"}, {"Attack"});
  EXPECT_FALSE(t.info(static_cast<std::size_t>(t.index_of("arpl.tangent"))).learnable);
  EXPECT_TRUE(t.info(static_cast<std::size_t>(t.index_of("psi.cone_half_angle"))).learnable);
}

TEST(Theta, PsiChoicesStartAtRuleAreChoicesNotQuantitiesAndNoContinuousLearnerSelectsThem) {
  Theta t({"GotoBall"}, {"Attack"});
  for (int s = 0; s < kPsiChoiceStates; ++s) {
    EXPECT_EQ(t.psi_choice(s), PsiChoice::Rule);
    EXPECT_EQ(psi_choice_state_of(psi_choice_state_name(s)), s);  // every name is one state's
    const int i = t.index_of("psi_choice." + psi_choice_state_name(s));
    ASSERT_GE(i, 0);
    EXPECT_EQ(t.info(static_cast<std::size_t>(i)).family, ParamFamily::PsiChoice);
    EXPECT_FALSE(t.info(static_cast<std::size_t>(i)).learnable);
  }
  const int s = psi_choice_state_of("Near.Shot.Closed.Marked");
  ASSERT_GE(s, 0);
  const PsiChoiceComponents c = psi_choice_components(s);
  EXPECT_EQ(c.goal, 0);
  EXPECT_EQ(c.aim, 0);
  EXPECT_EQ(c.cone, 1);
  EXPECT_EQ(c.pressure, 1);
  t.set_psi_choice(s, PsiChoice::Kick);
  EXPECT_EQ(t.psi_choice(s), PsiChoice::Kick);
  const auto i = static_cast<std::size_t>(t.index_of("psi_choice.Near.Shot.Closed.Marked"));
  EXPECT_EQ(t.value(i), 1.0);
  EXPECT_THROW(t.set(i, 0.5), std::out_of_range);  // between two choices: no choice at all
  std::vector<double> values = t.values();
  values[i] = -0.3;
  EXPECT_THROW(t.set_values(values), std::out_of_range);
  EXPECT_EQ(t.psi_choice(s), PsiChoice::Kick);  // a rejected vector changes nothing
  EXPECT_EQ(psi_choice_state_of("Near.Shot.Shut.Marked"), -1);
}

}  // namespace
}  // namespace coulomb
