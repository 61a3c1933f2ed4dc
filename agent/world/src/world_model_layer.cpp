#include "coulomb/world/world_model_layer.h"

#include "coulomb/world/field_side.h"
#include "coulomb/world/own_goal_guard.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace coulomb {

WorldModelLayer::WorldModelLayer(const WorldModelConfig& config, ArplScale scale, Role role,
                                 std::uint8_t default_strategy, int strategy_count)
    : config_(config),
      scale_(scale),
      role_(role),
      default_strategy_(default_strategy),
      strategy_count_(strategy_count),
      localizer_(make_self_localizer(config.localization)),
      absolute_(config.localization.map, config.absolute) {
  restart();
}



namespace {

constexpr double kPassTargetStickiness = 1.0;  // score bonus of the receiver chosen last cycle
constexpr double kPassMinGain = 0.5;           // m nearer the opponent goal at least

constexpr double kPassLineMargin = 1.5;  // m: receivers nearer a line than this are not passed to

bool near_a_line(const FieldBounds& bounds, const Vec2& p) {
  for (const std::optional<FieldHalfPlane>& side : bounds)
    if (side && side->inside_by(p) < kPassLineMargin) return true;
  return false;
}

// The receiver whose lane no known opponent comes near (half a metre, widening with distance),
// scored by how much nearer the opponent goal the ball gets and how free the lane is; never
// toward the own goal. The previous receiver keeps the ball's promise unless another is
// clearly better, so the passer is not turned back and forth between two.
std::int8_t choose_pass_target(const ArplWorld& w, const FieldBounds& bounds, std::int8_t previous) {
  const ArplObject& goal = w.object(ObjectKind::OppGoal);
  const Vec2 g = goal.known() ? polar_to_vec(goal.distance, goal.angle) : Vec2(0.0, 0.0);
  std::int8_t best = -1;
  double best_score = -1e9;
  for (int i = 0; i < slot_count(ObjectKind::Teammate); ++i) {
    const ArplObject& mate = w.object(ObjectKind::Teammate, i);
    if (!mate.known() || mate.distance < 1.5 || mate.distance > 10.0 || toward_own_goal(w, mate.angle)) continue;
    const Vec2 t = polar_to_vec(mate.distance, mate.angle), dir = t / mate.distance;
    if (near_a_line(bounds, t)) continue;  // a pass he misses there goes out
    double margin = 2.0;
    for (int k = 0; k < slot_count(ObjectKind::Opponent); ++k) {
      const ArplObject& o = w.object(ObjectKind::Opponent, k);
      if (!o.known()) continue;
      const Vec2 p = polar_to_vec(o.distance, o.angle);
      const double along = p.dot(dir);
      if (along <= 0.0 || along > mate.distance + 0.5) continue;
      margin = std::min(margin, (p - along * dir).norm() - (0.5 + 0.08 * along));
    }
    if (margin <= 0.0) continue;
    const double gain = goal.known() ? g.norm() - (g - t).norm() : 0.0;
    if (goal.known() && gain < kPassMinGain) continue;  // a pass moves the ball forward
    const double score = gain + margin - 0.1 * mate.distance + (i == previous ? kPassTargetStickiness : 0.0);
    if (score > best_score) {
      best_score = score;
      best = static_cast<std::int8_t>(i);
    }
  }
  return best;
}

// The field is symmetric about its centre mark: a goal or line the agent has lost (out of
// sight for longer than a landmark lives) is the mirror image of its counterpart, when that and
// the centre are known. A robot deep in the other half still knows where home is.
struct MirrorPair {
  ObjectKind lost, known;
};
constexpr MirrorPair kMirrorPairs[] = {
    {ObjectKind::OwnGoal, ObjectKind::OppGoal},         {ObjectKind::OppGoal, ObjectKind::OwnGoal},
    {ObjectKind::OwnGoalLine, ObjectKind::OppGoalLine}, {ObjectKind::OppGoalLine, ObjectKind::OwnGoalLine},
    {ObjectKind::LeftLine, ObjectKind::RightLine},      {ObjectKind::RightLine, ObjectKind::LeftLine},
};

std::optional<Polar> mirrored(const ArplWorld& w, ObjectKind kind) {
  const ArplObject& centre = w.object(ObjectKind::CenterMark);
  const ArplObject& other = w.object(kind);
  if (!centre.known() || !other.known()) return std::nullopt;
  const Vec2 c = polar_to_vec(centre.distance, centre.angle);
  if (!is_line(kind)) {
    const Vec2 p = 2.0 * c - polar_to_vec(other.distance, other.angle);
    return Polar{p.norm(), vec_angle_deg(p)};
  }
  // The line {x : n·x = d} mirrors to {x : n·x = 2 n·c - d}; its nearest point follows.
  const Vec2 n = polar_to_vec(1.0, other.angle);
  const double offset = 2.0 * n.dot(c) - other.distance;
  const Vec2 p = offset * n;
  return Polar{std::abs(offset), vec_angle_deg(p)};
}

}  // namespace

