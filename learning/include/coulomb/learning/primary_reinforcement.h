#pragma once
// The environment's primary reinforcement for a team (thesis fig. 4.2), from the ground truth:
//   +1 for a goal scored, -1 for a goal conceded,
//   +0.1 when possession passes to the team, -0.1 when it passes to the opponents (possession
//   is the team whose handler held the ball last: a ball that runs free changes nothing),
//   +0.1 * the ball's progress toward the opponent goal, in half field lengths, during play.
// And the state vector the critic sees (team frame, so it holds after the change of ends).
#include <array>

#include "coulomb/env/match.h"

namespace coulomb {

constexpr double kGoalReward = 1.0;
constexpr double kPossessionReward = 0.1;
constexpr double kProgressReward = 0.1;

class PrimaryReinforcement {
 public:
  PrimaryReinforcement() = default;
  void begin(const Match& match, int team);
  // The reinforcement since the previous call (or begin).
  double collect(const Match& match);

 private:
  int team_{0};
  int goals_for_{0}, goals_against_{0};
  int possession_{-1};  // the team whose handler held the ball last, -1 before anyone did
  double ball_x_{0.0};  // team frame
  bool playing_{false};
};

// ball x, y (team frame, in half field sizes), ball velocity / 5 m/s, possession one-hot
// (ours, theirs, nobody), distances of our and their nearest robot to the ball / 10 m.
constexpr int kTeamFeatureCount = 9;
using TeamFeatures = std::array<double, kTeamFeatureCount>;
TeamFeatures team_features(const Match& match, int team);

// The team's holder of the ball (-1 if the ball is free or the other team's).
int team_holder(const Match& match, int team);

}  // namespace coulomb
