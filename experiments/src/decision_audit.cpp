#include "decision_audit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "coulomb/core/splitmix.h"
#include "coulomb/learning/primary_reinforcement.h"

namespace coulomb {
namespace {

int horizon_cycles(const MatchConfig& c, double horizon) {
  return std::max(1, static_cast<int>(std::lround(horizon / c.scene.control_period())));
}

// Noise seed k >= 1 of one decision; the same for each of its alternatives (common random
// numbers: alternatives differ by the decision, not by their luck).
std::uint64_t noise_seed(std::uint64_t seed, const DecisionSample& at, int k) {
  std::uint64_t x = splitmix64(seed ^ 0xa0d17ULL);
  x = splitmix64(x ^ static_cast<std::uint64_t>(at.match));
  x = splitmix64(x ^ static_cast<std::uint64_t>(at.cycle));
  x = splitmix64(x ^ static_cast<std::uint64_t>(at.robot));
  return splitmix64(x ^ static_cast<std::uint64_t>(k));
}

void collect_locals(const DecisionTree& tree, const std::vector<int>& block, std::set<int>& out, int depth) {
  if (depth > kMaxTreeNesting + 1) throw std::logic_error("decision tree nested deeper than its loader allows");
  for (const int id : block) {
    const TreeNode& n = tree.nodes()[static_cast<std::size_t>(id)];
    if (n.type == TreeNodeType::If) collect_locals(tree, n.children, out, depth + 1);
    else if (n.type == TreeNodeType::Local) out.insert(n.target);
  }
}

// The standard error of the mean of the confirming differences best - taken; NaN with fewer than two.
double regret_error(const JudgedDecision& j) {
  const std::size_t n = j.confirm_best.size();
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) mean += j.confirm_best[k] - j.confirm_taken[k];
  mean /= static_cast<double>(n);
  double var = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = j.confirm_best[k] - j.confirm_taken[k] - mean;
    var += d * d;
  }
  return std::sqrt(var / static_cast<double>(n - 1) / static_cast<double>(n));
}

}  // namespace

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Best: return "best";
    case Verdict::Acceptable: return "acceptable";
    case Verdict::Poor: return "poor";
  }
  return "?";
}

std::vector<std::int64_t> decision_cycles(const MatchConfig& config, double horizon) {
  MatchConfig c = config;
  c.log_path.clear();
  Match m(c);
  const double last = m.length() - horizon;
  std::vector<std::int64_t> out;
  do {
    if (m.frame().playing && m.simulation().time() <= last) out.push_back(m.cycles());
  } while (m.step());
  return out;
}

std::vector<DecisionSample> sample_decisions(const std::vector<std::vector<std::int64_t>>& cycles, int count,
                                             std::uint64_t seed) {
  constexpr int kFieldPlayers = kPlayersPerTeam - 1;  // the keeper's decisions are not forced (LocalOverride)
  std::uint64_t total = 0;
  for (const auto& c : cycles) total += c.size() * kFieldPlayers;
  std::set<std::uint64_t> picked;
  if (count > 0 && static_cast<std::uint64_t>(count) >= total) {
    for (std::uint64_t i = 0; i < total; ++i) picked.insert(i);
  } else if (count > 0) {
    std::mt19937_64 rng(splitmix64(seed ^ 0x5a4d91eULL));
    std::uniform_int_distribution<std::uint64_t> any(0, total - 1);
    while (picked.size() < static_cast<std::size_t>(count)) picked.insert(any(rng));
  }
  std::vector<DecisionSample> out;
  std::size_t match = 0;
  std::uint64_t before = 0;  // decisions in the matches before `match`
  for (const std::uint64_t i : picked) {  // ascending: matches and cycles come in order
    while (i >= before + cycles[match].size() * kFieldPlayers) before += cycles[match++].size() * kFieldPlayers;
    const std::uint64_t within = i - before;
    out.push_back({static_cast<int>(match), cycles[match][within / kFieldPlayers], 1 + static_cast<int>(within % kFieldPlayers)});
  }
  return out;
}

std::vector<int> strategy_alternatives(const DecisionTree& tree, int strategy) {
  std::set<int> locals;
  collect_locals(tree, tree.strategy_blocks().at(static_cast<std::size_t>(strategy)), locals, 0);
  return {locals.begin(), locals.end()};
}

