#pragma once
// The ψ MDP learner (issue 12: ψ learned by value iteration or Q-learning). Its states are the
// 54 ψ states of psi_choice.h, where a field player with the ball chooses between F_kick and
// F_move, and 12 context states (owner Me-without-a-choice | Teammate | Opponent | Loose, by
// zone Attack | Defence | Midfield, as the soccer MDP tests them) for the play in between.
// Its actions: Move or Kick in a ψ state, Play (no choice) in a context state.
//   - The learner acts through its robots' θ: each robot's psi_choice entry for a state is
//     drawn ε-greedily (the policy's action, else the starting team's choice, usually ψ's
//     tests) and redrawn only when a step of that robot leaves the state, so ψ applies a
//     step's action from the step's first cycle;
//   - a robot's step ends at another choice point, `period` seconds after it began, at a
//     stoppage (in the stoppage's state: the restart and who takes it, tabular_online_learner.h;
//     a goal's reward stays with the step that scored it) or at the match end, the one
//     terminal; a kick's outcome within the period falls inside its step;
//   - a step where ψ's tests decided counts as Kick if the robot kicked in it, else Move;
//   - the reward is the team's primary reinforcement over the step.
// The policy becomes θ's psi_choice entries (the exported params.xml) in every ψ state it
// decides; the others keep the starting team's. Also writes policy.csv and, for value
// iteration, psi-mdp.xml (the estimated model, for `coulomb mdp solve`).
#include <memory>

#include "coulomb/learning/online_learner.h"

namespace coulomb {

std::unique_ptr<OnlineLearner> make_psi_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start);

}  // namespace coulomb
