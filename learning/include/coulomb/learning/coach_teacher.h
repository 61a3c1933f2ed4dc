#pragma once
// The teacher of the supervised learner (thesis §4.1): the coach sees the ground truth in
// simulation and says where each field player should be heading, as a target for F_move in
// the player's own frame. Its rules, on true positions in the team frame:
//   - the robot holding the ball: toward the centre of the opponent goal;
//   - the team's field player nearest a ball it does not hold: toward where the ball will be
//     (lead of distance / 2.5 m/s, at most 1 s), from behind it (0.5 m on the goal side of the
//     ball is avoided: a robot goal-side of the ball aims 0.6 m behind it);
//   - the others: with the ball ours, 2.5 m ahead of the ball and 3 m to its side (sides by
//     robot number); otherwise on the line from our goal to the ball, 40 % of the way.
// The target's length is speed_saturation * min(1, distance / 1 m): full speed far from the
// point, slowing on arrival, through the same speed law ψ applies to |F_T|.
#include <optional>

#include "coulomb/core/angle.h"
#include "coulomb/env/match.h"

namespace coulomb {

struct TeacherTarget {
  Vec2 vector{0.0, 0.0};  // agent frame, the units of F_move
  Vec2 point{0.0, 0.0};   // team frame, where the teacher sends the robot
};

// nullopt for goalies and outside play (the referee's Stop, set pieces).
std::optional<TeacherTarget> coach_target(const Match& match, int robot, double speed_saturation);

}  // namespace coulomb
