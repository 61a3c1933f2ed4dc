#pragma once
// The soccer MDP learner (soccer_mdp.h), two methods:
//   value-iteration: plays training matches with an ε-greedy behaviour around the current
//     policy (the tree's own choice where the model knows nothing yet), counts the
//     transitions between abstract states every `period` seconds and the primary
//     reinforcement of each period (primary_reinforcement.h), estimates P and R, and after
//     each match solves the model by value iteration (eq. 4.1, π by eq. 4.2).
//   q-learning: tabular Q-learning online, ε-greedy, updated every period.
// Each field player is a learner's robot; the reward is the team's. A match end is terminal.
// Exports policy-tree.xml (the tree with the policy as an XML subtree), policy.csv and, for
// value iteration, soccer-mdp.xml (the estimated model, for `coulomb mdp solve`).
#include <memory>

#include "coulomb/learning/online_learner.h"

namespace coulomb {

std::unique_ptr<OnlineLearner> make_soccer_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start);

}  // namespace coulomb
