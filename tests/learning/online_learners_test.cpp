#include "coulomb/learning/online_learner.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include <cmath>
#include <numeric>

#include "coulomb/core/errors.h"
#include "coulomb/learning/coach_teacher.h"
#include "coulomb/learning/primary_reinforcement.h"
#include "coulomb/learning/mdp.h"
#include "coulomb/learning/soccer_mdp.h"

namespace coulomb {
namespace {

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

ExperimentConfig experiment(const std::string& file) { return load_experiment(kConfigs + "experiments/" + file); }

MatchConfig match_config(std::uint64_t seed, double minutes) {
  MatchConfig c;
  c.scene = load_scene_config(kConfigs + "scenes/msl.xml");
  c.home = load_team_file(kConfigs + "teams/baseline.xml");
  c.away = c.home;
  c.seed = seed;
  c.minutes = minutes;
  return c;
}

// Plays one match with the learner on `team`; returns the metric rows.
MetricRows play(OnlineLearner& learner, std::uint64_t seed, double minutes, int team = 0) {
  Match match(match_config(seed, minutes));
  MetricRows rows;
  learner.begin_match(match, team);
  while (match.step()) learner.after_cycle(match, rows);
  learner.end_match(match, rows);
  return rows;
}

TEST(ErrorCorrection, EveryStepLowersTheCoachsErrorOnWhatItWasTaught) {
  // Whether that carries over to the next situations is a question of the game, measured by
  // coulomb train (metrics.csv), not a property of the learner.
  const ExperimentConfig e = experiment("error-correction-vs-baseline.xml");
  const TeamFile start = load_team_file(e.team);
  auto learner = make_online_learner(e, start);
  const std::size_t error = 2, after = 4;  // seconds, examples, mean_squared_error, gradient_norm, error_after_step
  double before_sum = 0.0, after_sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const MetricRows rows = play(*learner, e.training_seed + static_cast<std::uint64_t>(k), 1.0, k % 2);
    ASSERT_GT(rows.size(), 10u);  // an update each second in which the coach taught something
    for (const auto& row : rows) {
      before_sum += row[error];
      after_sum += row[after];
    }
  }
  // Adam's momentum may carry a single step past its own batch's minimum, never on average.
  EXPECT_LT(after_sum, before_sum);
  // Only selected, non-zero charges and the move risks moved, and all stayed in bounds.
  const Theta learned = learner->theta();
  for (std::size_t i = 0; i < learned.size(); ++i) {
    EXPECT_TRUE(learned.info(i).bounds.contains(learned.value(i)));
    if (learned.value(i) != start.theta.value(i)) {
      const ParamFamily f = learned.info(i).family;
      EXPECT_TRUE(f == ParamFamily::Charge || f == ParamFamily::Risk) << learned.info(i).name;
      EXPECT_NE(start.theta.value(i), 0.0) << learned.info(i).name;
    }
  }
  EXPECT_FALSE(learned == start.theta);
}

TEST(ErrorCorrection, TheTeacherSendsTheHolderToTheOpponentGoal) {
  Match match(match_config(3, 0.5));
  int checked = 0;
  while (match.step() && checked < 20) {
    const int h = match.holder();
    if (h < 0 || h % kPlayersPerTeam == 0) continue;
    const auto t = coach_target(match, h, TeacherIntent::CarryBall, 1.5);
    ASSERT_TRUE(t.has_value());
    EXPECT_DOUBLE_EQ(t->point.x(), 0.5 * match.simulation().scene().field.length);
    EXPECT_NEAR(t->vector.norm(), 1.5, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 0);
  EXPECT_FALSE(coach_target(match, 0, TeacherIntent::WinBall, 1.5).has_value());  // the goalie is not taught
  EXPECT_FALSE(coach_target(match, 1, TeacherIntent::None, 1.5).has_value());     // nor positional play
  EXPECT_EQ(intent_of_local("Intercept"), TeacherIntent::WinBall);
  EXPECT_EQ(intent_of_local("MarkOpponent"), TeacherIntent::None);
}

TEST(ActorCritic, LearnsOnlyTheTunedEntriesAndResumesExactly) {
  const ExperimentConfig e = experiment("actor-critic-vs-baseline.xml");
  const TeamFile start = load_team_file(e.team);
  auto whole = make_online_learner(e, start);
  play(*whole, 1, 0.4, 0);
  const std::string after_one = whole->save();
  const MetricRows second = play(*whole, 2, 0.4, 1);
  ASSERT_GT(second.size(), 20u);  // one update a second
  for (const auto& row : second) EXPECT_TRUE(std::isfinite(row[3]));  // td_error
  auto resumed = make_online_learner(e, start);
  resumed->load(after_one, "checkpoint");
  play(*resumed, 2, 0.4, 1);
  EXPECT_EQ(resumed->save(), whole->save());
  EXPECT_FALSE(whole->theta() == start.theta);
  EXPECT_THROW(resumed->load("mu 1 2\n", "broken.txt"), ConfigError);
  std::string poisoned = after_one;
  poisoned.replace(poisoned.find("mu ") + 3, 0, "nan ");
  EXPECT_THROW(resumed->load(poisoned, "poisoned.txt"), ConfigError);  // non-finite state is refused
}

bool is_stoppage(const std::string& state) { return state.rfind("Stoppage.", 0) == 0; }

// A stoppage does not end an episode: steps in play end in stoppage states, and those lead
// back into play (a half-time kick-off at least, in a match of a minute or more).
// `every_cycle_of_play`: the learner has a step in every cycle of play (the ψ MDP; the soccer
// MDP only in its strategies), so the half-time kick-off ends one.
void expect_stoppages_lead_back_into_play(const FiniteMdp& m, bool every_cycle_of_play) {
  int into = 0, back = 0;
  for (std::size_t s = 0; s < m.outcomes.size(); ++s)
    for (const auto& outcomes : m.outcomes[s])
      for (const MdpTransition& t : outcomes) {
        const std::string& next = m.states[static_cast<std::size_t>(t.next)];
        if (!is_stoppage(m.states[s])) into += is_stoppage(next) ? 1 : 0;
        else back += is_stoppage(next) || next == "MatchEnd" ? 0 : 1;
      }
  EXPECT_GT(into, 0);
  EXPECT_GT(back, 0);
  if (!every_cycle_of_play) return;
  bool into_kick_off = false;
  for (std::size_t s = 0; s < m.outcomes.size(); ++s)
    for (const auto& outcomes : m.outcomes[s])
      for (const MdpTransition& t : outcomes)
        into_kick_off |= !is_stoppage(m.states[s]) && m.states[static_cast<std::size_t>(t.next)].rfind("Stoppage.KickOff.", 0) == 0;
  EXPECT_TRUE(into_kick_off);
}

TEST(SoccerMdpLearner, ActsThroughTheTreeAndWritesItsPolicyAsATree) {
  ExperimentConfig e = experiment("soccer-mdp-vs-baseline.xml");
  const TeamFile start = load_team_file(e.team);
  for (const char* method : {"value-iteration", "q-learning"}) {
    e.method = method;
    e.options["min_visits"] = 1;  // two minutes of play: act on every tried action
    auto learner = make_online_learner(e, start);
    const MetricRows rows = play(*learner, 4, 2.0);
    ASSERT_FALSE(rows.empty());
    EXPECT_GT(std::accumulate(rows.begin(), rows.end(), 0.0, [](double s, const auto& r) { return s + r[1]; }), 10.0);  // decisions
    EXPECT_GT(rows.back()[4], 0.0) << method;  // states with a policy
    const std::string dir = testing::TempDir();
    const std::string tree = learner->export_files(dir);
    EXPECT_NO_THROW(load_tree(tree, start.theta));
    {
      // XML 1.0: no raw '<' inside an attribute, so other programs read the tree too.
      std::ifstream in(tree);
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(text.find("<="), std::string::npos);
      EXPECT_EQ(text.find(" < "), std::string::npos);
      EXPECT_NE(text.find("&lt;"), std::string::npos);
    }
    if (e.method == "value-iteration") expect_stoppages_lead_back_into_play(load_mdp(dir + "/soccer-mdp.xml"), false);
    EXPECT_TRUE(learner->theta() == start.theta);  // the MDP learns decisions, not charges
    // Resumed from the checkpoint after one match, a second match ends in the same state.
    const std::string after_one = learner->save();
    play(*learner, 5, 0.3, 1);
    auto resumed = make_online_learner(e, start);
    resumed->load(after_one, "checkpoint");
    play(*resumed, 5, 0.3, 1);
    EXPECT_EQ(resumed->save(), learner->save()) << method;
  }
}

TEST(PsiMdpLearner, ChoosesAtPsisChoicePointsAndWritesItsPolicyIntoThetasPsiChoices) {
  ExperimentConfig e = experiment("psi-mdp-vs-baseline.xml");
  const TeamFile start = load_team_file(e.team);
  for (const char* method : {"value-iteration", "q-learning"}) {
    e.method = method;
    e.options["min_visits"] = 1;  // a minute of play: act on every tried choice
    auto learner = make_online_learner(e, start);
    Match match(match_config(6, 1.0));
    MetricRows rows;
    int learned_cycles = 0, other_team_learned_cycles = 0;
    learner->begin_match(match, 0);
    while (match.step()) {
      learner->after_cycle(match, rows);
      for (int r = 0; r < 2 * kPlayersPerTeam; ++r) {
        const PsiResult& psi = match.agent(r).trace().psi;
        if (psi.choice_state >= 0 && psi.choice != PsiChoice::Rule) ++(r < kPlayersPerTeam ? learned_cycles : other_team_learned_cycles);
      }
    }
    learner->end_match(match, rows);
    EXPECT_GT(learned_cycles, 30) << method;  // its robots' choices were the learner's
    EXPECT_EQ(other_team_learned_cycles, 0) << method;
    EXPECT_GT(std::accumulate(rows.begin(), rows.end(), 0.0, [](double s, const auto& r) { return s + r[1]; }), 5.0);  // ψ decisions
    // What it learned is ψ's choices and nothing else.
    const Theta learned = learner->theta();
    int chosen = 0;
    for (std::size_t i = 0; i < learned.size(); ++i) {
      if (learned.info(i).family == ParamFamily::PsiChoice) chosen += learned.value(i) != 0.0 ? 1 : 0;
      else EXPECT_EQ(learned.value(i), start.theta.value(i)) << learned.info(i).name;
    }
    EXPECT_GT(chosen, 0) << method;
    const std::string dir = testing::TempDir();
    EXPECT_EQ(learner->export_files(dir), "");  // the starting tree
    std::ifstream policy(dir + "/policy.csv");
    std::string line;
    std::getline(policy, line);
    int rows_read = 0;
    while (std::getline(policy, line)) {
      const std::string state = line.substr(0, line.find(','));
      EXPECT_EQ(learned.psi_choice(psi_choice_state_of(state)) == PsiChoice::Kick ? "kick" : "move",
                line.substr(state.size() + 1, 4)) << line;
      ++rows_read;
    }
    EXPECT_EQ(rows_read, chosen);
    if (e.method == "value-iteration") expect_stoppages_lead_back_into_play(load_mdp(dir + "/psi-mdp.xml"), true);
    const std::string after_one = learner->save();
    play(*learner, 7, 0.3, 1);
    auto resumed = make_online_learner(e, start);
    resumed->load(after_one, "checkpoint");
    play(*resumed, 7, 0.3, 1);
    EXPECT_EQ(resumed->save(), learner->save()) << method;
  }
}

TEST(SoccerMdpLearner, RefusesATeamWhoseTreeCannotCarryOutItsActions) {
  const ExperimentConfig e = experiment("soccer-mdp-vs-baseline.xml");
  EXPECT_THROW(make_online_learner(e, load_team_file(kConfigs + "teams/chaser.xml")), std::invalid_argument);
}

TEST(PrimaryReinforcement, AGoalIsWorthOneAndTheFeaturesAreInTheTeamFrame) {
  Match match(match_config(7, 1.0));
  PrimaryReinforcement home, away;
  home.begin(match, 0);
  away.begin(match, 1);
  double total_home = 0.0, total_away = 0.0;
  while (match.step()) {
    total_home += home.collect(match);
    total_away += away.collect(match);
    const TeamFeatures a = team_features(match, 0), b = team_features(match, 1);
    ASSERT_DOUBLE_EQ(a[0], -b[0]);           // the ball's x mirrors between the teams' frames
    ASSERT_DOUBLE_EQ(a[4] + a[5] + a[6], 1.0);  // possession one-hot
  }
  const auto goals = match.result();
  const int difference = goals.teams[0].goals - goals.teams[1].goals;
  // Possession and progress terms are small next to goals: the sums follow the goal difference.
  EXPECT_NEAR(total_home - total_away, 2.0 * difference, 1.5);
}

}  // namespace
}  // namespace coulomb
