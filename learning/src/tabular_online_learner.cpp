#include "tabular_online_learner.h"

#include "coulomb/learning/learner_state.h"

namespace coulomb {

TabularOnlineLearner::TabularOnlineLearner(const ExperimentConfig& e, TabularSpace space)
    : table_(std::move(space), e.method == "q-learning", e.option("gamma"), e.option("alpha"), e.option("min_visits")),
      epsilon_(e.option("epsilon")),
      rng_(e.seed),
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
  if (!counted) return;
  ++stats_.decisions;
  stats_.reward += p.reward;
}

}  // namespace coulomb
