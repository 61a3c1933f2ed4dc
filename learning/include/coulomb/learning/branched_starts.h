#pragma once
// Training starts sampled from recorded play (issue 12): a match between the starting team and
// an opponent is played once, and branched (Match::branch: MuJoCo's data, every agent stack,
// every generator) at cycles drawn uniformly from its in-play cycles. A candidate θ is scored
// by putting it on the starting team's robots in each branch and playing a short horizon: the
// kick-off line-up and the set-up time that fill most of a short match are skipped, and every
// candidate of a generation is scored on the very same states and noise (common random numbers).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coulomb/env/match.h"
#include "coulomb/learning/experiment.h"

namespace coulomb {

// What a branch's play is worth to the team that was given the candidate θ.
double start_reward(StartReward reward, Match& branch, int team, int horizon_cycles);

class StartPool {
 public:
  // Plays `origin` to its end and keeps `count` branches, at cycles drawn (with `draw_seed`)
  // uniformly from the in-play cycles that leave a whole horizon before half-time or the end. `team` is the
  // side whose θ candidates replace. Throws std::runtime_error if the origin has too little play.
  StartPool(const MatchConfig& origin, int team, int count, double horizon_seconds, std::uint64_t draw_seed);

  int size() const { return static_cast<int>(starts_.size()); }
  std::int64_t cycle(int k) const { return cycles_[static_cast<std::size_t>(k)]; }
  // Start k played for the horizon with θ on the team's robots, on noise of its own that is
  // the same for every θ.
  double play(int k, const Theta& theta, StartReward reward) const;

 private:
  int team_{0};
  int horizon_cycles_{0};
  std::uint64_t draw_seed_{0};
  std::vector<std::unique_ptr<Match>> starts_;
  std::vector<std::int64_t> cycles_;
};

}  // namespace coulomb
