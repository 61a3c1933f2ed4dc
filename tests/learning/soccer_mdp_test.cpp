#include "coulomb/learning/soccer_mdp.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <unistd.h>

#include "coulomb/params/team_file.h"
#include "coulomb/world/arpl.h"

namespace coulomb {
namespace {

const std::string kBaseline = std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml";

ArplWorld world_with(BallOwner owner, double ball_distance, double ball_angle, double opp_goal, double own_goal) {
  const ArplScale scale(0.26, 18.0);
  ArplWorld w;
  w.game.play = PlayState::Running;
  w.owner = owner;
  auto put = [&](ObjectKind k, double d, double a) {
    if (d <= 0.0) return;  // unseen
    ArplObject& o = w.objects[slot_of(k, 0)];
    o.distance = d, o.angle = a, o.fuzzy = scale.to_fuzzy(d), o.source = ObjectSource::Vision, o.visible = true;
  };
  put(ObjectKind::Ball, ball_distance, ball_angle);
  put(ObjectKind::OppGoal, opp_goal, 0.0);
  put(ObjectKind::OwnGoal, own_goal, 180.0);
  return w;
}

TEST(SoccerMdp, StatesAreTheFuzzyBallClassSectorOwnerAndZone) {
  const TeamFile team = load_team_file(kBaseline);
  const SoccerAbstraction a(team.theta);
  EXPECT_EQ(SoccerAbstraction::state_name(a.state(world_with(BallOwner::Me, 0.3, 5.0, 4.0, 14.0))), "Me/Attack/At/Ahead");
  EXPECT_EQ(SoccerAbstraction::state_name(a.state(world_with(BallOwner::Opponent, 1.5, -60.0, 12.0, 5.0))),
            "Opponent/Defence/Near/Side");
  EXPECT_EQ(SoccerAbstraction::state_name(a.state(world_with(BallOwner::Free, 4.0, 150.0, 9.0, 9.0))), "Loose/Midfield/Mid/Behind");
  // An unseen ball is Far and Behind, as the tree's comparisons of unknown objects say.
  EXPECT_EQ(SoccerAbstraction::state_name(a.state(world_with(BallOwner::Invisible, 0.0, 0.0, 9.0, 9.0))),
            "Loose/Midfield/Far/Behind");
  for (int s = 0; s < kSoccerStates; ++s) {
    const SoccerComponents c = SoccerAbstraction::components(s);
    EXPECT_EQ(((c.owner * kSoccerZones + c.zone) * kSoccerBalls + c.ball) * kSoccerSectors + c.sector, s);
  }
}

TEST(SoccerMdp, WithTheBallOnlyBallActionsAreAvailable) {
  const SoccerAbstraction a(load_team_file(kBaseline).theta);
  const int mine = a.state(world_with(BallOwner::Me, 0.3, 5.0, 4.0, 14.0));
  const int loose = a.state(world_with(BallOwner::Free, 4.0, 5.0, 4.0, 14.0));
  for (int action = 0; action < static_cast<int>(a.action_names().size()); ++action) {
    const std::string& n = a.action_names()[static_cast<std::size_t>(action)];
    const bool ball_action = n == "Shoot" || n == "Pass" || n == "Dribble" || n == "GotoGoal";
    EXPECT_EQ(a.available(mine, action), ball_action) << n;
    EXPECT_EQ(a.available(loose, action), !ball_action) << n;
  }
}

TEST(SoccerMdp, TheWrittenSubtreeDecidesExactlyAsThePolicy) {
  const TeamFile team = load_team_file(kBaseline);
  const SoccerAbstraction a(team.theta);
  std::mt19937_64 rng(3);
  std::vector<int> policy(kSoccerStates, -1);
  for (int s = 0; s < kSoccerStates; ++s) {
    if (s % 5 == 0) continue;  // some states left to the tree
    std::vector<int> options;
    for (int act = 0; act < static_cast<int>(a.action_names().size()); ++act)
      if (a.available(s, act)) options.push_back(act);
    policy[static_cast<std::size_t>(s)] = options[rng() % options.size()];
  }
  const std::string out = (std::filesystem::temp_directory_path() / ("policy-" + std::to_string(::getpid()) + ".xml")).string();
  write_policy_tree(team.tree_path, out, a, policy, "test policy", team.theta);
  const auto learned = load_tree(out, team.theta);
  const auto original = load_tree(team.tree_path, team.theta);
  std::filesystem::remove(out);
  const BallOwner owners[] = {BallOwner::Me, BallOwner::Teammate, BallOwner::Opponent, BallOwner::Free, BallOwner::Invisible};
  std::uniform_real_distribution<double> distance(0.0, 20.0), angle(-180.0, 180.0);
  int decided = 0;
  for (int i = 0; i < 3000; ++i) {
    ArplWorld w = world_with(owners[rng() % 5], distance(rng), angle(rng), distance(rng), distance(rng));
    w.coach_strategy = static_cast<std::uint8_t>(team.theta.strategy_index(i % 2 ? "Attack" : "CounterAttack"));
    TreeDecision by_tree, by_original;
    learned->decide(w, by_tree);
    original->decide(w, by_original);
    const int s = a.state(w);
    if (policy[static_cast<std::size_t>(s)] >= 0) {
      EXPECT_EQ(by_tree.local, a.action_local(policy[static_cast<std::size_t>(s)])) << SoccerAbstraction::state_name(s);
      ++decided;
    } else {
      EXPECT_EQ(by_tree.local, by_original.local) << SoccerAbstraction::state_name(s);
    }
    w.role = Role::Goalie;  // the goalie keeps the tree's own decision
    learned->decide(w, by_tree);
    original->decide(w, by_original);
    EXPECT_EQ(by_tree.local, by_original.local);
  }
  EXPECT_GT(decided, 1000);
}

TEST(SoccerMdp, TheEstimatedModelIsWrittenInTheMdpFileFormat) {
  FiniteMdp m;
  m.name = "tiny";
  m.gamma = 0.9;
  m.states = {"a", "b"};
  m.terminal = {false, true};
  m.actions = {"go"};
  m.outcomes = {{{{1, 0.25, 1.0}, {0, 0.75, 0.0}}}, {{}}};
  const FiniteMdp back = parse_mdp(mdp_to_xml(m), "tiny.xml");
  ASSERT_EQ(back.state_count(), 2);
  EXPECT_TRUE(back.terminal[1]);
  EXPECT_DOUBLE_EQ(back.outcomes[0][0][0].probability, 0.25);
  EXPECT_DOUBLE_EQ(back.expected_reward(0, 0), 0.25);
}

}  // namespace
}  // namespace coulomb
