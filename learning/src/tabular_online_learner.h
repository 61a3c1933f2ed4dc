#pragma once
// What the two tabular learners (soccer_mdp_learner.h, psi_mdp_learner.h) share around their
// table: the ε-greedy generator, each field player's pending step and the team's reward over
// it, the period clock, a metrics row every 20 periods and one per match, the checkpoint text,
// and the stoppage states: a stoppage does not end the episode, it is a state the chain passes
// through, one per restart and the side that takes it, so a foul, a ball sent out or a goal
// conceded is worth what the restart after it is worth. The match end is the one terminal.
// A subclass says what a state in play is and what acting on an action means.
#include <array>
#include <random>

#include "coulomb/learning/online_learner.h"
#include "coulomb/learning/primary_reinforcement.h"
#include "coulomb/learning/tabular_learning.h"

namespace coulomb {

class TabularOnlineLearner : public OnlineLearner {
 public:
  // `in_play` is the subclass's states and actions; the stoppage states and their one action,
  // Restart, are appended to it.
  TabularOnlineLearner(const ExperimentConfig& e, TabularSpace in_play);

  std::vector<std::string> metric_names() const override;
  std::size_t signal_metric() const override { return 2; }  // the mean reward per decision
  std::string save() const override;
  void load(const std::string& text, const std::string& source) override;

 protected:
  struct Pending {
    int state{-1};
    int action{-1};
    double reward{0.0};
    bool resumed{false};  // a stoppage's step after play resumed, waiting for a state the learner acts in
  };

  // Resets the steps, the period clock and the reward for a match in which the learner is `team`.
  void begin(Match& match, int team);
  // Adds this cycle's team reward to every pending step.
  void collect(Match& match);
  // True once a period has passed since the last time it was true (then the clock restarts).
  bool period_over(const Match& match);
  // After the period's decisions: a metrics row every 20 periods.
  void count_period(const Match& match, MetricRows& rows);
  // The pending steps end in the terminal match end; value iteration solves; a last row.
  void finish(const Match& match, MetricRows& rows);
  // Ends step `p` in `next`; a counted step is a decision of the metrics rows (a stoppage's
  // step never is).
  void learn(const Pending& p, int next, bool counted);
  // At a stoppage: ends the pending step in the stoppage's state and begins the stoppage's
  // step, which ends in the first state of play the learner acts in (or the next stoppage).
  // A no-op while the same stoppage lasts.
  void stop(Pending& p, const Match& match, bool counted);
  bool is_stoppage(int state) const { return state >= first_stoppage_ && state < table_.end(); }

  int robot(int player) const { return team_ * kPlayersPerTeam + player; }
  double period() const { return period_; }  // the experiment's `period` option, seconds

  TabularLearning table_;
  double epsilon_;
  std::mt19937_64 rng_;
  std::array<Pending, kPlayersPerTeam> pending_{};
  int team_{0};

 private:
  int stoppage_state(const Match& match) const;

  int first_stoppage_;
  int restart_;  // the stoppage states' one action
  double period_;
  PrimaryReinforcement reinforcement_;
  TabularStats stats_;
  double period_started_{0.0};
  long periods_{0};
};

}  // namespace coulomb
