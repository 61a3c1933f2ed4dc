#pragma once
// The teacher of the supervised learner (thesis §4.1): the coach sees the ground truth in
// simulation and corrects how a field player carries out the Local decision the tree chose,
// as a target for F_move in the player's own frame. It teaches only decisions whose intent it
// can state from the truth (team frame, true positions):
//   - ball-winning decisions (GotoBall, Intercept): toward where the ball will be (lead of
//     distance / 2.5 m/s, at most 1 s), from behind it: a robot goal-side of the ball aims
//     0.6 m behind it;
//   - ball-carrying decisions (Dribble, GotoGoal) of the robot holding the ball: toward the
//     centre of the opponent goal.
// Positional decisions (support, marking, keeping, set pieces) are the tree's virtual points
// and lines: the coach does not second-guess them. The target's length is
// speed_saturation * min(1, distance / 1 m): through the speed law ψ applies to |F_T|,
// tanh(1) ≈ 76 % of top speed far from the point (less with the ball), slowing on arrival.
#include <cstdint>
#include <optional>
#include <string>

#include "coulomb/core/angle.h"
#include "coulomb/env/match.h"

namespace coulomb {

struct TeacherTarget {
  Vec2 vector{0.0, 0.0};  // agent frame, the units of F_move
  Vec2 point{0.0, 0.0};   // team frame, where the teacher sends the robot
};

enum class TeacherIntent : std::uint8_t { None, WinBall, CarryBall };
TeacherIntent intent_of_local(const std::string& local);

// nullopt for goalies, outside play, and decisions the coach does not teach.
std::optional<TeacherTarget> coach_target(const Match& match, int robot, TeacherIntent intent, double speed_saturation);

}  // namespace coulomb
