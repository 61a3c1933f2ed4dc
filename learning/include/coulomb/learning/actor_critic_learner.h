#pragma once
// Critic-based delayed reinforcement learning (thesis §4.2, fig. 4.2), as the adaptive-critic
// actor of Barto, Sutton and Anderson applied to θ. Every `period` seconds of a training match:
//   - the environment's primary reinforcement r (primary_reinforcement.h) of the period and the
//     team's new state s' reach the critic, which returns the heuristic reinforcement
//     δ = r + γ V(s') − V(s) and learns by TD(λ);
//   - the actor, whose θ is a mean μ plus Gaussian exploration σ·ε drawn for each period,
//     moves μ by α δ e with the eligibility trace e ← γλ e + ε / σ (the gradient of the log
//     density of the explored θ), so credit for a delayed goal reaches earlier periods;
//   - a new ε is drawn and the team plays θ = μ + σ ε until the next period.
// μ and σ are in the search space's scaled coordinates. The match end is terminal.
#include <memory>

#include "coulomb/learning/online_learner.h"

namespace coulomb {

std::unique_ptr<OnlineLearner> make_actor_critic_learner(const ExperimentConfig& experiment, const TeamFile& start);

}  // namespace coulomb