double play_alternative(const Match& at, int robot, int strategy, int taken, int local, std::optional<std::uint64_t> noise,
                        int horizon, const std::string& log_path) {
  BranchOptions options;
  options.noise_seed = noise;
  options.log_path = log_path;
  std::unique_ptr<Match> branch = at.branch(options);
  LocalOverride forced;
  forced.strategies = 1u << strategy;
  forced.local = local;
  forced.while_tree_picks = taken;
  forced.with_virtual_point = true;
  AgentStack& agent = branch->agent(robot);
  agent.set_local_override(forced);
  PrimaryReinforcement reinforcement;
  reinforcement.begin(*branch, team_of(robot));
  double value = 0.0;
  bool held = true;
  for (int i = 0; i < horizon && branch->step(); ++i) {
    value += reinforcement.collect(*branch);
    const TreeDecision& d = agent.trace().decision;
    // Once the tree leaves the decision it took, the alternative has had its turn.
    if (held && (d.strategy != strategy || d.tree_local != taken)) {
      agent.set_local_override({});
      held = false;
    }
  }
  branch->end_log();
  return value;
}

std::vector<JudgedDecision> judge_match(const MatchConfig& config, const std::vector<DecisionSample>& samples,
                                        const AuditSettings& settings, const PoorDecisionHook& on_poor) {
  if (settings.noise_seeds < 1) throw std::invalid_argument("an audit needs at least one noise seed");
  MatchConfig c = config;
  c.log_path.clear();
  Match m(c);
  const int horizon = horizon_cycles(c, settings.horizon);
  std::vector<JudgedDecision> out;
  for (const DecisionSample& s : samples) {
    if (s.robot % kPlayersPerTeam == 0 || team_of(s.robot) != 0)
      throw std::invalid_argument("the audit judges the home team's field players (robots 1-4)");
    if (s.cycle < m.cycles()) throw std::invalid_argument("decision samples must come in cycle order");
    while (m.cycles() < s.cycle)
      if (!m.step()) throw std::runtime_error("the match ended before cycle " + std::to_string(s.cycle));
    JudgedDecision j;
    j.at = s;
    j.t = m.simulation().time();
    {  // what the tree decides in the next cycle, from an exact branch
      std::unique_ptr<Match> probe = m.branch();
      if (!probe->step()) throw std::runtime_error("the match ended at cycle " + std::to_string(s.cycle));
      j.strategy = probe->agent(s.robot).trace().decision.strategy;
      j.taken = probe->agent(s.robot).trace().decision.local;
    }
    std::vector<int> locals = strategy_alternatives(m.agent(s.robot).tree(), j.strategy);
    if (std::find(locals.begin(), locals.end(), j.taken) == locals.end()) {
      locals.push_back(j.taken);
      std::sort(locals.begin(), locals.end());
    }
    for (const int local : locals) {
      AlternativeValue a;
      a.local = local;
      for (int k = 0; k < settings.noise_seeds; ++k) {
        const std::optional<std::uint64_t> noise = k == 0 ? std::nullopt : std::optional<std::uint64_t>(noise_seed(settings.seed, s, k));
        a.values.push_back(play_alternative(m, s.robot, j.strategy, j.taken, local, noise, horizon));
      }
      double sum = 0.0;
      for (const double v : a.values) sum += v;
      a.mean = sum / static_cast<double>(a.values.size());
      j.alternatives.push_back(std::move(a));
    }
    double taken_mean = 0.0, best_mean = -1e300;
    for (const AlternativeValue& a : j.alternatives) {
      if (a.local == j.taken) taken_mean = a.mean;
      if (a.mean > best_mean) {
        best_mean = a.mean;
        j.best = a.local;
      }
    }
    j.regret = 0.0;
    j.regret_error = std::numeric_limits<double>::quiet_NaN();
    if (best_mean - taken_mean <= 1e-12) {
      j.best = j.taken;  // a tie goes to the tree
    } else {
      // The best of about ten noisy means is lucky on the seeds that picked it: its regret is
      // measured on fresh seeds, the pick and the tree's decision on the same ones.
      double sum = 0.0;
      for (int k = settings.noise_seeds; k < 2 * settings.noise_seeds; ++k) {
        const std::uint64_t noise = noise_seed(settings.seed, s, k);
        j.confirm_best.push_back(play_alternative(m, s.robot, j.strategy, j.taken, j.best, noise, horizon));
        j.confirm_taken.push_back(play_alternative(m, s.robot, j.strategy, j.taken, j.taken, noise, horizon));
        sum += j.confirm_best.back() - j.confirm_taken.back();
      }
      j.regret = std::max(0.0, sum / settings.noise_seeds);
      j.regret_error = regret_error(j);
    }
    j.verdict = j.regret <= 1e-12 ? Verdict::Best : j.regret <= settings.margin ? Verdict::Acceptable : Verdict::Poor;
    if (j.verdict == Verdict::Poor && on_poor) on_poor(m, j, horizon);
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace coulomb
