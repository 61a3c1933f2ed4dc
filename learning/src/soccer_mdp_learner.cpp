#include "coulomb/learning/soccer_mdp_learner.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/number_text.h"
#include "coulomb/learning/soccer_mdp.h"
#include "coulomb/learning/tabular_learning.h"
#include "tabular_online_learner.h"

namespace coulomb {
namespace {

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

TabularSpace soccer_space(const SoccerAbstraction& a) {
  TabularSpace space;
  for (int s = 0; s < kSoccerStates; ++s) space.state_names.push_back(SoccerAbstraction::state_name(s));
  space.action_names = a.action_names();
  space.available = [a](int s, int action) { return a.available(s, action); };
  return space;
}

class SoccerMdpLearner final : public TabularOnlineLearner {
 public:
  SoccerMdpLearner(const ExperimentConfig& e, const TeamFile& start)
      : TabularOnlineLearner(e, soccer_space(SoccerAbstraction(start.theta))), abstraction_(checked_abstraction(start)), start_(start) {}

  void begin_match(Match& match, int team) override {
    begin(match, team);
    for (int i = 0; i < kPlayersPerTeam; ++i) match.agent(robot(i)).set_local_override({});
  }

  void after_cycle(Match& match, MetricRows& rows) override {
    collect(match);
    // A stoppage ends a robot's step at once, and play resuming ends the stoppage's; so does a
    // change of owner: Shoot must not outlive the ball.
    const bool playing = match.referee().playing();
    for (int i = 0; i < kPlayersPerTeam; ++i) {
      Pending& p = pending_[static_cast<std::size_t>(i)];
      const bool boundary = is_stoppage(p.state) ? playing || p.resumed : !playing;
      if (boundary || (p.state >= 0 && !is_stoppage(p.state) && SoccerAbstraction::components(abstraction_.state(match.agent(robot(i)).trace().world)).owner !=
                                            SoccerAbstraction::components(p.state).owner))
        decide(match, robot(i), p);
    }
    if (!period_over(match)) return;
    for (int i = 0; i < kPlayersPerTeam; ++i) decide(match, robot(i), pending_[static_cast<std::size_t>(i)]);
    count_period(match, rows);
  }

  void end_match(Match& match, MetricRows& rows) override {
    for (int i = 0; i < kPlayersPerTeam; ++i) match.agent(robot(i)).set_local_override({});
    finish(match, rows);
  }

  Theta theta() const override { return start_.theta; }

  std::string export_files(const std::string& dir) const override {
    const std::vector<int> policy = table_.policy();
    std::string csv = table_.q_learning() ? "state,action,visits,q\n" : "state,action,visits,value\n";
    int decided = 0;
    for (int s = 0; s < kSoccerStates; ++s) {
      const int a = policy[static_cast<std::size_t>(s)];
      if (a < 0) continue;
      ++decided;
      csv += SoccerAbstraction::state_name(s) + "," + abstraction_.action_names()[static_cast<std::size_t>(a)] + "," +
             std::to_string(static_cast<long>(table_.visits(s, a))) + "," + exact_number_text(table_.worth(s, a)) + "\n";
    }
    write_file_atomically(dir + "/policy.csv", csv);
    const FiniteMdp m = table_.model("soccer");
    // An MDP with no state to decide in is no MDP file (`coulomb mdp solve` refuses it).
    if (!table_.q_learning() && std::find(m.terminal.begin(), m.terminal.end(), false) != m.terminal.end())
      write_file_atomically(dir + "/soccer-mdp.xml", mdp_to_xml(m));
    const std::string comment = std::string("learned by soccer-mdp (") + (table_.q_learning() ? "Q-learning" : "value iteration") +
                                "): " + std::to_string(decided) + " of " + std::to_string(kSoccerStates) +
                                " ARPL states decided, the rest fall through to the tree";
    write_policy_tree(start_.tree_path, dir + "/policy-tree.xml", abstraction_, policy, comment, start_.theta);
    return dir + "/policy-tree.xml";
  }

 private:
  void decide(Match& match, int robot, Pending& p) {
    AgentStack& agent = match.agent(robot);
    const CycleTrace& trace = agent.trace();
    if (trace.world.role == Role::Player && !match.referee().playing()) {
      // Into the stoppage's state (tabular_online_learner.h): a goal's reward, collected in the
      // cycle it fell, stays with the step that scored it.
      stop(p, match, true);
      agent.set_local_override({});
      return;
    }
    if (trace.world.role != Role::Player || ((abstraction_.strategies() >> trace.decision.strategy) & 1u) == 0) {
      // Outside the MDP's strategies the tree decides: a step in play ends unlearned, a
      // stoppage's step waits for the first state the MDP acts in.
      if (is_stoppage(p.state)) p.resumed = true;
      else p = Pending{};
      agent.set_local_override({});
      return;
    }
    const int s = abstraction_.state(trace.world);
    if (p.state >= 0) learn(p, s, true);
    TreeDecision tree_choice;
    agent.tree().decide(trace.world, agent.theta(), tree_choice);
    // Where the policy has no action the tree's own is taken, -1 when it is not an MDP action
    // (the exported tree falls through to the tree there too).
    const int a = table_.choose(s, abstraction_.action_of_local(tree_choice.local), epsilon_, rng_);
    if (a < 0) {
      p = Pending{};
      agent.set_local_override({});
      return;
    }
    p = {s, a, 0.0};
    agent.set_local_override({abstraction_.strategies(), abstraction_.action_local(a)});
  }

  SoccerAbstraction abstraction_;
  TeamFile start_;
};

}  // namespace

std::unique_ptr<OnlineLearner> make_soccer_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start) {
  return std::make_unique<SoccerMdpLearner>(experiment, start);
}

}  // namespace coulomb
