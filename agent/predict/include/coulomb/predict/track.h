#pragma once
// A constant-velocity Kalman filter for one object in the agent frame, with the agent's own
// motion (odometry) taken out each step. State: position relative to the agent and the
// object's world velocity, both expressed in the current agent frame.
#include <Eigen/Core>

#include "coulomb/core/angle.h"
#include "coulomb/protocol/observation.h"

namespace coulomb {

struct TrackModel {
  double process_noise{1.0};        // white-acceleration spectral density, (m/s^2)^2 s
  double measurement_noise{0.05};   // m, at the agent
  double measurement_noise_per_m{0.02};  // m of noise added per metre of distance
  double initial_speed_sigma{2.0};  // m/s, velocity uncertainty of a new track
};

// The agent's own motion over one cycle, as it acts on agent-frame points: found once per
// cycle, since every track and remembered point of the cycle moves by the same rotation.
struct EgoMotion {
  bool moved{false};
  Vec2 shift{0.0, 0.0};  // the agent's displacement, old frame
  double cos_turn{1.0}, sin_turn{0.0};
  // The agent moved by odometry*dt and turned by omega*dt.
  static EgoMotion over(double dt, const Odometry& odometry);
  // A point of the old agent frame, in the new one.
  Vec2 apply(const Vec2& p) const {
    if (!moved) return p;
    const Vec2 q = p - shift;
    return {cos_turn * q.x() - sin_turn * q.y(), sin_turn * q.x() + cos_turn * q.y()};
  }
  // A free vector (a velocity): rotates, never shifts.
  Vec2 rotate(const Vec2& v) const {
    if (!moved) return v;
    return {cos_turn * v.x() - sin_turn * v.y(), sin_turn * v.x() + cos_turn * v.y()};
  }
};

class Track {
 public:
  bool active() const { return active_; }
  const Eigen::Vector4d& state() const { return x_; }
  Vec2 position() const { return x_.head<2>(); }
  Vec2 velocity() const { return x_.tail<2>(); }

  void start(const Vec2& measured, const TrackModel& model, double distance);
  // Advances by dt, then moves into the agent's new frame.
  void predict(double dt, const EgoMotion& ego, const TrackModel& model);
  void update(const Vec2& measured, const TrackModel& model, double distance, double noise_scale);
  void clear() { active_ = false; }

 private:
  bool active_{false};
  Eigen::Vector4d x_{Eigen::Vector4d::Zero()};
  Eigen::Matrix4d P_{Eigen::Matrix4d::Identity()};
};

}  // namespace coulomb
