#include "coulomb/world/own_goal_guard.h"

#include <algorithm>
#include <cmath>

#include "coulomb/world/field_side.h"

namespace coulomb {

bool path_enters_own_goal(const ArplWorld& world, const Vec2& from, double direction_deg) {
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  if (!own_goal.known() || own_goal.distance >= kOwnGoalGuardRange) return false;
  const Vec2 goal = polar_to_vec(own_goal.distance, own_goal.angle);
  const std::optional<FieldHalfPlane> line = field_side(world, ObjectKind::OwnGoalLine);
  // Without the line, the direction to the goal's centre stands in for the line's normal.
  const Vec2 normal = line ? line->normal : Vec2(goal.normalized());
  const double offset = line ? line->offset : normal.dot(goal);
  const Vec2 d = polar_to_vec(1.0, direction_deg);
  const double along = normal.dot(d);
  if (along <= 1e-9) return false;  // away from the line, or along it
  const double to_line = std::max(0.0, offset - normal.dot(from));
  const Vec2 crossing = from + d * (to_line / along);
  const Vec2 tangent(-normal.y(), normal.x());
  return std::abs(tangent.dot(crossing - goal)) < kOwnGoalMouthGuard;
}

bool toward_own_goal(const ArplWorld& world, double direction_deg) {
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  if (!own_goal.known() || own_goal.distance >= kOwnGoalGuardRange) return false;
  if (std::abs(normalize_deg(direction_deg - own_goal.angle)) < kOwnGoalGuardAngle) return true;
  const ArplObject& ball = world.object(ObjectKind::Ball);
  const Vec2 from = ball.known() ? polar_to_vec(ball.distance, ball.angle) : Vec2(0.0, 0.0);
  return path_enters_own_goal(world, from, direction_deg);
}

}  // namespace coulomb
