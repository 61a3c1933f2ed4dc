#include "coulomb/learning/mdp_solvers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace coulomb {
namespace {

constexpr double kUnavailable = -std::numeric_limits<double>::infinity();

MdpSolution empty_solution(const FiniteMdp& m) {
  MdpSolution s;
  s.value.assign(m.states.size(), 0.0);
  s.q.assign(m.states.size(), std::vector<double>(m.actions.size(), kUnavailable));
  s.policy.assign(m.states.size(), -1);
  for (int st = 0; st < m.state_count(); ++st)
    for (int a = 0; a < m.action_count(); ++a)
      if (m.available(st, a)) s.q[static_cast<std::size_t>(st)][static_cast<std::size_t>(a)] = 0.0;
  return s;
}

// V(s) = max_a Q(s, a) and pi(s) = argmax_a Q(s, a) (eq. 4.2); ties go to the first action.
void greedy(const FiniteMdp& m, MdpSolution& s) {
  for (int st = 0; st < m.state_count(); ++st) {
    if (m.terminal[static_cast<std::size_t>(st)]) {
      s.value[static_cast<std::size_t>(st)] = 0.0;
      s.policy[static_cast<std::size_t>(st)] = -1;
      continue;
    }
    const auto& row = s.q[static_cast<std::size_t>(st)];
    const auto best = std::max_element(row.begin(), row.end());
    s.value[static_cast<std::size_t>(st)] = *best;
    s.policy[static_cast<std::size_t>(st)] = static_cast<int>(best - row.begin());
  }
}

// One sweep of Q(s,a) = R(s,a) + gamma * sum_s' P(s'|s,a) V(s') over every available (s, a);
// returns the largest change. With V = max_a Q this is eq. 4.1; with V = V^pi, evaluation.
double sweep_q(const FiniteMdp& m, const std::vector<double>& v, double gamma, MdpSolution& s) {
  double change = 0.0;
  for (int st = 0; st < m.state_count(); ++st)
    for (int a = 0; a < m.action_count(); ++a) {
      if (!m.available(st, a)) continue;
      double q = 0.0;
      for (const MdpTransition& t : m.outcomes[static_cast<std::size_t>(st)][static_cast<std::size_t>(a)])
        q += t.probability * (t.reward + gamma * v[static_cast<std::size_t>(t.next)]);
      double& old = s.q[static_cast<std::size_t>(st)][static_cast<std::size_t>(a)];
      change = std::max(change, std::abs(q - old));
      old = q;
    }
  return change;
}

}  // namespace

MdpSolution value_iteration(const FiniteMdp& m, const ValueIterationOptions& o) {
  MdpSolution s = empty_solution(m);
  std::vector<double> v(m.states.size(), 0.0);
  for (s.iterations = 1; s.iterations <= o.max_iterations; ++s.iterations) {
    // Eq. 4.1: Q(s,a) = R(s,a) + gamma * sum_s' P(s'|s,a) max_a' Q(s',a').
    const double change = sweep_q(m, v, o.gamma, s);
    greedy(m, s);
    v = s.value;
    s.residual = change;
    if (change <= o.tolerance) {
      s.converged = true;
      break;
    }
  }
  s.iterations = std::min(s.iterations, o.max_iterations);
  return s;
}

MdpSolution evaluate_policy(const FiniteMdp& m, const StochasticPolicy& pi, const ValueIterationOptions& o) {
  MdpSolution s = empty_solution(m);
  for (s.iterations = 1; s.iterations <= o.max_iterations; ++s.iterations) {
    const double change = sweep_q(m, s.value, o.gamma, s);
    for (int st = 0; st < m.state_count(); ++st) {
      double v = 0.0;
      if (!m.terminal[static_cast<std::size_t>(st)])
        for (int a = 0; a < m.action_count(); ++a)
          if (m.available(st, a)) v += pi[static_cast<std::size_t>(st)][static_cast<std::size_t>(a)] * s.q[static_cast<std::size_t>(st)][static_cast<std::size_t>(a)];
      s.value[static_cast<std::size_t>(st)] = v;
    }
    s.residual = change;
    if (change <= o.tolerance) {
      s.converged = true;
      break;
    }
  }
  s.iterations = std::min(s.iterations, o.max_iterations);
  // The policy reported is the one evaluated, as its most likely action.
  for (int st = 0; st < m.state_count(); ++st) {
    if (m.terminal[static_cast<std::size_t>(st)]) continue;
    const auto& row = pi[static_cast<std::size_t>(st)];
    s.policy[static_cast<std::size_t>(st)] = static_cast<int>(std::max_element(row.begin(), row.end()) - row.begin());
  }
  return s;
}

MdpSolution q_learning(const FiniteMdp& m, const QLearningOptions& o) {
  MdpSolution s = empty_solution(m);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> starts;
  for (int st = 0; st < m.state_count(); ++st)
    if (!m.terminal[static_cast<std::size_t>(st)]) starts.push_back(st);
  std::vector<int> actions;
  for (int episode = 0; episode < o.episodes; ++episode) {
    const double alpha = o.alpha / (1.0 + o.alpha_decay * episode);
    int st = o.start_state >= 0 ? o.start_state
                                : starts[static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, starts.size() - 1)(rng))];
    for (int step = 0; step < o.max_steps && !m.terminal[static_cast<std::size_t>(st)]; ++step) {
      auto& row = s.q[static_cast<std::size_t>(st)];
      actions.clear();
      for (int a = 0; a < m.action_count(); ++a)
        if (m.available(st, a)) actions.push_back(a);
      int a = static_cast<int>(std::max_element(row.begin(), row.end()) - row.begin());
      if (unit(rng) < o.epsilon)
        a = actions[static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, actions.size() - 1)(rng))];
      // Sample s' ~ P(.|s, a).
      const auto& outcomes = m.outcomes[static_cast<std::size_t>(st)][static_cast<std::size_t>(a)];
      double u = unit(rng), acc = 0.0;
      const MdpTransition* t = &outcomes.back();
      for (const MdpTransition& candidate : outcomes) {
        acc += candidate.probability;
        if (u < acc) {
          t = &candidate;
          break;
        }
      }
      double next_value = 0.0;
      if (!m.terminal[static_cast<std::size_t>(t->next)]) {
        const auto& next_row = s.q[static_cast<std::size_t>(t->next)];
        next_value = *std::max_element(next_row.begin(), next_row.end());
      }
      row[static_cast<std::size_t>(a)] += alpha * (t->reward + o.gamma * next_value - row[static_cast<std::size_t>(a)]);
      st = t->next;
    }
  }
  s.iterations = o.episodes;
  greedy(m, s);
  return s;
}

}  // namespace coulomb
