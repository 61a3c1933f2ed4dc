#include "mdp_command.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "coulomb/learning/mdp_solvers.h"

namespace coulomb {

std::string mdp_solve(const MdpCommandOptions& o) {
  const FiniteMdp m = load_mdp(o.file);
  const double gamma = o.gamma.value_or(m.gamma);
  if (!(gamma > 0.0 && gamma < 1.0)) throw std::invalid_argument("--gamma must satisfy 0 < gamma < 1");
  MdpSolution s;
  if (o.method == "value-iteration") {
    s = value_iteration(m, {gamma, o.tolerance, 1000000});
  } else if (o.method == "policy-evaluation") {
    const StochasticPolicy pi = o.policy == "uniform" ? uniform_policy(m) : load_policy(o.policy, m);
    s = evaluate_policy(m, pi, {gamma, o.tolerance, 1000000});
  } else if (o.method == "q-learning") {
    QLearningOptions q;
    q.gamma = gamma;
    q.episodes = o.episodes;
    q.seed = o.seed;
    s = q_learning(m, q);
  } else {
    throw std::invalid_argument("unknown --method '" + o.method + "' (value-iteration, policy-evaluation, q-learning)");
  }
  if (o.json) {
    nlohmann::json doc = {{"mdp", m.name}, {"method", o.method}, {"gamma", gamma}, {"iterations", s.iterations}};
    if (o.method != "q-learning") {
      doc["converged"] = s.converged;
      doc["residual"] = s.residual;
    } else {
      doc["episodes"] = o.episodes;
      doc["seed"] = o.seed;
    }
    for (int st = 0; st < m.state_count(); ++st) {
      const auto i = static_cast<std::size_t>(st);
      nlohmann::json q = nlohmann::json::object();
      for (int a = 0; a < m.action_count(); ++a)
        if (m.available(st, a)) q[m.actions[static_cast<std::size_t>(a)]] = s.q[i][static_cast<std::size_t>(a)];
      doc["V"][m.states[i]] = s.value[i];
      doc["Q"][m.states[i]] = q;
      doc["pi"][m.states[i]] = s.policy[i] < 0 ? nlohmann::json(nullptr) : nlohmann::json(m.actions[static_cast<std::size_t>(s.policy[i])]);
    }
    return doc.dump(2) + "\n";
  }
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%s on %s, gamma %g: %d %s%s\n", o.method.c_str(), m.name.c_str(), gamma, s.iterations,
                o.method == "q-learning" ? "episodes" : "sweeps",
                o.method == "q-learning" ? "" : (s.converged ? ", converged" : ", NOT converged"));
  out += line;
  std::snprintf(line, sizeof line, "%-16s %12s  %-16s", "state", "V", "pi");
  out += line;
  for (const auto& a : m.actions) {
    std::snprintf(line, sizeof line, " %12s", ("Q:" + a).c_str());
    out += line;
  }
  out += "\n";
  for (int st = 0; st < m.state_count(); ++st) {
    const auto i = static_cast<std::size_t>(st);
    std::snprintf(line, sizeof line, "%-16s %12.6f  %-16s", m.states[i].c_str(), s.value[i],
                  s.policy[i] < 0 ? "(terminal)" : m.actions[static_cast<std::size_t>(s.policy[i])].c_str());
    out += line;
    for (int a = 0; a < m.action_count(); ++a) {
      if (m.available(st, a)) std::snprintf(line, sizeof line, " %12.6f", s.q[i][static_cast<std::size_t>(a)]);
      else std::snprintf(line, sizeof line, " %12s", "-");
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace coulomb
