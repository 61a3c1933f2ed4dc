#include "coulomb/learning/soccer_mdp_learner.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/number_text.h"
#include "coulomb/learning/learner_state.h"
#include "coulomb/learning/mdp_solvers.h"
#include "coulomb/learning/primary_reinforcement.h"
#include "coulomb/learning/soccer_mdp.h"

namespace coulomb {
namespace {

constexpr int kEnd = kSoccerStates;  // the terminal state at the end of a match

// The MDP's actions must be decisions the team's tree can carry out (a block of their own).
SoccerAbstraction checked_abstraction(const TeamFile& team) {
  SoccerAbstraction a(team.theta);
  const auto tree = load_tree(team.tree_path, team.theta);
  for (std::size_t i = 0; i < a.action_names().size(); ++i) {
    const auto local = static_cast<std::size_t>(a.action_local(static_cast<int>(i)));
    if (local >= tree->local_blocks().size() || tree->local_blocks()[local].empty())
      throw std::invalid_argument("the soccer MDP acts with '" + a.action_names()[i] + "', which " + team.tree_path +
                                  " has no <local> block for");
  }
  return a;
}

class SoccerMdpLearner final : public OnlineLearner {
 public:
  SoccerMdpLearner(const ExperimentConfig& e, const TeamFile& start)
      : abstraction_(checked_abstraction(start)),
        start_(start),
        q_learning_(e.method == "q-learning"),
        period_(e.option("period")),
        gamma_(e.option("gamma")),
        epsilon_(e.option("epsilon")),
        alpha_(e.option("alpha")),
        min_visits_(e.option("min_visits")),
        rng_(e.seed),
        actions_(static_cast<int>(abstraction_.action_names().size())),
        counts_(static_cast<std::size_t>(kSoccerStates * actions_ * (kSoccerStates + 1)), 0.0),
        reward_sums_(static_cast<std::size_t>(kSoccerStates * actions_), 0.0),
        q_(static_cast<std::size_t>(kSoccerStates * actions_), 0.0),
        policy_(kSoccerStates, -1) {}

  std::vector<std::string> metric_names() const override {
    return {"seconds", "decisions", "mean_reward", q_learning_ ? "mean_abs_td_error" : "visited_state_actions", "policy_states"};
  }
  std::size_t signal_metric() const override { return 2; }  // the mean reward per decision

  void begin_match(Match& match, int team) override {
    team_ = team;
    reinforcement_.begin(match, team);
    for (Pending& p : pending_) p = Pending{};
    period_started_ = match.simulation().time();
    periods_ = 0;
    for (int r = team * kPlayersPerTeam; r < (team + 1) * kPlayersPerTeam; ++r) match.agent(r).set_local_override({});
    stats_ = {};
  }

  void after_cycle(Match& match, MetricRows& rows) override {
    const double r = reinforcement_.collect(match);
    for (Pending& p : pending_)
      if (p.state >= 0) p.reward += r;
    // A change of owner ends a robot's step at once: Shoot must not outlive the ball.
    for (int i = 0; i < kPlayersPerTeam; ++i) {
      Pending& p = pending_[static_cast<std::size_t>(i)];
      const int robot = team_ * kPlayersPerTeam + i;
      if (p.state >= 0 && SoccerAbstraction::components(abstraction_.state(match.agent(robot).trace().world)).owner !=
                              SoccerAbstraction::components(p.state).owner)
        decide(match, robot, p);
    }
    if (match.simulation().time() - period_started_ < period_) return;
    period_started_ = match.simulation().time();
    for (int i = 0; i < kPlayersPerTeam; ++i) decide(match, team_ * kPlayersPerTeam + i, pending_[static_cast<std::size_t>(i)]);
    if (++periods_ % 20 == 0) flush_row(match, rows);  // a metrics row every 20 periods
  }

  void end_match(Match& match, MetricRows& rows) override {
    for (Pending& p : pending_)
      if (p.state >= 0) learn(p.state, p.action, p.reward, kEnd);
    for (int r = team_ * kPlayersPerTeam; r < (team_ + 1) * kPlayersPerTeam; ++r) match.agent(r).set_local_override({});
    if (!q_learning_) solve();
    flush_row(match, rows);
  }

  Theta theta() const override { return start_.theta; }

  std::string save() const override {
    LearnerState s;
    s.put("counts", counts_);
    s.put("reward_sums", reward_sums_);
    s.put("q", q_);
    std::vector<double> policy(policy_.begin(), policy_.end());
    s.put("policy", policy);
    s.put("value", value_);
    s.put("rng", rng_);
    return s.text();
  }

