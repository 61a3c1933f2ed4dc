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

std::vector<Condition> compile_tests(const std::string& (*test)(int), int count) {
  std::vector<Condition> out;
  for (int v = 0; v < count; ++v) out.push_back(Condition::compile(test(v)));
  return out;
}

int first_true(const std::vector<Condition>& tests, const ArplWorld& world) {
  for (std::size_t i = 0; i < tests.size(); ++i)
    if (tests[i].evaluate(world)) return static_cast<int>(i);
  return static_cast<int>(tests.size()) - 1;  // the tests cover every world
}

class PsiMdpLearner final : public TabularOnlineLearner {
 public:
  PsiMdpLearner(const ExperimentConfig& e, const TeamFile& start)
      : TabularOnlineLearner(e, psi_space()),
        start_(start),
        owner_tests_(compile_tests(&SoccerAbstraction::owner_test, kSoccerOwners)),
        zone_tests_(compile_tests(&SoccerAbstraction::zone_test, kSoccerZones)) {}

  void begin_match(Match& match, int team) override {
    begin(match, team);
    clear_overrides(match);
  }

  void after_cycle(Match& match, MetricRows& rows) override {
    collect(match);
    for (int i = 0; i < kPlayersPerTeam; ++i) {
      Pending& p = pending_[static_cast<std::size_t>(i)];
      if (!is_choice_state(p.state) && match.agent(robot(i)).trace().psi.choice_state >= 0) decide(match, robot(i), p);
    }
    if (!period_over(match)) return;
    for (int i = 0; i < kPlayersPerTeam; ++i) decide(match, robot(i), pending_[static_cast<std::size_t>(i)]);
    count_period(match, rows);
  }

  void end_match(Match& match, MetricRows& rows) override {
    clear_overrides(match);
    finish(match, rows);
  }

  Theta theta() const override {
    Theta t = start_.theta;
    for (int s = 0; s < kPsiChoiceStates; ++s) {
      const int a = table_.greedy(s);
      t.set_psi_choice(s, a == kKick ? PsiChoice::Kick : (a == kMove ? PsiChoice::Move : PsiChoice::Rule));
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
  void clear_overrides(Match& match) {
    for (int i = 0; i < kPlayersPerTeam; ++i) match.agent(robot(i)).set_psi_override(std::nullopt);
  }

  int state_of(const CycleTrace& trace) const {
    if (trace.psi.choice_state >= 0) return trace.psi.choice_state;
    return kPsiChoiceStates + first_true(owner_tests_, trace.world) * kSoccerZones + first_true(zone_tests_, trace.world);
  }

  // What ψ's own tests would choose on this cycle's inputs: the behaviour where the policy
  // has nothing yet, as the exported team (Rule there) behaves.
  static int rule_action(const AgentStack& agent) {
    const CycleTrace& t = agent.trace();
    const PsiResult rule = select_vector(t.decision.atomic, t.fields, t.world, agent.team().theta, agent.low_level().lob(), PsiChoice::Rule);
    return rule.chosen == VectorType::Kick ? kKick : kMove;
  }

  void decide(Match& match, int robot, Pending& p) {
    AgentStack& agent = match.agent(robot);
    const CycleTrace& trace = agent.trace();
    if (!match.referee().playing() || trace.world.role != Role::Player) {
      p = Pending{};  // a stoppage or the keeper: ψ's tests decide, nothing is learned
      agent.set_psi_override(std::nullopt);
      return;
    }
    const int s = state_of(trace);
    if (p.state >= 0) learn(p, s, is_choice_state(p.state));  // the decisions counted are ψ's choices
    if (!is_choice_state(s)) {
      p = {s, kPlay, 0.0};
      agent.set_psi_override(std::nullopt);
      return;
    }
    const int a = table_.choose(s, rule_action(agent), epsilon_, rng_);
    p = {s, a, 0.0};
    agent.set_psi_override(a == kKick ? PsiChoice::Kick : PsiChoice::Move);
  }

  TeamFile start_;
  std::vector<Condition> owner_tests_, zone_tests_;
};

}  // namespace

std::unique_ptr<OnlineLearner> make_psi_mdp_learner(const ExperimentConfig& experiment, const TeamFile& start) {
  return std::make_unique<PsiMdpLearner>(experiment, start);
}

}  // namespace coulomb
