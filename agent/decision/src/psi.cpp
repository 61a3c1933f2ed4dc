#include "coulomb/decision/psi.h"

#include "coulomb/world/field_side.h"
#include "coulomb/world/own_goal_guard.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace coulomb {
namespace {

constexpr double kPassAimAngle = 12.0;       // degrees: a kick this near the virtual point is a pass
constexpr double kClearanceRange = 3.0;      // m from the own goal ...
constexpr double kClearanceBehind = 110.0;   // ... with it this far behind: clear straight ahead
constexpr double kWideStep = 5.0;            // degrees between the directions tried for a wide clearance
constexpr double kSweepGuardRange = 4.0;     // m from the own goal within which a turn with the ball is checked
constexpr double kCarryGuard = 2.0;          // m carried from which ψ's tests decide, not a learned choice (psi_choice.h)
// A clearance at full power into a robot this near deflects anywhere, seen twice into the own
// net off a teammate crossing 1-2 m ahead of the keeper: it goes over that robot or not at all.
constexpr double kClearanceBlockRange = 3.0;  // m, robot centres
constexpr double kClearanceBlockWidth = 0.5;  // m either side of the ball's line: a robot's radius, the ball's, a margin
constexpr double kClearanceLandBeyond = 3.0;  // m past the robot the lob may come down

// Kick power whose rolling ball still has `speed` after `distance` metres.
double power_to_arrive(double speed, double distance, const KickerModel& lob) {
  return std::min(1.0, std::sqrt(speed * speed + 2.0 * lob.ball_deceleration * distance) / lob.max_speed);
}

int cone_blocker(const ArplWorld& world, double direction_deg, double half_angle, double clearance) {
  for (ObjectKind kind : {ObjectKind::Opponent, ObjectKind::Obstacle}) {
    for (int i = 0; i < slot_count(kind); ++i) {
      const ArplObject& o = world.object(kind, i);
      if (!o.known() || o.distance > clearance) continue;
      if (std::abs(normalize_deg(o.angle - direction_deg)) <= half_angle) return slot_of(kind, i);
    }
  }
  return -1;
}

// A shot at the opponent goal blocked by an opponent: the flattest lob over it, if one exists.
std::optional<LobShot> lob_over(const ArplWorld& world, double direction_deg, int blocker, const KickerModel& limits) {
  if (kind_of_slot(blocker) != ObjectKind::Opponent) return std::nullopt;
  const ArplObject& goal = world.object(ObjectKind::OppGoal);
  if (!goal.known() || goal.distance < 1.0) return std::nullopt;
  // Aimed between the posts (a 2 m mouth), with a few degrees for the keeper's side.
  const double mouth_half_angle = rad_to_deg(std::atan2(1.0, goal.distance)) + 3.0;
  if (std::abs(normalize_deg(direction_deg - goal.angle)) > mouth_half_angle) return std::nullopt;
  LobGeometry g;
  g.blocker_distance = world.objects[static_cast<std::size_t>(blocker)].distance;
  g.target_distance = goal.distance;
  return plan_lob(g, limits);
}

// The direction nearest `direction_deg` (either way, in 5° steps, or only turning the way
// `only_sign` says) that does not play toward the own goal; none if every direction does.
std::optional<double> nearest_safe_direction(const ArplWorld& world, double direction_deg, double only_sign = 0.0) {
  for (double turn = kWideStep; turn <= 180.0; turn += kWideStep)
    for (double sign : {1.0, -1.0}) {
      if (only_sign * sign < 0.0) continue;
      const double candidate = normalize_deg(direction_deg + sign * turn);
      if (!toward_own_goal(world, candidate)) return candidate;
    }
  return std::nullopt;
}

// Turning with the ball from straight ahead to `direction_deg` (the short way) points it, on
// the way, toward the own goal: a robot turning with the ball in front of its goal swept it in.
bool turn_sweeps_own_goal(const ArplWorld& world, double direction_deg) {
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  if (!own_goal.known() || own_goal.distance >= kSweepGuardRange) return false;
  const double sign = direction_deg < 0.0 ? -1.0 : 1.0;
  for (double turn = kWideStep; turn < std::abs(direction_deg); turn += kWideStep)
    if (toward_own_goal(world, sign * turn)) return true;
  return false;
}

// The nearest robot of either team, within kClearanceBlockRange, whose body the ball's line
// straight ahead would hit; -1 when the way is clear.
int clearance_blocker(const ArplWorld& world) {
  int nearest = -1;
  double nearest_distance = kClearanceBlockRange;
  for (ObjectKind kind : {ObjectKind::Teammate, ObjectKind::Opponent, ObjectKind::Obstacle}) {
    for (int i = 0; i < slot_count(kind); ++i) {
      const ArplObject& o = world.object(kind, i);
      if (!o.known() || o.distance >= nearest_distance) continue;
      const Vec2 at = polar_to_vec(o.distance, o.angle);
      if (at.x() <= 0.0 || std::abs(at.y()) > kClearanceBlockWidth) continue;
      nearest = slot_of(kind, i);
      nearest_distance = o.distance;
    }
  }
  return nearest;
}

// A clearance straight ahead at full power: flat when nothing is in the way, lobbed over the
// nearest robot that is, none when no lob clears it (the robot then aims as for any kick).
std::optional<PsiResult> clear_straight_ahead(const ArplWorld& world, const Vec2& kick, const KickerModel& lob) {
  PsiResult r;
  r.chosen = VectorType::Kick;
  r.decision_vector = Vec2(std::max(kick.norm(), 1.0), 0.0);
  r.kick_power = 1.0;
  r.kick = true;
  r.reason = PsiReason::Clearance;
  r.blocking_slot = clearance_blocker(world);
  if (r.blocking_slot < 0) return r;
  LobGeometry g;
  g.blocker_distance = world.objects[static_cast<std::size_t>(r.blocking_slot)].distance;
  g.target_distance = g.blocker_distance + kClearanceLandBeyond;
  g.under_bar = 10.0;  // no bar to come under: only the robot to clear
  const std::optional<LobShot> over = plan_lob(g, lob);
  if (!over) return std::nullopt;
  r.kick_power = std::min(1.0, over->speed / lob.max_speed);
  r.kick_elevation_deg = over->elevation_deg;
  return r;
}

// A clearance no lob clears: not kicked at all (a flat kick at a robot right ahead is the
// deflection the clearance rule exists to avoid); the robot keeps the ball and moves on F_move.
PsiResult held_for_a_blocked_clearance(PsiResult r) {
  r.chosen = VectorType::Move;
  r.kick = false;
  r.reason = PsiReason::ConeBlocked;
  return r;
}

bool aimed_into_opp_goal(const ArplWorld& world, double direction_deg) {
  const ArplObject& goal = world.object(ObjectKind::OppGoal);
  return goal.known() && goal.distance > 0.0 &&
         std::abs(normalize_deg(direction_deg - goal.angle)) < rad_to_deg(std::atan(kGoalMouthHalf / goal.distance));
}

bool aimed_at_virtual_point(const ArplWorld& world, double direction_deg) {
  const ArplObject& point = world.object(ObjectKind::VirtualPoint);
  return point.known() && std::abs(normalize_deg(direction_deg - point.angle)) < kPassAimAngle;
}

// 0, 1 or 2: within `first`, within `second`, farther or unseen.
int fuzzy_band(const ArplObject& o, FuzzyDistance first, FuzzyDistance second) {
  if (!o.known()) return 2;
  return o.fuzzy <= first ? 0 : (o.fuzzy <= second ? 1 : 2);
}

}  // namespace

