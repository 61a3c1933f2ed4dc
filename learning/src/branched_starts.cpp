#include "coulomb/learning/branched_starts.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "coulomb/core/splitmix.h"
#include "coulomb/learning/online_learner.h"
#include "coulomb/learning/primary_reinforcement.h"

namespace coulomb {

double start_reward(StartReward reward, Match& branch, int team, int horizon_cycles) {
  PrimaryReinforcement primary;
  primary.begin(branch, team);
  const auto goals = [&] {
    const auto& g = branch.referee().stats().goals;
    return g[static_cast<std::size_t>(team)] - g[static_cast<std::size_t>(1 - team)];
  };
  const int goals_before = goals();
  double value = 0.0;
  for (int i = 0; i < horizon_cycles && branch.step(); ++i)
    if (reward == StartReward::Primary) value += primary.collect(branch);
  return reward == StartReward::Primary ? value : goals() - goals_before;
}

StartPool::StartPool(const MatchConfig& origin, int team, int count, double horizon_seconds, std::uint64_t draw_seed)
    : team_(team), draw_seed_(draw_seed) {
  if (count < 1) throw std::invalid_argument("a start pool needs at least one start");
  MatchConfig config = origin;
  config.log_path.clear();
  Match m(config);
  horizon_cycles_ = std::max(1, static_cast<int>(std::lround(horizon_seconds / config.scene.control_period())));
  // A start plays its whole horizon in one half: one that ran into the half-time set-up or the
  // end would score the referee's clock, not the candidate.
  const double half = 0.5 * m.length(), last = m.length() - horizon_seconds;
  const auto whole_horizon_left = [&](double t) { return t <= half - horizon_seconds || (t > half && t <= last); };
  // Reservoir sampling (Algorithm R) over the in-play cycles, in one pass of the match: every
  // such cycle ends up a start with the same chance, and a start is branched when it is drawn.
  std::mt19937_64 rng(splitmix64(draw_seed ^ 0x57a27ULL));
  std::vector<std::pair<std::int64_t, std::unique_ptr<Match>>> reservoir;
  std::uint64_t seen = 0;
  do {
    if (!m.frame().playing || !whole_horizon_left(m.simulation().time())) continue;
    if (reservoir.size() < static_cast<std::size_t>(count)) {
      reservoir.emplace_back(m.cycles(), m.branch());
    } else {
      const std::uint64_t j = std::uniform_int_distribution<std::uint64_t>(0, seen)(rng);
      if (j < static_cast<std::uint64_t>(count)) reservoir[static_cast<std::size_t>(j)] = {m.cycles(), m.branch()};
    }
    ++seen;
  } while (m.step());
  if (reservoir.size() < static_cast<std::size_t>(count))
    throw std::runtime_error("the origin match (seed " + std::to_string(origin.seed) + ") has " + std::to_string(seen) +
                             " cycles in play, fewer than the " + std::to_string(count) + " starts asked for");
  std::sort(reservoir.begin(), reservoir.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [at, branch] : reservoir) {
    cycles_.push_back(at);
    starts_.push_back(std::move(branch));
  }
}

double StartPool::play(int k, const Theta& theta, StartReward reward) const {
  BranchOptions options;
  options.noise_seed = splitmix64(splitmix64(draw_seed_ ^ 0xb2a9cULL) ^ static_cast<std::uint64_t>(k));
  std::unique_ptr<Match> branch = starts_.at(static_cast<std::size_t>(k))->branch(options);
  set_team_theta(*branch, team_, theta);
  return start_reward(reward, *branch, team_, horizon_cycles_);
}

}  // namespace coulomb
