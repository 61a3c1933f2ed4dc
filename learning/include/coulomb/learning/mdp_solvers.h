#pragma once
// Solving finite MDPs: value iteration on the Bellman optimality equation (eq. 4.1) with
// pi(s) = argmax_a Q*(s, a) (eq. 4.2), evaluation of a given policy, and tabular Q-learning
// that samples from the same MDP.
#include <cstdint>
#include <vector>

#include "coulomb/learning/mdp.h"

namespace coulomb {

struct MdpSolution {
  std::vector<double> value;               // V(s); 0 for terminal states
  std::vector<std::vector<double>> q;      // Q(s, a); -inf where a is unavailable
  std::vector<int> policy;                 // greedy action per state, -1 for terminal states
  int iterations{0};                       // sweeps (or episodes, for Q-learning)
  double residual{0.0};                    // last sweep's largest change
  bool converged{false};
};

struct ValueIterationOptions {
  double gamma{0.9};
  double tolerance{1e-10};  // stop when a sweep changes no Q by more than this
  int max_iterations{100000};
};
MdpSolution value_iteration(const FiniteMdp& mdp, const ValueIterationOptions& options);

// V^pi and Q^pi by iterative evaluation to the tolerance.
MdpSolution evaluate_policy(const FiniteMdp& mdp, const StochasticPolicy& policy, const ValueIterationOptions& options);

struct QLearningOptions {
  double gamma{0.9};
  int episodes{5000};
  int max_steps{200};          // per episode
  double alpha{0.5};           // learning rate at the start ...
  double alpha_decay{0.005};   // ... alpha_e = alpha / (1 + decay * e)
  double epsilon{0.2};         // exploration of the epsilon-greedy behaviour policy
  std::uint64_t seed{1};
  int start_state{-1};         // -1: a uniformly drawn non-terminal state each episode
};
MdpSolution q_learning(const FiniteMdp& mdp, const QLearningOptions& options);

}  // namespace coulomb
