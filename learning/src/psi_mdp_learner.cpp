#include "coulomb/learning/psi_mdp_learner.h"

#include <algorithm>
#include <array>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/number_text.h"
#include "coulomb/decision/psi.h"
#include "coulomb/learning/soccer_mdp.h"
#include "coulomb/learning/tabular_learning.h"
#include "tabular_online_learner.h"

namespace coulomb {
namespace {

constexpr int kContextStates = kSoccerOwners * kSoccerZones;
constexpr int kPsiMdpStates = kPsiChoiceStates + kContextStates;
constexpr int kPlay = 0, kMove = 1, kKick = 2;

bool is_choice_state(int s) { return s >= 0 && s < kPsiChoiceStates; }

TabularSpace psi_space() {
  TabularSpace space;
  for (int s = 0; s < kPsiChoiceStates; ++s) space.state_names.push_back(psi_choice_state_name(s));
  const std::array<const char*, kSoccerOwners> owners{"MeWithoutChoice", "Teammate", "Opponent", "Loose"};
  const std::array<const char*, kSoccerZones> zones{"Attack", "Defence", "Midfield"};
  for (const char* owner : owners)
    for (const char* zone : zones) space.state_names.push_back(std::string("context.") + owner + "." + zone);
  space.action_names = {"Play", "Move", "Kick"};
  space.available = [](int s, int a) { return is_choice_state(s) ? a != kPlay : a == kPlay; };
  return space;
}

class PsiMdpLearner final : public TabularOnlineLearner {
 public:
  PsiMdpLearner(const ExperimentConfig& e, const TeamFile& start)
      : TabularOnlineLearner(e, psi_space()), start_(start) {}

  void begin_match(Match& match, int team) override {
    begin(match, team);
    for (int i = 0; i < kPlayersPerTeam; ++i)
      for (int s = 0; s < kPsiChoiceStates; ++s) draw_choice(match.agent(robot(i)), s);
  }

  void after_cycle(Match& match, MetricRows& rows) override {
    collect(match);
    const double now = match.simulation().time();
    for (int i = 0; i < kPlayersPerTeam; ++i) step(match, robot(i), now, i);
    if (period_over(match)) count_period(match, rows);
  }

  void end_match(Match& match, MetricRows& rows) override {
    for (int i = 0; i < kPlayersPerTeam; ++i) settle(pending_[static_cast<std::size_t>(i)], i);
    finish(match, rows);
  }

  // The policy where it has an action; elsewhere the starting team's choice (Rule, or what an
  // earlier run learned) stands.
  Theta theta() const override {
    Theta t = start_.theta;
    for (int s = 0; s < kPsiChoiceStates; ++s) {
      const int a = table_.greedy(s);
      if (a >= 0) t.set_psi_choice(s, a == kKick ? PsiChoice::Kick : PsiChoice::Move);
    }
    return t;
  }

  std::string export_files(const std::string& dir) const override {
    std::string csv = table_.q_learning() ? "state,choice,visits,q\n" : "state,choice,visits,value\n";
    for (int s = 0; s < kPsiChoiceStates; ++s) {
      const int a = table_.greedy(s);
      if (a < 0) continue;
      csv += psi_choice_state_name(s) + "," + (a == kKick ? "kick" : "move") + "," +
             std::to_string(static_cast<long>(table_.visits(s, a))) + "," + exact_number_text(table_.worth(s, a)) + "\n";
    }
    write_file_atomically(dir + "/policy.csv", csv);
    const FiniteMdp m = table_.model("psi");
    if (!table_.q_learning() && std::find(m.terminal.begin(), m.terminal.end(), false) != m.terminal.end())
      write_file_atomically(dir + "/psi-mdp.xml", mdp_to_xml(m));
    return "";
  }

 private:
  int state_of(const CycleTrace& trace) const {
    if (trace.psi.choice_state >= 0) return trace.psi.choice_state;
    return kPsiChoiceStates + SoccerAbstraction::owner_of(trace.world) * kSoccerZones + SoccerAbstraction::zone_of(trace.world);
  }

  // The robot's θ holds the learner's behaviour: per ψ state, ε-greedy over Move and Kick, the
  // policy's action otherwise, the starting team's choice where the policy has none. A state's
  // entry changes only when no step of that robot is in it, so what ψ does in a step is the
  // step's action from its first cycle.
  void draw_choice(AgentStack& agent, int s) {
    const int a = table_.choose(s, -1, epsilon_, rng_);
    agent.theta().set_psi_choice(s, a == kKick ? PsiChoice::Kick : (a == kMove ? PsiChoice::Move : start_.theta.psi_choice(s)));
  }

  // A step at a choice point where ψ's tests decide counts as Kick if the robot kicked in it.
  void settle(Pending& p, int player) {
    if (p.state >= 0 && ruled_[static_cast<std::size_t>(player)]) p.action = kicked_[static_cast<std::size_t>(player)] ? kKick : kMove;
  }

  // A step ends in the stoppage's state at a stoppage (tabular_online_learner.h), at another
  // choice point, or `period` seconds after it began; a stoppage's step ends when play resumes.
  void step(Match& match, int robot, double now, int player) {
    const auto i = static_cast<std::size_t>(player);
    Pending& p = pending_[i];
    AgentStack& agent = match.agent(robot);
    const CycleTrace& t = agent.trace();
    if (p.state >= 0 && t.psi.kick) kicked_[i] = true;
    if (t.world.role != Role::Player) {
      p = Pending{};
      return;
    }
    if (!match.referee().playing()) {
      if (!is_stoppage(p.state)) settle(p, player);
      const int ended = p.state;
      stop(p, match, is_choice_state(ended));
      if (is_choice_state(ended)) draw_choice(agent, ended);
      ruled_[i] = false;
      return;
    }
    const int s = state_of(t);
    if (p.state >= 0 && !is_stoppage(p.state) && now - step_started_[i] < period() && !(is_choice_state(s) && s != p.state)) return;
    if (p.state >= 0) {
      settle(p, player);
      learn(p, s, is_choice_state(p.state));
      if (is_choice_state(p.state) && p.state != s) draw_choice(agent, p.state);
    }
    p = {s, kPlay, 0.0};
    ruled_[i] = false;
    kicked_[i] = t.psi.kick;
    if (is_choice_state(s)) {
      ruled_[i] = t.psi.choice == PsiChoice::Rule;
      p.action = t.psi.choice == PsiChoice::Kick ? kKick : kMove;
    }
    step_started_[i] = now;
  }

  TeamFile start_;
  std::array<double, kPlayersPerTeam> step_started_{};
  std::array<bool, kPlayersPerTeam> ruled_{}, kicked_{};
};

}  // namespace

std::unique_ptr<OnlineLearner> make_psi_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start) {
  return std::make_unique<PsiMdpLearner>(experiment, start);
}

}  // namespace coulomb
