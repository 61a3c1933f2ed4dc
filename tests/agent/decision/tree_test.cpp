#include "coulomb/decision/tree.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"
#include "test_world.h"

namespace coulomb {
namespace {

using ::testing::HasSubstr;

const char* kTree = R"(<coulomb-tree format="1" name="small">
  <strategic>
    <if test="play == Stopped"><strategy name="Defend"/></if>
    <strategy from="coach"/>
  </strategic>
  <strategy name="Attack">
    <if test="owner == Me">
      <if test="opp_goal <= Middle"><local name="Shoot"/></if>
    </if>
    <local name="GotoBall"/>
  </strategy>
  <strategy name="Defend">
    <local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0"/>
  </strategy>
  <local name="GotoBall">
    <if test="ball <= Close"><atomic name="MoveNHandleOn"/></if>
    <atomic name="Move"/>
  </local>
  <local name="Shoot"><atomic name="Kick"/></local>
</coulomb-tree>
)";

std::string error_of(const std::string& text) {
  try {
    parse_tree(text, "t.xml", test::small_theta());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> labels(const DecisionTree& tree, const TreeDecision& d) {
  std::vector<std::string> out;
  for (auto id : d.path) out.push_back(tree.label(id));
  return out;
}

TEST(DecisionTree, TraversesStrategicThenLocalThenAtomic) {
  const Theta theta = test::small_theta();
  const auto tree = parse_tree(kTree, "t.xml", theta);
  ArplWorld w;
  w.game.play = PlayState::Running;
  w.owner = BallOwner::Me;
  w.coach_strategy = 0;  // Attack
  test::place(w, ObjectKind::OppGoal, 0, 3.0, 0.0);
  test::place(w, ObjectKind::Ball, 0, 0.3, 0.0);
  TreeDecision d;
  tree->decide(w, d);
  EXPECT_EQ(d.strategy, theta.strategy_index("Attack"));
  EXPECT_EQ(d.local, theta.local_index("Shoot"));
  EXPECT_EQ(d.atomic, AtomicDecision::Kick);
  EXPECT_THAT(labels(*tree, d), ::testing::ElementsAre("strategy from coach", "if owner == Me", "if opp_goal <= Middle",
                                                       "local Shoot", "atomic Kick"));
}

TEST(DecisionTree, ALocalOverrideReplacesTheStrategyBlockForItsStrategiesAndPlayersOnly) {
  const Theta theta = test::small_theta();
  const auto tree = parse_tree(kTree, "t.xml", theta);
  ArplWorld w;
  w.game.play = PlayState::Running;
  w.owner = BallOwner::Me;
  w.coach_strategy = static_cast<std::uint8_t>(theta.strategy_index("Attack"));
  test::place(w, ObjectKind::OppGoal, 0, 3.0, 0.0);
  test::place(w, ObjectKind::Ball, 0, 0.1, 0.0);
  LocalOverride o;
  o.strategies = 1u << theta.strategy_index("Attack");
  o.local = theta.local_index("GotoBall");
  TreeDecision d;
  tree->decide(w, d, o);
  EXPECT_EQ(d.local, theta.local_index("GotoBall"));  // the tree alone would Shoot
  EXPECT_EQ(d.atomic, AtomicDecision::MoveNHandleOn);  // GotoBall's own block, ball <= Close
  w.role = Role::Goalie;
  tree->decide(w, d, o);
  EXPECT_EQ(d.local, theta.local_index("Shoot"));
  w.role = Role::Player;
  w.game.play = PlayState::Stopped;  // Defend: not an overridden strategy
  tree->decide(w, d, o);
  EXPECT_EQ(d.strategy, theta.strategy_index("Defend"));
  EXPECT_EQ(d.local, theta.local_index("GotoBall"));
}

TEST(DecisionTree, AnOverrideWhileTheTreePicksALocalReplacesThatLocalOnlyAndSaysWhatTheTreePicked) {
  const Theta theta = test::small_theta();
  const auto tree = parse_tree(kTree, "t.xml", theta);
  ArplWorld w;
  w.game.play = PlayState::Running;
  w.owner = BallOwner::Me;
  w.coach_strategy = static_cast<std::uint8_t>(theta.strategy_index("Attack"));
  test::place(w, ObjectKind::OppGoal, 0, 3.0, 0.0);
  test::place(w, ObjectKind::Ball, 0, 0.1, 0.0);
  LocalOverride o;
  o.strategies = 1u << theta.strategy_index("Attack");
  o.local = theta.local_index("Shoot");
  o.while_tree_picks = theta.local_index("GotoBall");
  TreeDecision d;
  tree->decide(w, d, o);  // the tree shoots: not the local the override replaces
  EXPECT_EQ(d.local, theta.local_index("Shoot"));
  EXPECT_EQ(d.tree_local, theta.local_index("Shoot"));
  w.owner = BallOwner::Opponent;  // the tree goes to the ball: replaced
  tree->decide(w, d, o);
  EXPECT_EQ(d.local, theta.local_index("Shoot"));
  EXPECT_EQ(d.tree_local, theta.local_index("GotoBall"));
  EXPECT_EQ(d.atomic, AtomicDecision::Kick);
  EXPECT_THAT(labels(*tree, d), ::testing::ElementsAre("strategy from coach", "atomic Kick"));
  LocalOverride always = o;
  always.while_tree_picks = -1;
  tree->decide(w, d, always);  // an unconditional override does not ask the strategy block
  EXPECT_EQ(d.local, theta.local_index("Shoot"));
  EXPECT_EQ(d.tree_local, -1);
}

TEST(DecisionTree, AForcedLocalPlacesTheVirtualPointOfItsOwnLeafOnlyWhenAsked) {
  const Theta theta = test::small_theta();
  const auto tree = parse_tree(kTree, "t.xml", theta);
  ArplWorld w;
  w.game.play = PlayState::Stopped;  // Defend: GotoBall 1 m in front of the own goal
  test::place(w, ObjectKind::OwnGoal, 0, 4.0, 180.0);
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  TreeDecision natural;
  tree->decide(w, natural);
  ASSERT_TRUE(natural.virtual_point.has_value());
  LocalOverride o;
  o.strategies = 1u << theta.strategy_index("Defend");
  o.local = theta.local_index("GotoBall");
  TreeDecision d;
  tree->decide(w, d, o);
  EXPECT_FALSE(d.virtual_point.has_value());
  o.with_virtual_point = true;
  tree->decide(w, d, o);
  ASSERT_TRUE(d.virtual_point.has_value());
  EXPECT_EQ(d.virtual_point->distance, natural.virtual_point->distance);
  EXPECT_EQ(d.virtual_point->angle, natural.virtual_point->angle);
}

TEST(DecisionTree, AnIfWhoseBodyFallsThroughIsNotOnThePath) {
  const auto tree = parse_tree(kTree, "t.xml", test::small_theta());
  ArplWorld w;
  w.game.play = PlayState::Running;
  w.owner = BallOwner::Me;
  test::place(w, ObjectKind::OppGoal, 0, 9.0, 0.0);  // too far to shoot
  test::place(w, ObjectKind::Ball, 0, 1.0, 0.0);
  TreeDecision d;
  tree->decide(w, d);
  EXPECT_THAT(labels(*tree, d), ::testing::ElementsAre("strategy from coach", "local GotoBall", "atomic Move"));
}

TEST(DecisionTree, RefereeStateOverridesTheCoachAndLeavesSetAVirtualPoint) {
  const Theta theta = test::small_theta();
  const auto tree = parse_tree(kTree, "t.xml", theta);
  ArplWorld w;
  w.game.play = PlayState::Stopped;
  test::place(w, ObjectKind::OwnGoal, 0, 4.0, 180.0);
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  TreeDecision d;
  tree->decide(w, d);
  EXPECT_EQ(d.strategy, theta.strategy_index("Defend"));
  ASSERT_TRUE(d.virtual_point.has_value());
  // 1 m from the own goal (4 m behind) toward the ball (2 m ahead): 3 m behind the agent.
  EXPECT_NEAR(d.virtual_point->distance, 3.0, 1e-9);
  EXPECT_NEAR(std::abs(d.virtual_point->angle), 180.0, 1e-9);
}

TEST(DecisionTree, AnUnknownCoachStrategyIsFlagged) {
  const auto tree = parse_tree(kTree, "t.xml", test::small_theta());
  ArplWorld w;
  w.game.play = PlayState::Running;
  w.coach_strategy = 9;
  TreeDecision d;
  tree->decide(w, d);
  EXPECT_TRUE(d.coach_strategy_invalid);
  EXPECT_EQ(d.strategy, 0);
}

TEST(DecisionTree, ErrorsNameFileAndLine) {
  EXPECT_THAT(error_of("<coulomb-tree format=\"1\" name=\"x\">\n  <strategic>\n  </strategic"),
              HasSubstr("t.xml:3: malformed XML"));
  EXPECT_THAT(error_of("<coulomb-tree name=\"x\"/>"), HasSubstr("t.xml:1: <coulomb-tree> has no format"));
  EXPECT_THAT(error_of("<coulomb-tree format=\"9\" name=\"x\"/>"), HasSubstr("format version 9 is not supported"));

  std::string unknown_local = kTree;
  unknown_local.replace(unknown_local.find("<local name=\"Shoot\"/>"), 21, "<local name=\"Dance\"/>");
  EXPECT_THAT(error_of(unknown_local), HasSubstr("t.xml:8: unknown local decision 'Dance'"));

  std::string unknown_atomic = kTree;
  unknown_atomic.replace(unknown_atomic.find("\"Kick\""), 6, "\"Jump\"");
  EXPECT_THAT(error_of(unknown_atomic), HasSubstr("t.xml:19: unknown atomic decision 'Jump'"));

  std::string bad_test = kTree;
  bad_test.replace(bad_test.find("ball <= Close"), 13, "ball <== Close");
  EXPECT_THAT(error_of(bad_test), HasSubstr("t.xml:16: test \"ball <== Close\""));

  std::string missing_attr = kTree;
  missing_attr.replace(missing_attr.find("<atomic name=\"Move\"/>"), 21, "<atomic/>");
  EXPECT_THAT(error_of(missing_attr), HasSubstr("t.xml:17: <atomic> is missing attribute 'name'"));

  std::string unreachable = kTree;
  unreachable.replace(unreachable.find("<atomic name=\"Move\"/>"), 21, "<atomic name=\"Move\"/><atomic name=\"Stop\"/>");
  EXPECT_THAT(error_of(unreachable), HasSubstr("t.xml:17: unreachable"));

  std::string no_default = kTree;
  no_default.replace(no_default.find("    <atomic name=\"Move\"/>\n"), 26, "");
  EXPECT_THAT(error_of(no_default), HasSubstr("t.xml:15: <local> block must end in a decision"));

  std::string missing_strategy = kTree;
  missing_strategy.replace(missing_strategy.find("<strategy name=\"Defend\">"), 24, "<strategy name=\"Attack\">");
  EXPECT_THAT(error_of(missing_strategy), HasSubstr("defined twice"));
}

TEST(DecisionTree, ExportsAGraphvizGraph) {
  const auto tree = parse_tree(kTree, "t.xml", test::small_theta());
  const std::string dot = tree_to_dot(*tree);
  EXPECT_THAT(dot, HasSubstr("digraph \"small\""));
  EXPECT_THAT(dot, HasSubstr("label=\"if opp_goal <= Middle\""));
  EXPECT_THAT(dot, HasSubstr("label=\"local GotoBall\""));
  EXPECT_THAT(dot, HasSubstr("style=dashed"));  // a leaf hands over to the block it chose
}

TEST(DecisionTree, TheShippedBaselineHasTheThesisDecisionCounts) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  const auto tree = load_tree(team.tree_path, team.theta);
  EXPECT_GE(tree->strategic_decision_count(), 6u);
  EXPECT_GE(tree->local_decision_count(), 12u);
  EXPECT_GE(tree->atomic_decision_count(), 5u);
  for (const char* name : {"GotoBall", "LocalAttack", "GotoGoal"}) EXPECT_GE(team.theta.local_index(name), 0) << name;
  for (const char* name : {"Attack", "Defend"}) EXPECT_GE(team.theta.strategy_index(name), 0) << name;
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(VirtualPoint, LateralSpreadsToTheLeftOfTheAnchorToTowardLine) {
  ArplWorld w;
  test::place(w, ObjectKind::OwnGoal, 0, 5.0, 180.0);  // behind me
  test::place(w, ObjectKind::Ball, 0, 3.0, 0.0);       // ahead
  VirtualPointSpec spec;
  spec.active = true;
  parse_object_ref("own_goal", spec.anchor);
  parse_object_ref("ball", spec.toward);
  spec.offset = 4.0;
  spec.lateral = 2.0;
  const auto p = place_virtual_point(spec, w);
  ASSERT_TRUE(p.has_value());
  // From (-5, 0) toward (3, 0): 4 m on is (-1, 0); 2 m to the left is (-1, 2).
  const Vec2 v = polar_to_vec(p->distance, p->angle);
  EXPECT_NEAR(v.x(), -1.0, 1e-9);
  EXPECT_NEAR(v.y(), 2.0, 1e-9);
}

// A team with two tree parameters, and a tree whose mirrored leaves share the width.
Theta theta_with_tree_params(double depth, double width) {
  const Theta base = test::small_theta();
  Theta t(base.locals(), base.strategies(), base.bounds(), {{"defend.depth", {0.5, 6.0}}, {"defend.width", {0.0, 3.0}}});
  for (std::size_t i = 0; i < base.size(); ++i) t.set(i, base.value(i));
  t.set(static_cast<std::size_t>(t.tree_param_index("defend.depth")), depth);
  t.set(static_cast<std::size_t>(t.tree_param_index("defend.width")), width);
  return t;
}

std::string tree_with_params(const std::string& leaves) {
  std::string text = kTree;
  const std::string old_leaf = R"(<local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0"/>)";
  return text.replace(text.find(old_leaf), old_leaf.size(), leaves);
}

const char* kMirroredLeaves =
    R"(<if test="player == 2"><local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0" lateral="2.0" offset_param="defend.depth" lateral_param="defend.width"/></if>
    <local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0" lateral="-2.0" offset_param="defend.depth" lateral_param="defend.width"/>)";

Vec2 defend_point(const DecisionTree& tree, const Theta* live, int player) {
  ArplWorld w;
  w.game.play = PlayState::Stopped;  // Defend
  w.player = static_cast<std::uint8_t>(player);
  test::place(w, ObjectKind::OwnGoal, 0, 5.0, 180.0);  // behind me
  test::place(w, ObjectKind::Ball, 0, 3.0, 0.0);       // ahead
  TreeDecision d;
  if (live != nullptr) tree.decide(w, *live, d);
  else tree.decide(w, d);
  EXPECT_TRUE(d.virtual_point.has_value());
  return d.virtual_point ? polar_to_vec(d.virtual_point->distance, d.virtual_point->angle) : Vec2(0.0, 0.0);
}

TEST(VirtualPoint, ALeafNamingATreeParameterTakesItsOffsetAndLateralFromThetaWithTheLiteralsSign) {
  const auto tree = parse_tree(tree_with_params(kMirroredLeaves), "t.xml", theta_with_tree_params(3.0, 1.5));
  // From the goal (-5, 0) toward the ball (3, 0): 3 m on, 1.5 m to the left (player 2) or right.
  const Vec2 left = defend_point(*tree, nullptr, 2), right = defend_point(*tree, nullptr, 3);
  EXPECT_NEAR(left.x(), -2.0, 1e-9);
  EXPECT_NEAR(left.y(), 1.5, 1e-9);
  EXPECT_NEAR(right.y(), -1.5, 1e-9);
  // The robot's live θ decides, not the θ the tree was loaded with: a learner's change counts.
  const Theta moved = theta_with_tree_params(5.0, 0.5);
  const Vec2 live = defend_point(*tree, &moved, 3);
  EXPECT_NEAR(live.x(), 0.0, 1e-9);
  EXPECT_NEAR(live.y(), -0.5, 1e-9);
  // A team that declares no such parameter keeps the tree's literals.
  const auto plain = parse_tree(tree_with_params(kMirroredLeaves), "t.xml", test::small_theta());
  const Vec2 literal = defend_point(*plain, nullptr, 3);
  EXPECT_NEAR(literal.x(), -4.0, 1e-9);
  EXPECT_NEAR(literal.y(), -2.0, 1e-9);
}

TEST(VirtualPoint, TreeParametersAreCheckedAgainstTheLeafsLimitsAndMustBeUsed) {
  auto error = [](const std::string& leaves, const Theta& theta) {
    try {
      parse_tree(tree_with_params(leaves), "t.xml", theta);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const Theta theta = theta_with_tree_params(3.0, 1.5);
  // Declared by the team, named by no leaf: a typo on one side.
  EXPECT_THAT(error(R"(<local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0" offset_param="defend.depth"/>)", theta),
              HasSubstr("t.xml:1: the team declares tree parameter 'defend.width', which no leaf of this tree names"));
  // A guarding point's depth is 0 .. 3 m: a parameter that could reach 6 m is refused.
  EXPECT_THAT(error(R"(<if test="player == 9"><local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0" lateral_param="defend.width"/></if>
    <local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0" guard="0.7" offset_param="defend.depth"/>)", theta),
              HasSubstr("tree parameter 'defend.depth' (bounds 0.5 .. 6) would put the point's offset outside 0 .. 3 m"));
  EXPECT_THAT(error(R"(<local name="GotoBall" anchor="own_goal" toward="ball" offset="1.0" guard="0.7" lateral_param="defend.width"/>)", theta),
              HasSubstr("a guarding point places itself"));
  // A team that declares tree parameters must declare every name its leaves use: a misspelt
  // leaf would silently keep its literal.
  std::string misspelt = kMirroredLeaves;
  misspelt.replace(misspelt.rfind("defend.width"), 12, "defend.widht");
  EXPECT_THAT(error(misspelt, theta), HasSubstr("t.xml:14: lateral_param names tree parameter 'defend.widht', which the team file does not declare"));
  std::string bad_name = kMirroredLeaves;
  bad_name.replace(bad_name.rfind("defend.width"), 12, "Defend Width");
  EXPECT_THAT(error(bad_name, theta), HasSubstr("t.xml:14: lateral_param 'Defend Width' is no tree parameter name"));
  EXPECT_EQ(error(kMirroredLeaves, theta), "");
}

TEST(VirtualPoint, APointBeyondALineIsPulledBackOntoTheField) {
  ArplWorld w;
  test::place(w, ObjectKind::CenterMark, 0, 6.0, 180.0);   // the field is behind me ...
  test::place(w, ObjectKind::OppGoalLine, 0, 2.0, 0.0);    // ... and its goal line 2 m ahead
  test::place(w, ObjectKind::OppGoal, 0, 2.0, 0.0);
  VirtualPointSpec spec;
  spec.active = true;
  parse_object_ref("opp_goal", spec.anchor);
  parse_object_ref("center", spec.toward);
  spec.offset = -1.5;  // 1.5 m behind the goal: off the field
  const Vec2 v = [&] {
    const auto p = place_virtual_point(spec, w);
    return polar_to_vec(p->distance, p->angle);
  }();
  EXPECT_NEAR(v.x(), 2.0 - 0.7, 1e-9);  // 0.7 m inside the line
  // Standing outside the field, beyond that line, the field is the other way.
  test::place(w, ObjectKind::CenterMark, 0, 10.0, 0.0);
  test::place(w, ObjectKind::OppGoalLine, 0, 1.0, 0.0);
  test::place(w, ObjectKind::OppGoal, 0, 1.0, 0.0);
  spec.offset = 0.0;  // on the goal line
  const auto q = place_virtual_point(spec, w);
  EXPECT_NEAR(polar_to_vec(q->distance, q->angle).x(), 1.0 + 0.7, 1e-9);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(VirtualPoint, BallClearanceKeepsThePointOutOfTheRestartCircleAndOnTheField) {
  // Their free kick 2.5 m from my goal line; my place is 2 m out from the goal toward the ball.
  const test::FieldPose me{-5.0, 1.0, 0.0};
  ArplWorld w = test::on_field(me);
  test::place_at(w, ObjectKind::Ball, 0, me, -6.5, 1.5);
  VirtualPointSpec spec;
  spec.active = true;
  parse_object_ref("own_goal", spec.anchor);
  parse_object_ref("ball", spec.toward);
  spec.offset = 2.0;
  auto field_point = [&] {
    const auto p = place_virtual_point(spec, w);
    const Vec2 v = polar_to_vec(p->distance, p->angle);  // agent frame, yaw 0: field axes
    return Vec2(me.x + v.x(), me.y + v.y());
  };
  const Vec2 ball(-6.5, 1.5);
  ASSERT_LT((field_point() - ball).norm(), 3.0);  // without a clearance: inside the circle
  spec.ball_clearance = 3.6;
  const Vec2 p = field_point();
  EXPECT_GE((p - ball).norm(), 3.6 - 1e-9);
  EXPECT_LE(p.x(), 9.0 - 0.7 + 1e-9);
  EXPECT_GE(p.x(), -9.0 + 0.7 - 1e-9);  // not behind the own goal line
  EXPECT_LE(std::abs(p.y()), 6.0 - 0.7 + 1e-9);
}

TEST(VirtualPoint, TowardAnObjectsPathMeetsItWhereItCrossesThePointsCircle) {
  // The own goal 5 m behind me; a shot from 4 m in front of it and 2 m to the side, aimed at
  // the near post, is expected 2.6 m on after n cycles.
  ArplWorld w;
  test::place(w, ObjectKind::OwnGoal, 0, 5.0, 180.0);
  const Vec2 goal(-5.0, 0.0), now = goal + Vec2(4.0, 2.0), toward_post = Vec2(-4.0, -1.1).normalized();
  ArplObject& ball = w.objects[slot_of(ObjectKind::Ball, 0)];
  ball = test::seen(now.norm(), vec_angle_deg(now));
  const Vec2 ahead = now + 2.6 * toward_post;
  ball.ahead_distance = ahead.norm();
  ball.ahead_angle = vec_angle_deg(ahead);
  VirtualPointSpec spec;
  spec.active = true;
  parse_object_ref("own_goal", spec.anchor);
  parse_object_ref("ball", spec.toward);
  spec.toward.path = true;
  spec.offset = 1.0;
  auto placed = [&] {
    const auto p = place_virtual_point(spec, w);
    return Vec2(polar_to_vec(p->distance, p->angle));
  };
  const Vec2 p = placed();
  EXPECT_NEAR((p - goal).norm(), 1.0, 1e-9);  // on the keeper's circle ...
  const Vec2 off_path = (p - now) - (p - now).dot(toward_post) * toward_post;
  EXPECT_NEAR(off_path.norm(), 0.0, 1e-9);  // ... and on the shot's path
  // Toward where the ball will be (.ahead) the keeper would stand half a metre off the path.
  spec.toward.path = false;
  spec.toward.ahead = true;
  const Vec2 q = placed();
  EXPECT_GT(((q - now) - (q - now).dot(toward_post) * toward_post).norm(), 0.3);
  // A still ball has no path: the point is toward where it is.
  ball.ahead_distance = ball.distance;
  ball.ahead_angle = ball.angle;
  spec.toward.path = true;
  spec.toward.ahead = false;
  const Vec2 still = placed();
  EXPECT_NEAR(std::abs(normalize_deg(vec_angle_deg(still - goal) - vec_angle_deg(now - goal))), 0.0, 1e-9);
}

TEST(VirtualPoint, ALineMarginLetsAKeeperStandOnItsGoalLine) {
  ArplWorld w;
  test::place(w, ObjectKind::CenterMark, 0, 6.0, 0.0);   // the field ahead of me ...
  test::place(w, ObjectKind::OwnGoalLine, 0, 2.0, 180.0);  // ... my goal line 2 m behind
  test::place(w, ObjectKind::OwnGoal, 0, 2.0, 180.0);
  VirtualPointSpec spec;
  spec.active = true;
  parse_object_ref("own_goal", spec.anchor);
  parse_object_ref("center", spec.toward);
  spec.offset = 0.1;
  auto x = [&] {
    const auto p = place_virtual_point(spec, w);
    return polar_to_vec(p->distance, p->angle).x();
  };
  EXPECT_NEAR(x(), -2.0 + kDefaultLineMargin, 1e-9);  // kept clear of the line by default
  spec.line_margin = 0.25;
  EXPECT_NEAR(x(), -2.0 + 0.25, 1e-9);
}

// The baseline team's θ without its tree parameters, for the small trees written here (a team's
// declared parameters must each be named by a leaf of its tree).
Theta baseline_theta_without_tree_params() {
  const Theta full = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml").theta;
  Theta t(full.locals(), full.strategies(), full.bounds());
  for (std::size_t i = 0; i < full.tree_param_base(); ++i) t.set(i, full.value(i));
  return t;
}

TEST(VirtualPoint, TheLineMarginIsReadFromTheTreeAndBounded) {
  const Theta theta = baseline_theta_without_tree_params();
  auto tree_with = [&](const std::string& margin) {
    return "<coulomb-tree format=\"1\" name=\"t\"><strategic><strategy name=\"Attack\"/></strategic>"
           "<strategy name=\"Attack\"><local name=\"KeepGoal\" anchor=\"own_goal\" toward=\"ball\" offset=\"0.3\" "
           "line_margin=\"" + margin + "\"/></strategy>"
           "<strategy name=\"Defend\"><local name=\"Wait\"/></strategy><strategy name=\"CounterAttack\"><local name=\"Wait\"/></strategy>"
           "<strategy name=\"OwnSetPiece\"><local name=\"Wait\"/></strategy><strategy name=\"TheirSetPiece\"><local name=\"Wait\"/></strategy>"
           "<strategy name=\"Stopped\"><local name=\"Wait\"/></strategy>"
           "<local name=\"KeepGoal\"><atomic name=\"Move\"/></local><local name=\"Wait\"><atomic name=\"Stop\"/></local></coulomb-tree>";
  };
  const auto tree = parse_tree(tree_with("0.25"), "t.xml", theta);
  bool found = false;
  for (const TreeNode& n : tree->nodes())
    if (n.virtual_point.active) {
      EXPECT_DOUBLE_EQ(n.virtual_point.line_margin, 0.25);
      found = true;
    }
  EXPECT_TRUE(found);
  EXPECT_THROW(parse_tree(tree_with("-0.1"), "t.xml", theta), ConfigError);
  EXPECT_THROW(parse_tree(tree_with("2.5"), "t.xml", theta), ConfigError);
}

TEST(VirtualPoint, BallClearanceIsReadFromTheTreeAndBounded) {
  const Theta theta = baseline_theta_without_tree_params();
  auto tree_with = [&](const std::string& clearance) {
    return "<coulomb-tree format=\"1\" name=\"t\"><strategic><strategy name=\"Attack\"/></strategic>"
           "<strategy name=\"Attack\"><local name=\"KeepGoal\" anchor=\"own_goal\" toward=\"ball\" offset=\"1\" "
           "ball_clearance=\"" + clearance + "\"/></strategy>"
           "<strategy name=\"Defend\"><local name=\"Wait\"/></strategy><strategy name=\"CounterAttack\"><local name=\"Wait\"/></strategy>"
           "<strategy name=\"OwnSetPiece\"><local name=\"Wait\"/></strategy><strategy name=\"TheirSetPiece\"><local name=\"Wait\"/></strategy>"
           "<strategy name=\"Stopped\"><local name=\"Wait\"/></strategy>"
           "<local name=\"KeepGoal\"><atomic name=\"Move\"/></local><local name=\"Wait\"><atomic name=\"Stop\"/></local></coulomb-tree>";
  };
  EXPECT_NO_THROW(parse_tree(tree_with("3.6"), "t.xml", theta));
  EXPECT_THROW(parse_tree(tree_with("-1"), "t.xml", theta), ConfigError);
  EXPECT_THROW(parse_tree(tree_with("11"), "t.xml", theta), ConfigError);
}

// A keeper's place guarding its goal (guard=...): my own goal's line is x = -9, its posts at
// y = ±1; I stand at (-6, 0) facing the far goal, so the agent frame is the field's, shifted.
struct GuardedGoal {
  test::FieldPose me{-6.0, 0.0, 0.0};
  ArplWorld w = test::on_field(me);
  VirtualPointSpec spec;
  GuardedGoal() {
    spec.active = true;
    parse_object_ref("own_goal", spec.anchor);
    parse_object_ref("ball", spec.toward);
    spec.offset = 0.45;
    spec.guard = 1.0;
    spec.line_margin = 0.3;
  }
  void ball_at(double x, double y) { ball_moving(x, y, x, y); }
  void ball_moving(double x, double y, double ahead_x, double ahead_y) {
    test::place_at(w, ObjectKind::Ball, 0, me, x, y);
    ArplObject& ball = w.objects[slot_of(ObjectKind::Ball, 0)];
    const Vec2 ahead(ahead_x - me.x, ahead_y - me.y);
    ball.ahead_distance = ahead.norm();
    ball.ahead_angle = vec_angle_deg(ahead);
  }
  Vec2 place() const {
    const auto p = place_virtual_point(spec, w);
    const Vec2 v = polar_to_vec(p->distance, p->angle);
    return Vec2(me.x + v.x(), me.y + v.y());
  }
};

TEST(VirtualPoint, AGuardingPointStandsOnTheLineFromTheBallToTheGoalCentreAtItsDepth) {
  GuardedGoal g;
  g.ball_at(-5.0, 2.0);  // 4 m out, 2 m to the left
  const Vec2 p = g.place();
  EXPECT_NEAR(p.x(), -9.0 + 0.45, 1e-9);
  EXPECT_NEAR(p.y(), 2.0 * 0.45 / 4.0, 1e-9);
}

TEST(VirtualPoint, AGuardingPointGoesToTheNearPostForABallBesideTheGoal) {
  GuardedGoal g;
  g.ball_at(-8.8, -3.0);  // nearer the line than the keeper's depth, right of the goal
  EXPECT_NEAR(g.place().x(), -9.0 + 0.45, 1e-9);
  EXPECT_NEAR(g.place().y(), -1.0, 1e-9);
  g.ball_at(-8.0, 5.0);  // wide, 1 m out: the line to the centre crosses beyond the post
  EXPECT_NEAR(g.place().y(), 1.0, 1e-9);
  g.ball_at(-8.8, 0.1);  // loose in front of the mouth, nearer the line: level with it, not at a post
  EXPECT_NEAR(g.place().y(), 0.1, 1e-9);
}

TEST(VirtualPoint, AGuardingPointTakesTheGoalLineFromTheFieldsAxisWhenTheKeeperStandsOnIt) {
  // On its line the line's nearest point is unknown (and beside it, noise): the axis from the
  // centre mark places the goal line all the same.
  GuardedGoal g;
  g.me = {-9.0, 0.3, 0.0};
  g.w = test::on_field(g.me);
  g.w.objects[slot_of(ObjectKind::OwnGoalLine, 0)] = ArplObject{};
  g.ball_at(-5.0, 2.0);
  const Vec2 p = g.place();
  EXPECT_NEAR(p.x(), -9.0 + 0.45, 1e-9);
  EXPECT_NEAR(p.y(), 2.0 * 0.45 / 4.0, 1e-9);
}

TEST(VirtualPoint, AGuardingPointMeetsAShotWhereItsPathCrossesTheKeepersDepth) {
  GuardedGoal g;
  // From (-5, 2) toward the goal, 0.4 m left of its centre: 0.4 m sideways per metre closer.
  g.ball_moving(-5.0, 2.0, -6.5, 1.4);
  const Vec2 p = g.place();
  EXPECT_NEAR(p.x(), -9.0 + 0.45, 1e-9);
  EXPECT_NEAR(p.y(), 2.0 - 0.4 * (4.0 - 0.45), 1e-9);
  // A path that passes wide of the posts is no shot: the point stays between ball and centre.
  g.ball_moving(-5.0, 2.0, -6.0, 2.5);
  EXPECT_NEAR(g.place().y(), 2.0 * 0.45 / 4.0, 1e-9);
  // Nor is a ball moving away from the goal.
  g.ball_moving(-5.0, 2.0, -4.0, 1.6);
  EXPECT_NEAR(g.place().y(), 2.0 * 0.45 / 4.0, 1e-9);
}

TEST(VirtualPoint, AGuardingPointGuardsTheOpponentGoalAlike) {
  // A point for marking the far goal's mouth: the same geometry, mirrored.
  GuardedGoal g;
  g.me = {6.0, 0.0, 0.0};
  g.w = test::on_field(g.me);
  parse_object_ref("opp_goal", g.spec.anchor);
  g.ball_at(5.0, 2.0);  // 4 m out from the far goal, 2 m to the left
  const Vec2 p = g.place();
  EXPECT_NEAR(p.x(), 9.0 - 0.45, 1e-9);
  EXPECT_NEAR(p.y(), 2.0 * 0.45 / 4.0, 1e-9);
  g.ball_at(8.8, -3.0);  // beside the far goal: its near post
  EXPECT_NEAR(g.place().y(), -1.0, 1e-9);
}

TEST(VirtualPoint, AGuardIsAnchoredAtAGoalAndBounded) {
  const Theta theta = baseline_theta_without_tree_params();
  auto tree_with = [&](const std::string& attrs) {
    return "<coulomb-tree format=\"1\" name=\"t\"><strategic><strategy name=\"Attack\"/></strategic>"
           "<strategy name=\"Attack\"><local name=\"KeepGoal\" " + attrs + "/></strategy>"
           "<strategy name=\"Defend\"><local name=\"Wait\"/></strategy><strategy name=\"CounterAttack\"><local name=\"Wait\"/></strategy>"
           "<strategy name=\"OwnSetPiece\"><local name=\"Wait\"/></strategy><strategy name=\"TheirSetPiece\"><local name=\"Wait\"/></strategy>"
           "<strategy name=\"Stopped\"><local name=\"Wait\"/></strategy>"
           "<local name=\"KeepGoal\"><atomic name=\"Move\"/></local><local name=\"Wait\"><atomic name=\"Stop\"/></local></coulomb-tree>";
  };
  const auto tree = parse_tree(tree_with(R"(anchor="own_goal" toward="ball.ahead" offset="0.45" guard="1")"), "t.xml", theta);
  bool found = false;
  for (const TreeNode& n : tree->nodes())
    if (n.virtual_point.active) {
      EXPECT_DOUBLE_EQ(n.virtual_point.guard, 1.0);
      found = true;
    }
  EXPECT_TRUE(found);
  auto error_of = [&](const std::string& text) -> std::string {
    try {
      parse_tree(text, "t.xml", theta);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_THAT(error_of(tree_with(R"(anchor="ball" toward="own_goal" offset="0.45" guard="1")")), HasSubstr("anchored at own_goal or opp_goal"));
  EXPECT_THAT(error_of(tree_with(R"(anchor="own_goal" toward="ball" offset="0.45" guard="5")")), HasSubstr("guard must be within"));
  EXPECT_THAT(error_of(tree_with(R"(anchor="own_goal" toward="ball" offset="4" guard="1")")), HasSubstr("offset"));
  EXPECT_THAT(error_of(tree_with(R"(anchor="own_goal" toward="ball" offset="0.4" lateral="1" guard="1")")), HasSubstr("neither lateral"));
  EXPECT_THAT(error_of(tree_with(R"(anchor="own_goal" toward="ball.path" offset="0.4" guard="1")")), HasSubstr("neither lateral"));
}

TEST(VirtualPoint, AheadTakesTheObjectWherePredictExpectsIt) {
  ArplWorld w;
  test::place(w, ObjectKind::OwnGoal, 0, 1.0, 180.0);
  ArplObject& ball = w.objects[slot_of(ObjectKind::Ball, 0)];
  ball = test::seen(5.0, 0.0);
  ball.ahead_distance = 5.0;
  ball.ahead_angle = 90.0;  // the shot is going to my left
  const Theta theta = baseline_theta_without_tree_params();
  const auto tree = parse_tree(
      "<coulomb-tree format=\"1\" name=\"t\"><strategic><strategy name=\"Attack\"/></strategic>"
      "<strategy name=\"Attack\"><local name=\"KeepGoal\" anchor=\"own_goal\" toward=\"ball.ahead\" offset=\"1\"/></strategy>"
      "<strategy name=\"Defend\"><local name=\"Wait\"/></strategy><strategy name=\"CounterAttack\"><local name=\"Wait\"/></strategy>"
      "<strategy name=\"OwnSetPiece\"><local name=\"Wait\"/></strategy><strategy name=\"TheirSetPiece\"><local name=\"Wait\"/></strategy>"
      "<strategy name=\"Stopped\"><local name=\"Wait\"/></strategy>"
      "<local name=\"KeepGoal\"><atomic name=\"Move\"/></local><local name=\"Wait\"><atomic name=\"Stop\"/></local></coulomb-tree>",
      "t.xml", theta);
  TreeDecision d;
  tree->decide(w, d);
  ASSERT_TRUE(d.virtual_point.has_value());
  const Vec2 p = polar_to_vec(d.virtual_point->distance, d.virtual_point->angle);
  // From the goal (-1, 0) toward (0, 5): one metre on.
  EXPECT_NEAR(p.x(), -1.0 + 1.0 / std::sqrt(26.0), 1e-9);
  EXPECT_NEAR(p.y(), 5.0 / std::sqrt(26.0), 1e-9);
}

}  // namespace
}  // namespace coulomb
