#pragma once
// Nobody plays the ball toward the own goal. A kick direction is refused when it lies within
// kOwnGoalGuardAngle of the own goal while that goal is nearer than kOwnGoalGuardRange, or when
// the ball's path from where it lies crosses the own goal line inside the mouth (near the goal
// the cone's angle says little: a ball on the line goes in with any kick that has a component
// into the goal). ψ refuses such kicks, the low level does not run such a ball in, and the
// World Model never offers a pass that way.
#include "coulomb/core/angle.h"
#include "coulomb/protocol/arpl_world.h"

namespace coulomb {

constexpr double kOwnGoalGuardRange = 9.0;   // m: the cone's reach
// m: the path test's reach, a hard kick's (seen: a shot turned round by an opponent's
// repulsion went 11.5 m into the kicker's own net at 7.8 m/s).
constexpr double kOwnGoalPathRange = 20.0;
constexpr double kOwnGoalGuardAngle = 35.0;  // degrees either side of the own goal
// m either side of the goal's centre: the MSL mouth (2 m) with a post and a ball to spare.
constexpr double kOwnGoalMouthGuard = 1.5;

// The ball's path from `from` (agent frame) along `direction_deg` enters the own goal's mouth,
// that goal nearer than `range` (a robot's push reaches less far than a kick). The World Model
// puts an own goal out of the camera's range where the opponent goal mirrors it.
bool path_enters_own_goal(const ArplWorld& world, const Vec2& from, double direction_deg,
                          double range = kOwnGoalGuardRange);

// A kick from the ball (or from the agent, the ball unseen) along `direction_deg` plays toward
// the own goal.
bool toward_own_goal(const ArplWorld& world, double direction_deg);

}  // namespace coulomb