  void load(const std::string& text, const std::string& source) override {
    const LearnerState s = LearnerState::parse(text, source);
    counts_ = s.get("counts", static_cast<long>(counts_.size()));
    reward_sums_ = s.get("reward_sums", static_cast<long>(reward_sums_.size()));
    q_ = s.get("q", static_cast<long>(q_.size()));
    const std::vector<double> policy = s.get("policy", kSoccerStates);
    for (int i = 0; i < kSoccerStates; ++i) {
      const double a = policy[static_cast<std::size_t>(i)];
      if (a != std::floor(a) || a < -1.0 || a >= actions_ || (a >= 0.0 && !abstraction_.available(i, static_cast<int>(a))))
        throw ConfigError(source, 0, "learner state 'policy' names an impossible action for " + SoccerAbstraction::state_name(i));
      policy_[static_cast<std::size_t>(i)] = static_cast<int>(a);
    }
    for (double c : counts_)
      if (c < 0.0) throw ConfigError(source, 0, "learner state 'counts' has a negative count");
    value_ = s.get("value", kSoccerStates);
    s.get("rng", rng_);
  }

  std::string export_files(const std::string& dir) const override {
    const std::vector<int> policy = q_learning_ ? greedy_q_policy() : policy_;
    std::string csv = q_learning_ ? "state,action,visits,q\n" : "state,action,visits,value\n";
    int decided = 0;
    for (int s = 0; s < kSoccerStates; ++s) {
      const int a = policy[static_cast<std::size_t>(s)];
      if (a < 0) continue;
      ++decided;
      csv += SoccerAbstraction::state_name(s) + "," + abstraction_.action_names()[static_cast<std::size_t>(a)] + "," +
             std::to_string(static_cast<long>(visits(s, a))) + "," +
             exact_number_text(q_learning_ ? q_[sa(s, a)] : value_[static_cast<std::size_t>(s)]) + "\n";
    }
    write_file_atomically(dir + "/policy.csv", csv);
    const FiniteMdp m = model();
    // An MDP with no state to decide in is no MDP file (`coulomb mdp solve` refuses it).
    if (!q_learning_ && std::find(m.terminal.begin(), m.terminal.end(), false) != m.terminal.end())
      write_file_atomically(dir + "/soccer-mdp.xml", mdp_to_xml(m));
    const std::string comment = std::string("learned by soccer-mdp (") + (q_learning_ ? "Q-learning" : "value iteration") +
                                "): " + std::to_string(decided) + " of " + std::to_string(kSoccerStates) +
                                " ARPL states decided, the rest fall through to the tree";
    write_policy_tree(start_.tree_path, dir + "/policy-tree.xml", abstraction_, policy, comment, start_.theta);
    return dir + "/policy-tree.xml";
  }

 private:
  struct Pending {
    int state{-1};
    int action{-1};
    double reward{0.0};
  };
  struct Stats {
    int decisions{0};
    double reward{0.0};
    double abs_td{0.0};
    int td_updates{0};
  };

  std::size_t sa(int s, int a) const { return static_cast<std::size_t>(s * actions_ + a); }
  double visits(int s, int a) const {
    double n = 0.0;
    for (int t = 0; t <= kSoccerStates; ++t) n += counts_[sa(s, a) * (kSoccerStates + 1) + static_cast<std::size_t>(t)];
    return n;
  }

  void decide(Match& match, int robot, Pending& p) {
    AgentStack& agent = match.agent(robot);
    const CycleTrace& trace = agent.trace();
    const bool in_scope = match.referee().playing() && trace.world.role == Role::Player &&
                          ((abstraction_.strategies() >> trace.decision.strategy) & 1u) != 0;
    if (!in_scope) {
      // Outside the MDP's strategies the tree decides; the pending step ends unlearned.
      p = Pending{};
      agent.set_local_override({});
      return;
    }
    const int s = abstraction_.state(trace.world);
    if (p.state >= 0) {
      learn(p.state, p.action, p.reward, s);
      ++stats_.decisions;
      stats_.reward += p.reward;
    }
    TreeDecision tree_choice;
    agent.tree().decide(trace.world, tree_choice);
    const int a = choose(s, abstraction_.action_of_local(tree_choice.local));
    if (a < 0) {  // the tree's own decision, and not one the MDP has: as the exported tree does
      p = Pending{};
      agent.set_local_override({});
      return;
    }
    p = {s, a, 0.0};
    agent.set_local_override({abstraction_.strategies(), abstraction_.action_local(a)});
  }

  std::vector<int> available(int s) const {
    std::vector<int> out;
    for (int a = 0; a < actions_; ++a)
      if (abstraction_.available(s, a)) out.push_back(a);
    return out;
  }

  // ε-greedy: a random available action, or the policy's, or — where the policy has none —
  // the tree's own choice, -1 when that is not an MDP action (the exported tree falls through
  // to the tree there too).
  int choose(int s, int tree_action) {
    const std::vector<int> options = available(s);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    if (u(rng_) < epsilon_) {
      std::uniform_int_distribution<std::size_t> pick(0, options.size() - 1);
      return options[pick(rng_)];
    }
    const int greedy = q_learning_ ? greedy_q(s) : policy_[static_cast<std::size_t>(s)];
    if (greedy >= 0) return greedy;
    return std::find(options.begin(), options.end(), tree_action) != options.end() ? tree_action : -1;
  }

  // argmax Q over the actions tried at least min_visits times; -1 if none was.
  int greedy_q(int s) const {
    int best = -1;
    for (int a : available(s))
      if (visits(s, a) >= min_visits_ && (best < 0 || q_[sa(s, a)] > q_[sa(s, best)])) best = a;
    return best;
  }

