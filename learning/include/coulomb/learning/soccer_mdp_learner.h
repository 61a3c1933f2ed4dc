#pragma once
// The soccer MDP learner (soccer_mdp.h), two methods:
//   value-iteration: plays training matches with an ε-greedy behaviour around the current
//     policy (the tree's own choice where the model knows nothing yet), counts the
//     transitions between abstract states every `period` seconds and the primary
//     reinforcement of each period (primary_reinforcement.h), estimates P and R from the
//     (state, action) pairs tried at least `min_visits` times, and after each match solves
//     that model by value iteration (eq. 4.1, π by eq. 4.2). A transition into a state the
//     model cannot act in is a transition into a terminal state of value 0.
//   q-learning: tabular Q-learning online, ε-greedy, updated every period; its policy takes
//     the greedy action among those tried at least `min_visits` times.
// Each field player is a learner's robot; the reward is the team's. A stoppage ends a step in
// the stoppage's state (the restart and who takes it, tabular_online_learner.h), which play
// resuming leaves; the match end is the one terminal.
// Exports policy-tree.xml (the tree with the policy as an XML subtree), policy.csv and, for
// value iteration, soccer-mdp.xml (the estimated model, for `coulomb mdp solve`).
#include <memory>

#include "coulomb/learning/online_learner.h"

namespace coulomb {

std::unique_ptr<OnlineLearner> make_soccer_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start);

}  // namespace coulomb
