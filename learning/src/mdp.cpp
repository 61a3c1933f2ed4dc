#include "coulomb/learning/mdp.h"

#include <cmath>
#include <map>

#include "coulomb/core/xml_file.h"

namespace coulomb {

using tinyxml2::XMLElement;

double FiniteMdp::expected_reward(int s, int a) const {
  double r = 0.0;
  for (const MdpTransition& t : outcomes[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)]) r += t.probability * t.reward;
  return r;
}

int FiniteMdp::state_index(const std::string& n) const {
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i] == n) return static_cast<int>(i);
  return -1;
}

int FiniteMdp::action_index(const std::string& n) const {
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (actions[i] == n) return static_cast<int>(i);
  return -1;
}

namespace {

FiniteMdp parse(const XmlFile& f) {
  const XMLElement& root = f.root("coulomb-mdp", kMdpFormatVersion);
  f.only_attrs(root, {"format", "name", "gamma"});
  FiniteMdp m;
  m.name = f.attr(root, "name");
  m.gamma = f.optional_number(root, "gamma").value_or(0.9);
  if (!(m.gamma > 0.0 && m.gamma < 1.0)) f.fail(root, "gamma must satisfy 0 < gamma < 1 (eq. 4.1)");
  // Names first, so transitions may refer to states declared after them.
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "state") {
      f.only_attrs(*e, {"name", "terminal"});
      const std::string name = f.attr(*e, "name");
      if (m.state_index(name) >= 0) f.fail(*e, "state '" + name + "' declared twice");
      m.states.push_back(name);
      m.terminal.push_back(f.optional_boolean(*e, "terminal").value_or(false));
    } else if (tag == "action") {
      f.only_attrs(*e, {"name"});
      const std::string name = f.attr(*e, "name");
      if (m.action_index(name) >= 0) f.fail(*e, "action '" + name + "' declared twice");
      m.actions.push_back(name);
    } else if (tag != "transition") {
      f.fail(*e, "unknown element <" + tag + "> in MDP (state, action, transition)");
    }
  }
  if (m.states.empty()) f.fail(root, "MDP declares no <state>");
  if (m.actions.empty()) f.fail(root, "MDP declares no <action>");
  m.outcomes.assign(m.states.size(), std::vector<std::vector<MdpTransition>>(m.actions.size()));
  std::map<std::pair<int, int>, int> first_line;
  for (const XMLElement* e = root.FirstChildElement("transition"); e != nullptr; e = e->NextSiblingElement("transition")) {
    f.only_attrs(*e, {"from", "action", "to", "probability", "reward"});
    const int s = m.state_index(f.attr(*e, "from"));
    if (s < 0) f.fail(*e, "unknown state '" + f.attr(*e, "from") + "'");
    const int a = m.action_index(f.attr(*e, "action"));
    if (a < 0) f.fail(*e, "unknown action '" + f.attr(*e, "action") + "'");
    const int to = m.state_index(f.attr(*e, "to"));
    if (to < 0) f.fail(*e, "unknown state '" + f.attr(*e, "to") + "'");
    if (m.terminal[static_cast<std::size_t>(s)]) f.fail(*e, "state '" + m.states[static_cast<std::size_t>(s)] + "' is terminal: nothing leaves it");
    const double p = f.number(*e, "probability");
    if (p < 0.0 || p > 1.0) f.fail(*e, "probability must lie in [0, 1]");
    m.outcomes[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].push_back({to, p, f.optional_number(*e, "reward").value_or(0.0)});
    first_line.emplace(std::make_pair(s, a), e->GetLineNum());
  }
  for (const auto& [key, line] : first_line) {
    double total = 0.0;
    for (const MdpTransition& t : m.outcomes[static_cast<std::size_t>(key.first)][static_cast<std::size_t>(key.second)]) total += t.probability;
    if (std::abs(total - 1.0) > 1e-9)
      throw ConfigError(f.name(), line,
                        "probabilities of '" + m.actions[static_cast<std::size_t>(key.second)] + "' in state '" +
                            m.states[static_cast<std::size_t>(key.first)] + "' sum to " + std::to_string(total) + ", not 1");
  }
  bool any_open = false;
  for (bool t : m.terminal) any_open = any_open || !t;
  if (!any_open) f.fail(root, "every state is terminal: there is nothing to decide");
  for (int s = 0; s < m.state_count(); ++s) {
    if (m.terminal[static_cast<std::size_t>(s)]) continue;
    bool any = false;
    for (int a = 0; a < m.action_count(); ++a) any = any || m.available(s, a);
    if (!any) f.fail(root, "non-terminal state '" + m.states[static_cast<std::size_t>(s)] + "' has no action");
  }
  return m;
}

StochasticPolicy parse_policy_file(const XmlFile& f, const FiniteMdp& m) {
  const XMLElement& root = f.root("coulomb-policy", 1);
  f.only_attrs(root, {"format"});
  StochasticPolicy pi = uniform_policy(m);
  std::vector<bool> listed(m.states.size(), false);
  std::vector<std::vector<double>> given(m.states.size(), std::vector<double>(m.actions.size(), 0.0));
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) != "choose") f.fail(*e, std::string("unknown element <") + e->Name() + "> in policy");
    f.only_attrs(*e, {"state", "action", "probability"});
    const int s = m.state_index(f.attr(*e, "state"));
    if (s < 0) f.fail(*e, "unknown state '" + f.attr(*e, "state") + "'");
    const int a = m.action_index(f.attr(*e, "action"));
    if (a < 0) f.fail(*e, "unknown action '" + f.attr(*e, "action") + "'");
    if (!m.available(s, a)) f.fail(*e, "action '" + f.attr(*e, "action") + "' is not available in this state");
    const double p = f.optional_number(*e, "probability").value_or(1.0);
    if (p < 0.0 || p > 1.0) f.fail(*e, "probability must lie in [0, 1]");
    given[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)] += p;
    listed[static_cast<std::size_t>(s)] = true;
  }
  for (std::size_t s = 0; s < m.states.size(); ++s) {
    if (!listed[s]) continue;
    double total = 0.0;
    for (double p : given[s]) total += p;
    if (std::abs(total - 1.0) > 1e-9)
      f.fail(root, "the probabilities chosen in state '" + m.states[s] + "' sum to " + std::to_string(total) + ", not 1");
    pi[s] = given[s];
  }
  return pi;
}

}  // namespace

FiniteMdp load_mdp(const std::string& path) { return parse(XmlFile::load(path)); }
FiniteMdp parse_mdp(const std::string& text, const std::string& name) { return parse(XmlFile::parse(text, name)); }

StochasticPolicy uniform_policy(const FiniteMdp& m) {
  StochasticPolicy pi(m.states.size(), std::vector<double>(m.actions.size(), 0.0));
  for (int s = 0; s < m.state_count(); ++s) {
    int n = 0;
    for (int a = 0; a < m.action_count(); ++a) n += m.available(s, a);
    for (int a = 0; a < m.action_count(); ++a)
      if (m.available(s, a)) pi[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)] = 1.0 / n;
  }
  return pi;
}

StochasticPolicy load_policy(const std::string& path, const FiniteMdp& mdp) {
  return parse_policy_file(XmlFile::load(path), mdp);
}
StochasticPolicy parse_policy(const std::string& text, const std::string& name, const FiniteMdp& mdp) {
  return parse_policy_file(XmlFile::parse(text, name), mdp);
}

}  // namespace coulomb
