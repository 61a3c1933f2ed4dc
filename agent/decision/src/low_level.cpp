#include "coulomb/decision/low_level.h"

#include "coulomb/world/field_side.h"
#include "coulomb/world/own_goal_guard.h"

#include <algorithm>
#include <cmath>

namespace coulomb {
namespace {

// A point on the opponent goal line between its posts: a ball pushed there is a goal.
bool into_opponent_goal(const Vec2& crossing, const ArplWorld& world) {
  const ArplObject& goal = world.object(ObjectKind::OppGoal);
  return goal.known() && (crossing - polar_to_vec(goal.distance, goal.angle)).norm() < kGoalMouthHalf;
}

// The robot pushing a loose ball straight on would put it where it must not go: into the own
// goal, or over a line within `model.out_guard` (a throw-in to the other team, or a corner).
bool push_loses_ball(const Vec2& at, double direction_deg, const ArplWorld& world, const FieldBounds& bounds,
                     const LowLevelModel& model) {
  if (path_enters_own_goal(world, at, direction_deg)) return true;
  const Vec2 d = polar_to_vec(1.0, direction_deg);
  for (std::size_t i = 0; i < kFieldLines.size(); ++i) {
    const std::optional<FieldHalfPlane>& side = bounds[i];
    if (!side) continue;
    const double along = side->normal.dot(d);
    if (along <= 1e-9) continue;
    const double to_line = side->inside_by(at) / along;
    if (to_line >= model.out_guard) continue;
    if (kFieldLines[i] == ObjectKind::OppGoalLine && into_opponent_goal(at + std::max(0.0, to_line) * d, world)) continue;
    return true;
  }
  return false;
}

// Such a ball is not run into: the robot heads for a point beside it (the side away from the
// own goal, with more room) until pushing it no longer loses it.
Vec2 round_ball(const Vec2& velocity, const ArplObject& ball, const ArplWorld& world, const FieldBounds& bounds,
                const LowLevelModel& model) {
  const Vec2 at = polar_to_vec(ball.distance, ball.angle);
  const double speed = velocity.norm();
  if (speed == 0.0 || velocity.dot(at) <= 0.0 || !push_loses_ball(at, ball.angle, world, bounds, model)) return velocity;
  const Vec2 side = Vec2(-at.y(), at.x()).normalized() * model.round_distance;
  const Vec2 left = at + side, right = at - side;
  Vec2 waypoint = left;
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  if (own_goal.known()) {
    const Vec2 goal = polar_to_vec(own_goal.distance, own_goal.angle);
    if ((right - goal).squaredNorm() > (left - goal).squaredNorm()) waypoint = right;
  }
  return waypoint.normalized() * speed;
}

// The way to `place` (agent frame) and the velocity pass within `keep_off` of the ball: the velocity turns to
// the tangent of that circle on the place's side, keeping its speed. A place straight behind
// the ball (a restart taker's) is gone round to the left: once the robot is on its way there
// the place lies left of the ball, so the choice holds without memory. A place itself that
// near the ball is the tree's to choose and is gone to.
Vec2 skirt_ball(const Vec2& velocity, const Vec2& ball_at, const Vec2& place, double keep_off) {
  const double speed = velocity.norm(), distance = ball_at.norm();
  if (speed == 0.0 || distance < 1e-6 || velocity.dot(ball_at) <= 0.0 || place.squaredNorm() < 1e-12) return velocity;
  if ((place - ball_at).norm() < keep_off) return velocity;
  const double along = std::clamp(ball_at.dot(place) / place.squaredNorm(), 0.0, 1.0);
  if ((ball_at - along * place).norm() >= keep_off) return velocity;
  // A velocity that already misses the ball (steered round a robot, or round_ball's side away
  // from the own goal) keeps its way.
  const Vec2 heading = velocity / speed;
  if ((ball_at - ball_at.dot(heading) * heading).norm() >= keep_off) return velocity;
  const Vec2 toward_ball = ball_at / distance;
  const double lateral = toward_ball.x() * place.y() - toward_ball.y() * place.x();
  // +1: the place lies left of the line to the ball (or within a tenth of the circle of it).
  const double side = lateral >= -0.1 * keep_off ? 1.0 : -1.0;
  const Vec2 left_normal(-toward_ball.y(), toward_ball.x());
  if (distance <= keep_off) return (side * left_normal - toward_ball).normalized() * speed;  // round and out
  const double swing = std::asin(keep_off / distance);
  return (std::cos(swing) * toward_ball + side * std::sin(swing) * left_normal) * speed;
}

// Cuts the velocity's component along `toward` (a unit vector) to `allowed`.
void limit_closing(Vec2& velocity, const Vec2& toward, double allowed) {
  const double closing = velocity.dot(toward);
  if (closing > allowed) velocity -= (closing - allowed) * toward;
}

// The ball is kept on the field: the velocity toward each line (but the opponent goal's mouth)
// is cut so the robot can stop before the ball comes within the margin; aiming, the robot
// steps back from a line the ball is already that near.
Vec2 keep_ball_in(Vec2 velocity, const Vec2& ball_at, bool aiming, const ArplWorld& world, const FieldBounds& bounds,
                  const LowLevelModel& model) {
  for (std::size_t i = 0; i < kFieldLines.size(); ++i) {
    const std::optional<FieldHalfPlane>& side = bounds[i];
    if (!side) continue;
    const double room = side->inside_by(ball_at) - model.line_margin;
    if (kFieldLines[i] == ObjectKind::OppGoalLine &&
        into_opponent_goal(ball_at + std::max(0.0, room + model.line_margin) * side->normal, world))
      continue;
    if (aiming && room < 0.0) velocity -= model.step_in_speed * side->normal;
    limit_closing(velocity, side->normal, std::sqrt(2.0 * model.line_deceleration * std::max(0.0, room)));
  }
  return velocity;
}

}  // namespace

std::optional<Vec2> place_to_arrive_at(const Field& move, const ArplWorld& world) {
  for (const FieldTerm& term : move.terms) {
    if (kind_of_slot(term.slot) != ObjectKind::VirtualPoint) continue;
    const Vec2 toward = polar_to_vec(1.0, term.angle);
    if (term.force.dot(toward) <= 0.0) return std::nullopt;  // pushed away: not a place to be
    return polar_to_vec(world.objects[static_cast<std::size_t>(term.slot)].distance, term.angle);
  }
  return std::nullopt;
}

MotionCommand make_motion(AtomicDecision atomic, const PsiResult& psi, const ArplWorld& world, const Theta& theta,
                          const LowLevelModel& model, const std::optional<Vec2>& place) {
  MotionCommand m;
  m.stamp = world.stamp;
  m.atomic = atomic;
  m.chosen = psi.chosen;
  m.reason = psi.reason;
  m.decision_vector = psi.decision_vector;
  if (atomic == AtomicDecision::Stop) {
    m.emergency = true;
    return m;
  }
  const double magnitude = psi.decision_vector.norm();
  double speed = model.max_speed * std::tanh(magnitude / theta.psi(PsiParam::SpeedSaturation));
  // Toward a place to be, the pull of a far point is weak (1/r²), yet that is where an MSL
  // robot runs flat out (while the field leads toward it at all); the braking toward the place
  // below sets the speed of the arrival.
  // Without it robots ran to far places at 2 m/s and the speed p99 stayed at 3.4 m/s.
  if (place && psi.chosen == VectorType::Move && psi.decision_vector.dot(*place) > 0.0) speed = model.max_speed;
  if (world.owner == BallOwner::Me) speed = std::min(speed, model.dribble_speed);
  const ArplObject& ball = world.object(ObjectKind::Ball);

  // What to face: the kick direction when aiming, else the ball (so it enters the mouth),
  // else the direction of travel.
  double heading = 0.0;
  if (psi.chosen == VectorType::Kick) heading = vec_angle_deg(psi.decision_vector);
  else if (ball.known()) heading = ball.angle;
  else if (magnitude > 0.0) heading = vec_angle_deg(psi.decision_vector);

  // Rotating, or turning with the ball to aim a kick: on the spot (driving along F_kick while
  // turning pushes the ball away before it is kicked).
  // A ball that is mine but not yet in the handler is collected first, facing it: turning on
  // the spot beside it swats it away.
  const bool aiming = psi.chosen == VectorType::Kick && !psi.kick;
  const bool collecting = aiming && !world.status.ball_in_handler && ball.known();
  Vec2 velocity = magnitude > 0.0 ? Vec2(psi.decision_vector / magnitude * speed) : Vec2(0.0, 0.0);
  if (collecting) {
    heading = ball.angle;
    velocity = polar_to_vec(model.arrive_speed, ball.angle);
  } else if (atomic == AtomicDecision::Rotate || aiming) {
    velocity.setZero();
    if (magnitude > 0.0) heading = vec_angle_deg(psi.decision_vector);
  }
  if (ball.known()) {
    // The lines are found once per cycle, and only near the ball, where they matter.
    std::optional<FieldBounds> bounds;
    auto lines = [&]() -> const FieldBounds& {
      if (!bounds) bounds = field_bounds(world);
      return *bounds;
    };
    if (!world.status.ball_in_handler && ball.distance < model.round_range)
      velocity = round_ball(velocity, ball, world, lines(), model);
    const Vec2 ball_at = polar_to_vec(ball.distance, ball.angle);
    // The keeper in play guards its goal with its body: it is not kept off the ball.
    const bool guarding = world.role == Role::Goalie && world.game.play == PlayState::Running;
    if (atomic == AtomicDecision::Move && place && !guarding && !world.status.ball_in_handler &&
        world.owner != BallOwner::Me && ball.distance < model.round_range)
      velocity = skirt_ball(velocity, ball_at, *place, model.ball_keep_off);
    const bool with_ball = world.status.ball_in_handler || world.owner == BallOwner::Me;
    if (with_ball || (ball.distance < model.round_range && velocity.dot(ball_at) > 0.0))
      velocity = keep_ball_in(velocity, ball_at, aiming && with_ball, world, lines(), model);
  }
  const ArplObject& own_goal = world.object(ObjectKind::OwnGoal);
  const bool keeper_on_line = world.role == Role::Goalie &&
                              (world.game.set_piece == SetPiece::Penalty ||
                               (own_goal.known() && own_goal.distance < model.keeper_line_reach));
  if (world.game.play == PlayState::Stopped && world.game.side == SetPieceSide::Theirs && ball.known() && !keeper_on_line) {
    const double room = ball.distance - model.restart_keep_out;
    // Inside, the way out is straight away from the ball; round it only from outside.
    limit_closing(velocity, polar_to_vec(1.0, ball.angle),
                  room > 0.0 ? std::sqrt(2.0 * model.place_deceleration * room) : -model.leave_speed);
  }
  if (place && psi.chosen == VectorType::Move && place->norm() > 0.0)
    limit_closing(velocity, place->normalized(), std::sqrt(2.0 * model.place_deceleration * place->norm()));
  for (ObjectKind kind : {ObjectKind::Teammate, ObjectKind::Opponent, ObjectKind::Obstacle}) {
    for (int i = 0; i < slot_count(kind); ++i) {
      const ArplObject& o = world.object(kind, i);
      if (!o.known() || o.distance >= model.avoid_range) continue;
      const double room = std::max(0.0, o.distance - model.contact_distance);
      limit_closing(velocity, polar_to_vec(1.0, o.angle),
                    model.contact_speed + std::sqrt(2.0 * model.avoid_deceleration * room));
    }
  }
  const bool receiving = (atomic == AtomicDecision::MoveNHandleOn || atomic == AtomicDecision::MoveNKick) &&
                         world.owner != BallOwner::Me && ball.known() && ball.distance < model.avoid_range;
  if (receiving) {
    const double room = std::max(0.0, ball.distance - model.mouth_distance);
    limit_closing(velocity, polar_to_vec(1.0, ball.angle),
                  model.arrive_speed + std::sqrt(2.0 * model.arrive_deceleration * room));
  }
  m.speed = velocity.norm();
  m.velocity = velocity;
  double max_omega = world.owner == BallOwner::Me ? model.dribble_omega : model.max_omega;
  if (m.speed > 0.0) max_omega = std::min(max_omega, std::max(model.min_turn_omega, model.turn_acceleration / m.speed));
  m.omega = std::clamp(model.heading_gain * deg_to_rad(normalize_deg(heading)), -max_omega, max_omega);
  m.handler_on = atomic == AtomicDecision::MoveNHandleOn || atomic == AtomicDecision::MoveNKick ||
                 atomic == AtomicDecision::Kick;
  m.kick = psi.kick && world.status.kicker_ready;
  m.kick_power = m.kick ? psi.kick_power : 0.0;
  m.kick_elevation_deg = m.kick ? psi.kick_elevation_deg : 0.0;
  if (m.kick) m.handler_on = false;  // release the ball into the kick
  return m;
}

}  // namespace coulomb
