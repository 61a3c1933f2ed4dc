#include "tabular_online_learner.h"

#include <algorithm>

#include "coulomb/learning/learner_state.h"

namespace coulomb {
namespace {

// The restarts a stoppage leads to, each taken by one side (a dropped ball by neither).
constexpr std::array<SetPiece, 6> kSidedRestarts{SetPiece::KickOff, SetPiece::FreeKick, SetPiece::GoalKick,
                                                 SetPiece::ThrowIn, SetPiece::Corner,   SetPiece::Penalty};
constexpr int kStoppageStates = 2 * static_cast<int>(kSidedRestarts.size()) + 1;

const char* restart_name(SetPiece p) {
  switch (p) {
    case SetPiece::KickOff: return "KickOff";
    case SetPiece::FreeKick: return "FreeKick";
    case SetPiece::GoalKick: return "GoalKick";
    case SetPiece::ThrowIn: return "ThrowIn";
    case SetPiece::Corner: return "Corner";
    case SetPiece::Penalty: return "Penalty";
    default: return "DroppedBall";
  }
}

TabularSpace with_stoppages(TabularSpace space) {
  const int first = static_cast<int>(space.state_names.size());
  const int restart = static_cast<int>(space.action_names.size());
  for (SetPiece p : kSidedRestarts)
    for (const char* side : {"Ours", "Theirs"}) space.state_names.push_back(std::string("Stoppage.") + restart_name(p) + "." + side);
  space.state_names.push_back("Stoppage.DroppedBall");
  space.action_names.push_back("Restart");
  space.available = [in_play = space.available, first, restart](int s, int a) {
    return s >= first ? a == restart : a != restart && in_play(s, a);
  };
  return space;
}

}  // namespace

TabularOnlineLearner::TabularOnlineLearner(const ExperimentConfig& e, TabularSpace in_play)
    : table_(with_stoppages(in_play), e.method == "q-learning", e.option("gamma"), e.option("alpha"), e.option("min_visits")),
      epsilon_(e.option("epsilon")),
      rng_(e.seed),
      first_stoppage_(static_cast<int>(in_play.state_names.size())),
      restart_(static_cast<int>(in_play.action_names.size())),
      period_(e.option("period")) {}

std::vector<std::string> TabularOnlineLearner::metric_names() const {
  return {"seconds", "decisions", "mean_reward", table_.q_learning() ? "mean_abs_td_error" : "visited_state_actions",
          "policy_states"};
}

std::string TabularOnlineLearner::save() const {
  LearnerState s;
  table_.save(s);
  s.put("rng", rng_);
  return s.text();
}

void TabularOnlineLearner::load(const std::string& text, const std::string& source) {
  const LearnerState s = LearnerState::parse(text, source);
  table_.load(s, source);
  s.get("rng", rng_);
}

void TabularOnlineLearner::begin(Match& match, int team) {
  team_ = team;
  reinforcement_.begin(match, team);
  for (Pending& p : pending_) p = Pending{};
  period_started_ = match.simulation().time();
  periods_ = 0;
  stats_ = {};
}

void TabularOnlineLearner::collect(Match& match) {
  const double r = reinforcement_.collect(match);
  for (Pending& p : pending_)
    if (p.state >= 0) p.reward += r;
}

bool TabularOnlineLearner::period_over(const Match& match) {
  if (match.simulation().time() - period_started_ < period_) return false;
  period_started_ = match.simulation().time();
  return true;
}

void TabularOnlineLearner::count_period(const Match& match, MetricRows& rows) {
  if (++periods_ % 20 != 0) return;
  rows.push_back(table_.metrics_row(match.simulation().time(), stats_));
  stats_ = {};
}

void TabularOnlineLearner::finish(const Match& match, MetricRows& rows) {
  for (const Pending& p : pending_)
    if (p.state >= 0) learn(p, table_.end(), false);
  table_.solve();
  rows.push_back(table_.metrics_row(match.simulation().time(), stats_));
  stats_ = {};
}

void TabularOnlineLearner::learn(const Pending& p, int next, bool counted) {
  const double abs_td = table_.learn(p.state, p.action, p.reward, next);
  if (table_.q_learning()) {
    stats_.abs_td += abs_td;
    ++stats_.td_updates;
  }
  if (!counted || is_stoppage(p.state)) return;
  ++stats_.decisions;
  stats_.reward += p.reward;
}

int TabularOnlineLearner::stoppage_state(const Match& match) const {
  const Referee& referee = match.referee();
  const auto it = std::find(kSidedRestarts.begin(), kSidedRestarts.end(), referee.set_piece());
  if (it == kSidedRestarts.end() || referee.set_piece_team() < 0) return first_stoppage_ + kStoppageStates - 1;
  return first_stoppage_ + 2 * static_cast<int>(it - kSidedRestarts.begin()) + (referee.set_piece_team() == team_ ? 0 : 1);
}

void TabularOnlineLearner::stop(Pending& p, const Match& match, bool counted) {
  const int s = stoppage_state(match);
  // The same stoppage goes on; one that becomes another without play (half time during a
  // set-up) is a step of the chain too.
  if (s == p.state && !p.resumed) return;
  if (p.state >= 0) learn(p, s, counted);
  p = {s, restart_, 0.0};
}

}  // namespace coulomb
