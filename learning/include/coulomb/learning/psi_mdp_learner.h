#pragma once
// The ψ MDP learner (issue 12: ψ learned by value iteration or Q-learning). Its states are the
// 54 ψ states of psi_choice.h, where a field player with the ball chooses between F_kick and
// F_move, and 12 context states (owner Me-without-a-choice | Teammate | Opponent | Loose, by
// zone Attack | Defence | Midfield, as the soccer MDP tests them) for the play in between.
// Its actions: Move or Kick in a ψ state, Play (no choice) in a context state.
//   - Every `period` seconds each field player's step ends and the next begins: in a ψ state
//     the learner forces its choice (ε-greedy; where the policy knows nothing yet, the choice
//     ψ's own tests make), held to the period's end, so a kick's goal falls inside its step;
//   - a robot in a context state that reaches a choice point ends its step at once, so the
//     choice is the learner's from the first cycle;
//   - the reward is the team's primary reinforcement over the step; a match end is terminal.
// The policy becomes θ's psi_choice entries (the exported params.xml): Move or Kick in every
// ψ state the policy decides, Rule in the others. Also writes policy.csv and, for value
// iteration, psi-mdp.xml (the estimated model, for `coulomb mdp solve`).
#include <memory>

#include "coulomb/learning/online_learner.h"

namespace coulomb {

std::unique_ptr<OnlineLearner> make_psi_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start);

}  // namespace coulomb