  void learn(int s, int a, double reward, int next) {
    counts_[sa(s, a) * (kSoccerStates + 1) + static_cast<std::size_t>(next)] += 1.0;
    reward_sums_[sa(s, a)] += reward;
    if (!q_learning_) return;
    double future = 0.0;
    if (next != kEnd) {
      future = -std::numeric_limits<double>::infinity();
      for (int b : available(next)) future = std::max(future, q_[sa(next, b)]);
    }
    const double td = reward + gamma_ * future - q_[sa(s, a)];
    if (!std::isfinite(td)) throw LearningDiverged("update " + std::to_string(stats_.td_updates + 1) + ": Q's TD error is not finite");
    q_[sa(s, a)] += alpha_ * td;
    stats_.abs_td += std::abs(td);
    ++stats_.td_updates;
  }

  // The model from the counts: visited (state, action) pairs only; a state never left is
  // terminal (value 0), which is what the data can say about it.
  FiniteMdp model() const {
    FiniteMdp m;
    m.name = "soccer";
    m.gamma = gamma_;
    for (int s = 0; s < kSoccerStates; ++s) m.states.push_back(SoccerAbstraction::state_name(s));
    m.states.push_back("MatchEnd");
    m.actions = abstraction_.action_names();
    m.outcomes.assign(kSoccerStates + 1, std::vector<std::vector<MdpTransition>>(static_cast<std::size_t>(actions_)));
    m.terminal.assign(kSoccerStates + 1, true);
    for (int s = 0; s < kSoccerStates; ++s)
      for (int a = 0; a < actions_; ++a) {
        const double n = visits(s, a);
        if (n < min_visits_) continue;
        m.terminal[static_cast<std::size_t>(s)] = false;
        const double r = reward_sums_[sa(s, a)] / n;
        for (int t = 0; t <= kSoccerStates; ++t) {
          const double c = counts_[sa(s, a) * (kSoccerStates + 1) + static_cast<std::size_t>(t)];
          if (c > 0.0) m.outcomes[static_cast<std::size_t>(s)][static_cast<std::size_t>(a)].push_back({t, c / n, r});
        }
      }
    return m;
  }

  void solve() {
    const FiniteMdp m = model();
    bool any = false;
    for (int s = 0; s < kSoccerStates; ++s) any = any || !m.terminal[static_cast<std::size_t>(s)];
    if (!any) return;
    ValueIterationOptions o;
    o.gamma = gamma_;
    o.tolerance = 1e-9;
    const MdpSolution solution = value_iteration(m, o);
    for (int s = 0; s < kSoccerStates; ++s) {
      policy_[static_cast<std::size_t>(s)] = solution.policy[static_cast<std::size_t>(s)];
      value_[static_cast<std::size_t>(s)] = solution.value[static_cast<std::size_t>(s)];
    }
  }

  std::vector<int> greedy_q_policy() const {
    std::vector<int> policy(kSoccerStates, -1);
    for (int s = 0; s < kSoccerStates; ++s) policy[static_cast<std::size_t>(s)] = greedy_q(s);
    return policy;
  }

  void flush_row(const Match& match, MetricRows& rows) {
    int visited = 0, decided = 0;
    const std::vector<int> policy = q_learning_ ? greedy_q_policy() : policy_;
    for (int s = 0; s < kSoccerStates; ++s) {
      for (int a = 0; a < actions_; ++a) visited += visits(s, a) > 0.0 ? 1 : 0;
      decided += policy[static_cast<std::size_t>(s)] >= 0 ? 1 : 0;
    }
    const double mean_reward = stats_.decisions > 0 ? stats_.reward / stats_.decisions : 0.0;
    const double fourth = q_learning_ ? (stats_.td_updates > 0 ? stats_.abs_td / stats_.td_updates : 0.0) : visited;
    rows.push_back({match.simulation().time(), static_cast<double>(stats_.decisions), mean_reward, fourth, static_cast<double>(decided)});
    stats_ = {};
  }

  SoccerAbstraction abstraction_;
  TeamFile start_;
  bool q_learning_;
  double period_, gamma_, epsilon_, alpha_;
  double min_visits_;  // fewer tries of an action in a state say too little to act on
  std::mt19937_64 rng_;
  int actions_;
  std::vector<double> counts_;       // [s][a][s'] with s' = kEnd for the match end
  std::vector<double> reward_sums_;  // [s][a]
  std::vector<double> q_;            // [s][a]
  std::vector<int> policy_;
  std::vector<double> value_ = std::vector<double>(kSoccerStates, 0.0);
  std::array<Pending, kPlayersPerTeam> pending_{};
  PrimaryReinforcement reinforcement_;
  Stats stats_;
  double period_started_{0.0};
  long periods_{0};
  int team_{0};
};

}  // namespace

std::unique_ptr<OnlineLearner> make_soccer_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start) {
  return std::make_unique<SoccerMdpLearner>(experiment, start);
}

}  // namespace coulomb
