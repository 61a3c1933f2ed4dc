#include "coulomb/world/world_model_layer.h"

namespace coulomb {

WorldModelLayer::WorldModelLayer(const WorldModelConfig& config, ArplScale scale, Role role,
                                 std::uint8_t default_strategy, int strategy_count)
    : config_(config), scale_(scale), role_(role), default_strategy_(default_strategy), strategy_count_(strategy_count) {
  restart();
}

void WorldModelLayer::restart() {
  coach_ = CoachMemory{};
  coach_.strategy = default_strategy_;
  world_ = ArplWorld{};
  world_.role = role_;
}

void WorldModelLayer::fill(ArplObject& o, Polar now, Polar ahead, bool visible, ObjectSource source) const {
  o.distance = now.distance;
  o.angle = now.angle;
  o.fuzzy = scale_.to_fuzzy(now.distance);
  o.visible = visible;
  o.source = source;
  o.ahead_distance = ahead.distance;
  o.ahead_angle = ahead.angle;
  o.ahead_fuzzy = scale_.to_fuzzy(ahead.distance);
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
