#include "coulomb/learning/tabular_learning.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coulomb/core/errors.h"
#include "coulomb/learning/mdp_solvers.h"
#include "coulomb/learning/online_learner.h"

namespace coulomb {

TabularLearning::TabularLearning(TabularSpace space, bool q_learning, double gamma, double alpha, double min_visits)
    : space_(std::move(space)),
      q_learning_(q_learning),
      gamma_(gamma),
      alpha_(alpha),
      min_visits_(min_visits),
      counts_(static_cast<std::size_t>(states() * actions() * (states() + 1)), 0.0),
      reward_sums_(static_cast<std::size_t>(states() * actions()), 0.0),
      q_(static_cast<std::size_t>(states() * actions()), 0.0),
      policy_(static_cast<std::size_t>(states()), -1),
      value_(static_cast<std::size_t>(states()), 0.0) {}

std::vector<int> TabularLearning::options(int state) const {
  std::vector<int> out;
  for (int a = 0; a < actions(); ++a)
    if (space_.available(state, a)) out.push_back(a);
  return out;
}

double TabularLearning::visits(int s, int a) const {
  double n = 0.0;
  const std::size_t row = sa(s, a) * static_cast<std::size_t>(states() + 1);
  for (int t = 0; t <= states(); ++t) n += counts_[row + static_cast<std::size_t>(t)];
  return n;
}

double TabularLearning::learn(int s, int a, double reward, int next) {
  counts_[sa(s, a) * static_cast<std::size_t>(states() + 1) + static_cast<std::size_t>(next)] += 1.0;
  reward_sums_[sa(s, a)] += reward;
  if (!q_learning_) return 0.0;
  double future = 0.0;
  if (next != end()) {
    future = -std::numeric_limits<double>::infinity();
    for (int b : options(next)) future = std::max(future, q_[sa(next, b)]);
  }
  const double td = reward + gamma_ * future - q_[sa(s, a)];
  ++updates_;
  if (!std::isfinite(td))
    throw LearningDiverged("update " + std::to_string(updates_) + ": Q's TD error is not finite in state " +
                           space_.state_names[static_cast<std::size_t>(s)]);
  q_[sa(s, a)] += alpha_ * td;
  return std::abs(td);
}

int TabularLearning::choose(int s, int fallback, double epsilon, std::mt19937_64& rng) const {
  const std::vector<int> candidates = options(s);
  if (candidates.empty()) return -1;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng) < epsilon) {
    std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
    return candidates[pick(rng)];
  }
  const int g = greedy(s);
  if (g >= 0) return g;
  return std::find(candidates.begin(), candidates.end(), fallback) != candidates.end() ? fallback : -1;
}

int TabularLearning::greedy(int s) const {
  if (!q_learning_) return policy_[static_cast<std::size_t>(s)];
  int best = -1;
  for (int a : options(s))
    if (visits(s, a) >= min_visits_ && (best < 0 || q_[sa(s, a)] > q_[sa(s, best)])) best = a;
  return best;
}

std::vector<int> TabularLearning::policy() const {
  std::vector<int> out(static_cast<std::size_t>(states()), -1);
  for (int s = 0; s < states(); ++s) out[static_cast<std::size_t>(s)] = greedy(s);
  return out;
}

double TabularLearning::worth(int s, int a) const {
  return q_learning_ ? q_[sa(s, a)] : value_[static_cast<std::size_t>(s)];
}

int TabularLearning::visited_pairs() const {
  int n = 0;
  for (int s = 0; s < states(); ++s)
    for (int a = 0; a < actions(); ++a) n += visits(s, a) > 0.0 ? 1 : 0;
  return n;
}

FiniteMdp TabularLearning::model(const std::string& name) const {
  FiniteMdp m;
  m.name = name;
  m.gamma = gamma_;
  m.states = space_.state_names;
  m.states.push_back("MatchEnd");
  m.actions = space_.action_names;
  const auto n_states = static_cast<std::size_t>(states());
  m.outcomes.assign(n_states + 1, std::vector<std::vector<MdpTransition>>(static_cast<std::size_t>(actions())));
  m.terminal.assign(n_states + 1, true);
  for (int s = 0; s < states(); ++s)
    for (int a = 0; a < actions(); ++a) {
      const double n = visits(s, a);
      if (n < min_visits_) continue;
      m.terminal[static_cast<std::size_t>(s)] = false;
      const double r = reward_sums_[sa(s, a)] / n;
      for (int t = 0; t <= states(); ++t) {
        const double c = counts_[sa(s, a) * (n_states + 1) + static_cast<std::size_t>(t)];
        if (c > 0.0) m.outcomes[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].push_back({t, c / n, r});
      }
    }
  return m;
}

void TabularLearning::solve() {
  if (q_learning_) return;
  const FiniteMdp m = model("tabular");
  if (std::all_of(m.terminal.begin(), m.terminal.end(), [](bool t) { return t; })) return;
  ValueIterationOptions o;
  o.gamma = gamma_;
  o.tolerance = 1e-9;
  const MdpSolution solution = value_iteration(m, o);
  for (int s = 0; s < states(); ++s) {
    policy_[static_cast<std::size_t>(s)] = solution.policy[static_cast<std::size_t>(s)];
    value_[static_cast<std::size_t>(s)] = solution.value[static_cast<std::size_t>(s)];
  }
}

std::vector<double> TabularLearning::metrics_row(double seconds, const TabularStats& stats) const {
  const std::vector<int> p = policy();
  // A state with one action (a stoppage's Restart, ψ's context) is no decision.
  long decided = 0;
  for (int s = 0; s < states(); ++s) decided += p[static_cast<std::size_t>(s)] >= 0 && options(s).size() > 1 ? 1 : 0;
  const double mean_reward = stats.decisions > 0 ? stats.reward / stats.decisions : 0.0;
  const double fourth = q_learning_ ? (stats.td_updates > 0 ? stats.abs_td / stats.td_updates : 0.0) : visited_pairs();
  return {seconds, static_cast<double>(stats.decisions), mean_reward, fourth, static_cast<double>(decided)};
}

void TabularLearning::save(LearnerState& out) const {
  out.put("counts", counts_);
  out.put("reward_sums", reward_sums_);
  out.put("q", q_);
  out.put("policy", std::vector<double>(policy_.begin(), policy_.end()));
  out.put("value", value_);
}

void TabularLearning::load(const LearnerState& in, const std::string& source) {
  std::vector<double> counts = in.get("counts", static_cast<long>(counts_.size()));
  for (double c : counts)
    if (c < 0.0) throw ConfigError(source, 0, "learner state 'counts' has a negative count");
  const std::vector<double> policy = in.get("policy", states());
  std::vector<int> checked(policy.size(), -1);
  for (int s = 0; s < states(); ++s) {
    const double a = policy[static_cast<std::size_t>(s)];
    if (a != std::floor(a) || a < -1.0 || a >= actions() || (a >= 0.0 && !space_.available(s, static_cast<int>(a))))
      throw ConfigError(source, 0, "learner state 'policy' names an impossible action for " + space_.state_names[static_cast<std::size_t>(s)]);
    checked[static_cast<std::size_t>(s)] = static_cast<int>(a);
  }
  counts_ = std::move(counts);
  reward_sums_ = in.get("reward_sums", static_cast<long>(reward_sums_.size()));
  q_ = in.get("q", static_cast<long>(q_.size()));
  policy_ = std::move(checked);
  value_ = in.get("value", states());
}

}  // namespace coulomb
