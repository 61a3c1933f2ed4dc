#pragma once
// Finite Markov decision processes (thesis ch. 4): the 4-tuple (S, A, P(.|s,a), R(.|s,a)),
// read from a documented XML format (configs/README.md, "MDP file").
#include <string>
#include <vector>

namespace coulomb {

constexpr int kMdpFormatVersion = 1;

struct MdpTransition {
  int next{0};
  double probability{0.0};
  double reward{0.0};
};

struct FiniteMdp {
  std::string name;
  std::vector<std::string> states;
  std::vector<std::string> actions;
  std::vector<bool> terminal;
  // outcomes[s][a]: empty when action a is not available in state s.
  std::vector<std::vector<std::vector<MdpTransition>>> outcomes;
  double gamma{0.9};  // the file's discount, unless a command overrides it

  int state_count() const { return static_cast<int>(states.size()); }
  int action_count() const { return static_cast<int>(actions.size()); }
  bool available(int s, int a) const { return !outcomes[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].empty(); }
  // R(s, a): the expected immediate reward.
  double expected_reward(int s, int a) const;
  int state_index(const std::string& name) const;   // -1 when unknown
  int action_index(const std::string& name) const;  // -1 when unknown
};

// Throws ConfigError (file:line): unknown names, probabilities outside [0, 1] or not summing
// to 1 for a (state, action), transitions out of a terminal state, a non-terminal state
// without actions, gamma outside (0, 1).
FiniteMdp load_mdp(const std::string& path);
FiniteMdp parse_mdp(const std::string& text, const std::string& name);

// pi(a | s): rows per state, each summing to 1 over the available actions.
using StochasticPolicy = std::vector<std::vector<double>>;

StochasticPolicy uniform_policy(const FiniteMdp& mdp);
// <coulomb-policy format="1"><choose state="s" action="a" [probability="p"]/>...</coulomb-policy>;
// a state not listed keeps the uniform choice. Throws ConfigError.
StochasticPolicy load_policy(const std::string& path, const FiniteMdp& mdp);
StochasticPolicy parse_policy(const std::string& text, const std::string& name, const FiniteMdp& mdp);

}  // namespace coulomb
