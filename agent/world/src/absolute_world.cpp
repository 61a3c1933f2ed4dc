#include "coulomb/world/absolute_world.h"

#include <algorithm>

namespace coulomb {
namespace {

bool is_moving(ObjectKind kind) {
  return kind == ObjectKind::Ball || kind == ObjectKind::Teammate || kind == ObjectKind::Opponent || kind == ObjectKind::Obstacle;
}

Polar polar_of(const Vec2& v) { return {v.norm(), vec_angle_deg(v)}; }

constexpr double kMaxSpeed = 12.0;  // m/s: faster than any kick; a faster "velocity" is a bad fix

}  // namespace

void AbsoluteWorld::express(const PoseEstimate& pose, const Observation& obs, double dt, const ArplScale& scale, ArplWorld& world) {
  if (!pose.valid) {
    // Nothing can be put in the field without knowing where the agent stands in it.
    for (ArplObject& o : world.objects) o = ArplObject{};
    tracks_ = {};
    return;
  }
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const ObjectKind kind = kind_of_slot(slot);
    ArplObject& o = world.objects[static_cast<std::size_t>(slot)];
    const ObservedObject& seen = obs.objects[static_cast<std::size_t>(slot)];
    if (const std::optional<Vec2> point = map_.point(kind, index_in_kind(slot))) {
      const Polar p = polar_of(to_agent(pose.pose, *point));
      set_arpl_object(o, scale, p, p, seen.seen, ObjectSource::Predicted);
      continue;
    }
    if (const std::optional<FieldMap::Line> line = map_.line(kind)) {
      const Polar p = polar_of(to_agent(pose.pose, FieldMap::foot(*line, pose.pose.position)));
      set_arpl_object(o, scale, p, p, seen.seen, ObjectSource::Predicted);
      continue;
    }
    if (!is_moving(kind)) continue;  // virtual points, the coach's chair: as the relative world has them
    Track& t = tracks_[static_cast<std::size_t>(slot)];
    const bool ball = kind == ObjectKind::Ball;
    if (seen.seen && obs.vision_fresh) {
      const Vec2 z = to_field(pose.pose, seen.point);
      if (!t.valid || dt <= 0.0) {
        t = {true, z, Vec2(0.0, 0.0), 0.0};
      } else {
        // Robots change slots as Transfer sorts them each frame: no velocity is kept for them.
        const double alpha = ball ? 0.6 : 1.0, beta = ball ? 0.2 : 0.0;
        const Vec2 predicted = t.position + dt * t.velocity;
        const Vec2 residual = z - predicted;
        t.position = predicted + alpha * residual;
        // The residual built up since the last measurement, not over one cycle.
        t.velocity += (beta / (t.age + dt)) * residual;
        if (t.velocity.norm() > kMaxSpeed) t.velocity *= kMaxSpeed / t.velocity.norm();
        t.age = 0.0;
      }
    } else if (t.valid) {
      t.position += dt * t.velocity;
      t.age += dt;
      if (t.age > (ball ? model_.ball_lifetime : model_.robot_lifetime)) t = Track{};
    }
    if (!t.valid) {
      o = ArplObject{};
      continue;
    }
    const bool measured = t.age == 0.0;
    set_arpl_object(o, scale, polar_of(to_agent(pose.pose, t.position)),
                    polar_of(to_agent(pose.pose, t.position + model_.ahead_seconds * t.velocity)), measured,
                    measured ? ObjectSource::Vision : ObjectSource::Predicted);
  }
}

}  // namespace coulomb
