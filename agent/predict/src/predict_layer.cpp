#include "coulomb/predict/predict_layer.h"

#include <algorithm>
#include <cmath>

namespace coulomb {
namespace {
Polar to_polar(const Vec2& p) { return {p.norm(), vec_angle_deg(p)}; }
}  // namespace

PredictLayer::PredictLayer(const PredictConfig& config) : config_(config) { restart(); }

void PredictLayer::restart() {
  slots_ = {};
  has_last_stamp_ = false;
  prediction_ = Prediction{};
  prediction_.steps_ahead = config_.steps_ahead;
}

const TrackModel& PredictLayer::model_for(ObjectKind kind) const {
  if (kind == ObjectKind::Ball) return config_.ball;
  // A line's nearest point slides along the line as the agent drives beside it: it moves in
  // the agent frame like a robot would, not like a fixed marker.
  if (kind == ObjectKind::Teammate || kind == ObjectKind::Opponent || kind == ObjectKind::Obstacle ||
      kind == ObjectKind::Unknown || is_line(kind))
    return config_.robot;
  return config_.fixed;
}

double PredictLayer::lifetime_for(ObjectKind kind) const {
  if (kind == ObjectKind::Ball) return config_.ball_lifetime;
  if (kind == ObjectKind::Teammate || kind == ObjectKind::Opponent || kind == ObjectKind::Obstacle ||
      kind == ObjectKind::Unknown)
    return config_.robot_lifetime;
  return config_.static_lifetime;
}

void PredictLayer::restore_ball(const Polar& ball, Stamp stamp) {
  Slot& s = slots_[slot_of(ObjectKind::Ball, 0)];
  const Vec2 p = polar_to_vec(ball.distance, ball.angle);
  s.track.start(p, config_.ball, ball.distance);
  s.last_valid = p;
  s.last_seen = stamp;
  s.replacements = 0;
}

const Prediction& PredictLayer::update(const Observation& obs, FaultReports& faults) {
  const double dt = has_last_stamp_ ? std::clamp((obs.stamp - last_stamp_).seconds(), 0.0, 0.5) : 0.0;
  last_stamp_ = obs.stamp;
  has_last_stamp_ = true;
  Prediction& out = prediction_;
  out.stamp = obs.stamp;
  out.steps_ahead = config_.steps_ahead;
  const double horizon = config_.steps_ahead * config_.cycle_period;
  const EgoMotion ego = EgoMotion::over(dt, obs.odometry);
  const Vec2 own_velocity = obs.odometry.valid ? Vec2(obs.odometry.vx, obs.odometry.vy) : Vec2(0.0, 0.0);
  // The agent was moved (Transfer saw every landmark jump): nothing predicted still holds.
  if (obs.relocated)
    for (Slot& s : slots_) s.track.clear();
  double worst_noise = 0.0;

  for (int slot = 0; slot < kSlotCount; ++slot) {
    Slot& s = slots_[slot];
    TrackedObject& t = out.objects[slot];
    const ObjectKind kind = kind_of_slot(slot);
    const TrackModel& model = model_for(kind);
    const ObservedObject& seen = obs.objects[slot];

    if (s.track.active()) {
      s.track.predict(dt, ego, model);
      s.last_valid = ego.apply(s.last_valid);
    }
    if (seen.seen) {
      const Vec2& z = seen.point;
      if (!s.track.active()) {
        s.track.start(z, model, seen.polar.distance);
        s.last_valid = z;
        s.replacements = 0;
        t.source = TrackSource::Measured;
      } else {
        const Vec2 predicted = s.track.position();
        const double discrepancy = (z - predicted).norm();
        const double threshold = config_.threshold + config_.threshold_per_m * predicted.norm();
        const double normalised = std::min(discrepancy / threshold, 5.0);
        s.noise_factor += config_.noise_smoothing * (normalised - s.noise_factor);
        if (discrepancy <= threshold) {
          s.track.update(z, model, seen.polar.distance, 1.0 + s.noise_factor);
          s.last_valid = z;
          s.replacements = 0;
          t.source = TrackSource::Measured;
        } else if (s.replacements < config_.max_replacements) {
          faults.push_back({obs.stamp, LayerId::Predict, Channel::Vision, FaultKind::PredictionDiscrepancy,
                            static_cast<std::int16_t>(slot), discrepancy});
          const Vec2 replacement = 0.5 * (s.last_valid + predicted);
          s.track.update(replacement, model, replacement.norm(), 1.0 + s.noise_factor);
          ++s.replacements;
          t.source = TrackSource::Replaced;
        } else {
          // Several discrepancies in a row: the object did move (a kick, a push). Follow it.
          s.track.start(z, model, seen.polar.distance);
          s.last_valid = z;
          s.replacements = 0;
          t.source = TrackSource::Measured;
        }
      }
      s.last_seen = obs.stamp;
    } else if (s.track.active()) {
      if ((obs.stamp - s.last_seen).seconds() > lifetime_for(kind)) {
        s.track.clear();
        t.source = TrackSource::None;
      } else {
        t.source = TrackSource::Predicted;
      }
    } else {
      t.source = TrackSource::None;
    }

    if (t.source == TrackSource::None) {
      t = TrackedObject{};
      continue;
    }
    t.now = to_polar(s.track.position());
    t.velocity = s.track.velocity();
    // Relative position n steps ahead, if the agent keeps its present velocity.
    t.ahead = to_polar(s.track.position() + (s.track.velocity() - own_velocity) * horizon);
    t.age = (obs.stamp - s.last_seen).seconds();
    t.noise_factor = s.noise_factor;
    if (!is_line(kind)) worst_noise = std::max(worst_noise, s.noise_factor);
  }
  out.noise_factor = worst_noise;
  return out;
}

}  // namespace coulomb
