#pragma once
// The tabular learning both MDP learners share (soccer_mdp_learner.h acts with Local
// decisions, psi_mdp_learner.h with ψ's choices): per (state, action) the transitions counted
// in play and their rewards, for value iteration on the estimated model (eq. 4.1, 4.2), or a Q
// table updated online. A step into `end()` (the match end) is a step into a terminal state.
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "coulomb/learning/learner_state.h"
#include "coulomb/learning/mdp.h"

namespace coulomb {

struct TabularSpace {
  std::vector<std::string> state_names;
  std::vector<std::string> action_names;
  std::function<bool(int state, int action)> available;
};

// What a learner counts between two rows of metrics.csv.
struct TabularStats {
  int decisions{0};
  double reward{0.0};
  double abs_td{0.0};
  int td_updates{0};
};

class TabularLearning {
 public:
  TabularLearning(TabularSpace space, bool q_learning, double gamma, double alpha, double min_visits);

  int states() const { return static_cast<int>(space_.state_names.size()); }
  int actions() const { return static_cast<int>(space_.action_names.size()); }
  int end() const { return states(); }
  bool q_learning() const { return q_learning_; }
  const TabularSpace& space() const { return space_; }
  std::vector<int> options(int state) const;

  // Counts one step; Q-learning updates Q too. Throws LearningDiverged on a non-finite TD error.
  // Returns |TD error| (0 for value iteration).
  double learn(int state, int action, double reward, int next);
  // Value iteration: solves the model counted so far (a no-op for Q-learning).
  void solve();
  // ε-greedy: a random available action, else the policy's, else `fallback` (-1: none).
  int choose(int state, int fallback, double epsilon, std::mt19937_64& rng) const;
  // The policy's action: value iteration's π, or argmax Q over the actions tried at least
  // min_visits times; -1 where there is none.
  int greedy(int state) const;
  std::vector<int> policy() const;
  double visits(int state, int action) const;
  // What policy.csv shows beside an action: Q(s, a), or V(s) for value iteration.
  double worth(int state, int action) const;
  int visited_pairs() const;
  // The model from the counts: visited pairs only; a state never left is terminal (value 0),
  // which is what the data can say about it. The match end is the last state, "MatchEnd".
  FiniteMdp model(const std::string& name) const;

  // A metrics.csv row: seconds, decisions, mean reward per decision, mean |TD error| (Q) or
  // the visited pairs (value iteration), the states the policy decides.
  std::vector<double> metrics_row(double seconds, const TabularStats& stats) const;

  void save(LearnerState& out) const;
  // Throws ConfigError (naming `source`) for a state that does not fit this space.
  void load(const LearnerState& in, const std::string& source);

 private:
  std::size_t sa(int s, int a) const { return static_cast<std::size_t>(s * actions() + a); }

  TabularSpace space_;
  bool q_learning_;
  double gamma_, alpha_, min_visits_;
  long updates_{0};  // Q updates since the learner was made, for the divergence message
  std::vector<double> counts_;       // [s][a][s'], s' = end() for the match end
  std::vector<double> reward_sums_;  // [s][a]
  std::vector<double> q_;            // [s][a]
  std::vector<int> policy_;
  std::vector<double> value_;
};

}  // namespace coulomb