int psi_state_of(AtomicDecision atomic, const FieldSet& fields, const ArplWorld& world, const Theta& theta) {
  if (atomic != AtomicDecision::MoveNKick && atomic != AtomicDecision::Kick) return -1;
  if (world.owner != BallOwner::Me || world.role != Role::Player) return -1;
  // Near the own goal the guards below decide (clearances, no turn past the goal): never learned.
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  if (own_goal.known() && own_goal.distance < kSweepGuardRange) return -1;
  if (world.carried >= kCarryGuard) return -1;
  const Vec2& kick = fields[static_cast<int>(VectorType::Kick)].vector;
  if (kick.norm() == 0.0) return -1;
  const double direction = vec_angle_deg(kick);
  if (toward_own_goal(world, direction)) return -1;
  PsiChoiceComponents c;
  c.goal = fuzzy_band(world.object(ObjectKind::OppGoal), FuzzyDistance::Middle, FuzzyDistance::SoFar);
  c.aim = aimed_into_opp_goal(world, direction) ? 0 : (aimed_at_virtual_point(world, direction) ? 1 : 2);
  c.cone = cone_blocker(world, direction, theta.psi(PsiParam::ConeHalfAngle), theta.psi(PsiParam::ConeClearance)) >= 0 ? 1 : 0;
  int nearest = -1;
  for (int i = 0; i < slot_count(ObjectKind::Opponent); ++i) {
    const ArplObject& o = world.object(ObjectKind::Opponent, i);
    if (o.known() && (nearest < 0 || o.distance < world.object(ObjectKind::Opponent, nearest).distance)) nearest = i;
  }
  c.pressure = nearest < 0 ? 2 : fuzzy_band(world.object(ObjectKind::Opponent, nearest), FuzzyDistance::SoNear, FuzzyDistance::Near);
  return psi_choice_state(c);
}

