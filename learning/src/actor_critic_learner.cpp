#include "coulomb/learning/actor_critic_learner.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "coulomb/learning/critic.h"
#include "coulomb/learning/learner_state.h"
#include "coulomb/learning/primary_reinforcement.h"
#include "coulomb/learning/theta_search_space.h"

namespace coulomb {
namespace {

class ActorCriticLearner final : public OnlineLearner {
 public:
  ActorCriticLearner(const ExperimentConfig& e, const TeamFile& start)
      : space_(start.theta, e.include),
        period_(e.option("period")),
        gamma_(e.option("gamma")),
        lambda_(e.option("lambda")),
        critic_rate_(e.option("critic_rate")),
        actor_rate_(e.option("actor_rate")),
        sigma_(e.option("sigma")),
        critic_(kTeamFeatureCount, static_cast<int>(e.option("hidden")), e.seed),
        rng_(e.seed + 1),
        mu_(space_.size(), 0.0),
        epsilon_(space_.size(), 0.0),
        trace_(space_.size(), 0.0) {}

  std::vector<std::string> metric_names() const override {
    return {"seconds", "reward", "value", "td_error", "mean_shift"};
  }
  std::size_t signal_metric() const override { return 3; }  // the critic's TD error

  void begin_match(Match& match, int team) override {
    team_ = team;
    reinforcement_.begin(match, team);
    state_ = features(match);
    reward_ = 0.0;
    period_started_ = match.simulation().time();
    std::fill(trace_.begin(), trace_.end(), 0.0);
    critic_.reset_traces();
    explore(match);
  }

  void after_cycle(Match& match, MetricRows& rows) override {
    reward_ += reinforcement_.collect(match);
    if (match.simulation().time() - period_started_ >= period_) step(match, rows, false);
  }

  void end_match(Match& match, MetricRows& rows) override {
    step(match, rows, true);
    set_team_theta(match, team_, space_.to_theta(mu_));
  }

  Theta theta() const override { return space_.to_theta(mu_); }

  std::string save() const override {
    LearnerState s;
    s.put("mu", mu_);
    s.put("critic", critic_.weights());
    s.put("rng", rng_);
    s.put("updates", static_cast<double>(updates_));
    return s.text();
  }

  void load(const std::string& text, const std::string& source) override {
    const LearnerState s = LearnerState::parse(text, source);
    mu_ = s.get("mu", static_cast<long>(space_.size()));
    critic_.set_weights(s.get("critic", static_cast<long>(critic_.weights().size())));
    s.get("rng", rng_);
    updates_ = static_cast<long>(s.get_one("updates"));
  }

 private:
  std::vector<double> features(const Match& match) const {
    const TeamFeatures f = team_features(match, team_);
    return {f.begin(), f.end()};
  }

  // Draws the period's exploration and puts μ + σ ε on the field.
  void explore(Match& match) {
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (double& x : epsilon_) x = gauss(rng_);
    std::vector<double> z(space_.size());
    for (std::size_t k = 0; k < z.size(); ++k) z[k] = mu_[k] + sigma_ * epsilon_[k];
    set_team_theta(match, team_, space_.to_theta(z));
  }

  void step(Match& match, MetricRows& rows, bool terminal) {
    const std::vector<double> next = features(match);
    const double value = critic_.value(state_);
    const double delta = critic_.td_update(state_, reward_, next, terminal, gamma_, lambda_, critic_rate_);
    ++updates_;
    if (!std::isfinite(delta) || !std::isfinite(value))
      throw LearningDiverged("update " + std::to_string(updates_) + ": the critic's TD error is not finite");
    const auto [lo, hi] = space_.bounds();
    double shift = 0.0;
    for (std::size_t k = 0; k < mu_.size(); ++k) {
      trace_[k] = gamma_ * lambda_ * trace_[k] + epsilon_[k] / sigma_;
      const double before = mu_[k];
      mu_[k] = std::clamp(mu_[k] + actor_rate_ * delta * trace_[k], lo[k], hi[k]);
      shift += std::abs(mu_[k] - before);
    }
    rows.push_back({match.simulation().time(), reward_, value, delta, shift / static_cast<double>(mu_.size())});
    state_ = next;
    reward_ = 0.0;
    period_started_ = match.simulation().time();
    if (!terminal) explore(match);
  }

  ThetaSearchSpace space_;
  double period_, gamma_, lambda_, critic_rate_, actor_rate_, sigma_;
  Critic critic_;
  std::mt19937_64 rng_;
  std::vector<double> mu_, epsilon_, trace_;
  PrimaryReinforcement reinforcement_;
  std::vector<double> state_;
  double reward_{0.0};
  double period_started_{0.0};
  long updates_{0};
  int team_{0};
};

}  // namespace

std::unique_ptr<OnlineLearner> make_actor_critic_learner(const ExperimentConfig& experiment, const TeamFile& start) {
  return std::make_unique<ActorCriticLearner>(experiment, start);
}

}  // namespace coulomb
