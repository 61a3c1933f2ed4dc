#include "coulomb/world/own_goal_guard.h"

#include <algorithm>
#include <cmath>

#include "coulomb/world/field_side.h"

namespace coulomb {

bool path_enters_own_goal(const ArplWorld& world, const Vec2& from, double direction_deg, double range) {
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  if (!own_goal.known() || own_goal.distance >= range) return false;
  const Vec2 goal = polar_to_vec(own_goal.distance, own_goal.angle);
  // The goal line is perpendicular to the field's axis through the goal's centre. The axis
  // from the centre mark (or the opponent goal) gives its normal to a degree even beside the
  // line, where the line's own nearest point is noise: at 0.2 m, 5 cm of noise turn its normal
  // 15° (seen: a clearance along the "line" went 17° into the net). Without either, the line's
  // nearest point, and without that the direction to the goal's centre.
  const ArplObject& centre = world.object(ObjectKind::CenterMark);
  const ArplObject& opp_goal = world.object(ObjectKind::OppGoal);
  Vec2 normal = goal.normalized();
  if (centre.known()) normal = (goal - polar_to_vec(centre.distance, centre.angle)).normalized();
  else if (opp_goal.known()) normal = (goal - polar_to_vec(opp_goal.distance, opp_goal.angle)).normalized();
  else if (const std::optional<FieldHalfPlane> line = field_side(world, ObjectKind::OwnGoalLine)) normal = line->normal;
  const double offset = normal.dot(goal);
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
  if (!own_goal.known()) return false;
  if (own_goal.distance < kOwnGoalGuardRange && std::abs(normalize_deg(direction_deg - own_goal.angle)) < kOwnGoalGuardAngle)
    return true;
  const ArplObject& ball = world.object(ObjectKind::Ball);
  const Vec2 from = ball.known() ? polar_to_vec(ball.distance, ball.angle) : Vec2(0.0, 0.0);
  return path_enters_own_goal(world, from, direction_deg, kOwnGoalPathRange);
}

}  // namespace coulomb