PsiResult select_vector(AtomicDecision atomic, const FieldSet& fields, const ArplWorld& world, const Theta& theta,
                        const KickerModel& lob) {
  PsiResult r;
  const Vec2& move = fields[static_cast<int>(VectorType::Move)].vector;
  const Vec2& kick = fields[static_cast<int>(VectorType::Kick)].vector;
  r.decision_vector = move;
  switch (atomic) {
    case AtomicDecision::Stop:
      r.decision_vector.setZero();
      r.reason = PsiReason::Stopped;
      return r;
    case AtomicDecision::Move:
    case AtomicDecision::MoveNHandleOn:
    case AtomicDecision::Rotate:
    case AtomicDecision::Count:
      r.reason = PsiReason::AtomicMovesOnly;
      return r;
    case AtomicDecision::MoveNKick:
    case AtomicDecision::Kick:
      break;
  }
  if (world.owner != BallOwner::Me) {
    r.reason = PsiReason::BallNotHeld;
    return r;
  }
  r.choice_state = psi_state_of(atomic, fields, world, theta);
  if (r.choice_state >= 0) r.choice = theta.psi_choice(r.choice_state);
  if (r.choice == PsiChoice::Move) {
    r.reason = PsiReason::LearnedMove;
    return r;
  }
  const bool learned_kick = r.choice == PsiChoice::Kick;
  if (atomic == AtomicDecision::MoveNKick && !learned_kick && kick.norm() < theta.psi(PsiParam::KickRatio) * move.norm()) {
    r.reason = PsiReason::MoveDominates;
    return r;
  }
  const double direction = vec_angle_deg(kick);
  // Never play the ball toward the own goal (keeper and defenders clear to the side or forward).
  // Near the own goal with the goal behind: clear at once, straight ahead and hard. Turning
  // with the ball there to aim sweeps it into the own net.
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  const ArplObject& ball = world.object(ObjectKind::Ball);
  const Vec2 ball_at = ball.known() ? polar_to_vec(ball.distance, ball.angle) : Vec2(0.0, 0.0);
  if (atomic == AtomicDecision::Kick && own_goal.known() && own_goal.distance < kClearanceRange &&
      std::abs(own_goal.angle) > kClearanceBehind && !path_enters_own_goal(world, ball_at, 0.0)) {
    if (const std::optional<PsiResult> cleared = clear_straight_ahead(world, kick, lob)) return *cleared;
    return held_for_a_blocked_clearance(r);
  }
  if (toward_own_goal(world, direction)) {
    // Cleared to the side instead: turning with the ball to the nearest safe direction.
    const std::optional<double> wide = nearest_safe_direction(world, direction);
    if (!wide) {
      r.reason = PsiReason::TowardOwnGoal;
      return r;
    }
    r.chosen = VectorType::Kick;
    r.decision_vector = polar_to_vec(std::max(kick.norm(), 1.0), *wide);
    r.kick_power = std::min(1.0, std::max(kick.norm(), 1.0) / theta.psi(PsiParam::KickFull));
    r.kick = std::abs(*wide) <= theta.psi(PsiParam::AimTolerance);
    r.reason = r.kick ? PsiReason::ClearedWide : PsiReason::Aiming;
    return r;
  }
  if (std::abs(direction) > theta.psi(PsiParam::AimTolerance) && turn_sweeps_own_goal(world, direction)) {
    // Near the own goal the ball is not turned past it: cleared straight ahead if that is safe,
    // else turned the other way, away from the goal, to the nearest safe direction.
    if (!toward_own_goal(world, 0.0)) {
      if (const std::optional<PsiResult> cleared = clear_straight_ahead(world, kick, lob)) return *cleared;
      return held_for_a_blocked_clearance(r);
    }
    r.chosen = VectorType::Kick;
    r.kick_power = 1.0;
    const std::optional<double> away = nearest_safe_direction(world, 0.0, direction < 0.0 ? 1.0 : -1.0);
    if (!away) {
      r.reason = PsiReason::TowardOwnGoal;
      return r;
    }
    r.decision_vector = polar_to_vec(std::max(kick.norm(), 1.0), *away);
    r.reason = PsiReason::Aiming;
    return r;
  }
  r.blocking_slot = cone_blocker(world, direction, theta.psi(PsiParam::ConeHalfAngle), theta.psi(PsiParam::ConeClearance));
  if (kick.norm() == 0.0) {
    r.reason = PsiReason::ConeBlocked;
    return r;
  }
  const std::optional<LobShot> shot =
      r.blocking_slot >= 0 ? lob_over(world, direction, r.blocking_slot, lob) : std::optional<LobShot>{};
  if (r.blocking_slot >= 0 && !shot && !learned_kick) {
    r.reason = PsiReason::ConeBlocked;
    return r;
  }
  if (shot) {
    r.chosen = VectorType::Kick;
    r.decision_vector = kick;
    r.kick_power = std::min(1.0, shot->speed / lob.max_speed);
    r.kick_elevation_deg = shot->elevation_deg;
    r.kick = std::abs(direction) <= theta.psi(PsiParam::AimTolerance);
    r.reason = r.kick ? PsiReason::LobChosen : PsiReason::Aiming;
    return r;
  }
  r.chosen = VectorType::Kick;
  r.decision_vector = kick;
  r.kick_power = std::min(1.0, kick.norm() / theta.psi(PsiParam::KickFull));
  // A kick at the tree's virtual point (a pass) arrives there at the receiving speed: the
  // field's 1/r² would make the longest passes the weakest, and the point's saturated pull
  // (FieldModel::virtual_point_reach) kicked every pass at 6 m/s, past its receiver.
  if (aimed_at_virtual_point(world, direction)) {
    r.kick_power = power_to_arrive(lob.pass_arrival_speed, world.object(ObjectKind::VirtualPoint).distance, lob);
  }
  // A kick into the goal mouth (a shot) arrives at the line hard enough to beat a keeper: with
  // power from 1/r², the farther the shot, the softer it was (1-3 m/s from 5-9 m).
  if (aimed_into_opp_goal(world, direction)) {
    r.kick_power = std::max(r.kick_power, power_to_arrive(lob.shot_arrival_speed, world.object(ObjectKind::OppGoal).distance, lob));
  }
  // The kicker points straight ahead (angle 0): fire only once the robot faces F_kick.
  r.kick = std::abs(direction) <= theta.psi(PsiParam::AimTolerance);
  r.reason = !r.kick ? PsiReason::Aiming : (r.blocking_slot >= 0 ? PsiReason::KickedIntoCone : PsiReason::KickChosen);
  return r;
}

}  // namespace coulomb