void WorldModelLayer::restart() {
  coach_ = CoachMemory{};
  coach_.strategy = default_strategy_;
  world_ = ArplWorld{};
  world_.role = role_;
  restart_running_ = false;
  carrying_ = false;
  last_stamp_ = Stamp{};
  if (localizer_) localizer_->restart();
  absolute_.restart();
  pose_ = PoseEstimate{};
}

void WorldModelLayer::fill(ArplObject& o, Polar now, Polar ahead, bool visible, ObjectSource source) const {
  set_arpl_object(o, scale_, now, ahead, visible, source);
}

const ArplWorld& WorldModelLayer::update(const Observation& obs, const Prediction& prediction) {
  const IntranetNews& news = obs.intranet;
  if (news.strategy && *news.strategy < strategy_count_) coach_.strategy = *news.strategy;
  if (news.bravity) coach_.bravity = *news.bravity;
  if (news.virtual_point) {
    coach_.virtual_point = *news.virtual_point;
    coach_.virtual_point_stamp = obs.stamp;
  }
  // A relative point goes stale as the agent moves: without a refresh it lapses.
  if (coach_.virtual_point.active && (obs.stamp - coach_.virtual_point_stamp).seconds() > config_.virtual_point_lifetime)
    coach_.virtual_point.active = false;
  if (news.coach_world) {
    coach_.world = news.coach_world;
    coach_.world_stamp = obs.stamp;
  }
  if (coach_.world && (obs.stamp - coach_.world_stamp).seconds() > config_.coach_world_lifetime) coach_.world.reset();

  ArplWorld& w = world_;
  w.stamp = obs.stamp;
  w.game = obs.game;
  w.status = obs.status;
  w.role = role_;
  w.coach_strategy = coach_.strategy;
  w.noise_factor = prediction.noise_factor;
  const double dt = last_stamp_.micros != 0 ? std::clamp((obs.stamp - last_stamp_).seconds(), 0.0, 0.2) : 0.0;
  last_stamp_ = obs.stamp;
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const TrackedObject& t = prediction.objects[slot];
    ArplObject& o = w.objects[slot];
    if (t.source == TrackSource::None) {
      o = ArplObject{};
      continue;
    }
    const bool seen = t.source == TrackSource::Measured || t.source == TrackSource::Replaced;
    fill(o, t.now, t.ahead, seen, seen ? ObjectSource::Vision : ObjectSource::Predicted);
  }
  if (localizer_) {
    pose_ = localizer_->update(obs, dt);
    absolute_.express(pose_, obs, dt, scale_, w);
  } else {
    for (const MirrorPair& pair : kMirrorPairs) {
      ArplObject& lost = w.objects[slot_of(pair.lost, 0)];
      if (lost.known()) continue;
      if (const std::optional<Polar> p = mirrored(w, pair.known)) fill(lost, *p, *p, false, ObjectSource::Predicted);
    }
  }
  // The coach's fused ball stands in when this agent has no idea where the ball is.
  ArplObject& ball = w.objects[slot_of(ObjectKind::Ball, 0)];
  if (!ball.known() && coach_.world && coach_.world->ball_seen)
    fill(ball, coach_.world->ball, coach_.world->ball, false, ObjectSource::Coach);
  ArplObject& vp = w.objects[slot_of(ObjectKind::VirtualPoint, 0)];
  if (coach_.virtual_point.active)
    fill(vp, coach_.virtual_point.point, coach_.virtual_point.point, false, ObjectSource::Coach);
  else
    vp = ArplObject{};

  w.owner = decide_ball_owner(w, news.teammate_owns_ball, coach_.world ? &*coach_.world : nullptr, config_.owner);
  w.player = config_.player_number;
  if (obs.status.ball_in_handler) {
    if (!carrying_) {
      carrying_ = true;
      carry_ = {0.0, 0.0};
      carry_heading_ = 0.0;
    }
    if (obs.odometry.valid) {
      carry_ += dt * Vec2(std::cos(carry_heading_) * obs.odometry.vx - std::sin(carry_heading_) * obs.odometry.vy,
                          std::sin(carry_heading_) * obs.odometry.vx + std::cos(carry_heading_) * obs.odometry.vy);
      carry_heading_ += dt * obs.odometry.omega;
    }
  } else {
    carrying_ = false;
  }
  w.carried = carrying_ ? carry_.norm() : 0.0;
  w.ball_rank = 0;
  if (ball.known()) {
    // Teammates nearer the ball, by the law of cosines on the polar positions.
    for (int i = 0; i < slot_count(ObjectKind::Teammate); ++i) {
      const ArplObject& mate = w.object(ObjectKind::Teammate, i);
      if (!mate.known()) continue;
      const double cos_gap = sin_cos_deg(normalize_deg(mate.angle - ball.angle)).cos;
      const double d2 = mate.distance * mate.distance + ball.distance * ball.distance -
                        2.0 * mate.distance * ball.distance * cos_gap;
      if (d2 < ball.distance * ball.distance) ++w.ball_rank;
    }
  }
  const FieldBounds bounds = field_bounds(w);
  w.pass_target = choose_pass_target(w, bounds, w.pass_target);
  for (std::size_t i = 0; i < kFieldLines.size(); ++i)
    w.objects[slot_of(kFieldLines[i], 0)].beyond = bounds[i] && bounds[i]->beyond;
  if (w.game.play == PlayState::Running && w.game.side != SetPieceSide::None) {
    if (!restart_running_) {
      restart_running_ = true;
      restart_in_play_ = false;
      restart_since_ = obs.stamp;
      fast_ball_cycles_ = 0;
    }
    const TrackedObject& tracked = prediction.objects[slot_of(ObjectKind::Ball, 0)];
    const bool fast = tracked.source != TrackSource::None && tracked.velocity.norm() >= config_.in_play_ball_speed;
    fast_ball_cycles_ = fast ? fast_ball_cycles_ + 1 : 0;
    if (fast_ball_cycles_ >= config_.in_play_cycles || (obs.stamp - restart_since_).seconds() >= config_.restart_seconds)
      restart_in_play_ = true;
    if (restart_in_play_) {
      w.game.side = SetPieceSide::None;
      w.game.set_piece = SetPiece::None;
    }
  } else {
    restart_running_ = false;
  }
  return w;
}

void WorldModelLayer::set_virtual_point(ArplWorld& world, const std::optional<Polar>& point) const {
  if (!point) return;  // keep the coach's point, if any
  ArplObject& vp = world.objects[slot_of(ObjectKind::VirtualPoint, 0)];
  fill(vp, *point, *point, false, ObjectSource::Tree);
}

void WorldModelLayer::fields(const ArplWorld& world, const ChargeSet& charges, FieldSet& out) const {
  compute_fields(world, charges, config_.field, scale_, out);
}

}  // namespace coulomb
