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

class Track {
 public:
  bool active() const { return active_; }
  const Eigen::Vector4d& state() const { return x_; }
  Vec2 position() const { return x_.head<2>(); }
  Vec2 velocity() const { return x_.tail<2>(); }

  void start(const Vec2& measured, const TrackModel& model, double distance);
  // Advances by dt, then moves into the agent's new frame (agent moved by odometry*dt).
  void predict(double dt, const Odometry& odometry, const TrackModel& model);
  void update(const Vec2& measured, const TrackModel& model, double distance, double noise_scale);
  void clear() { active_ = false; }

 private:
  bool active_{false};
  Eigen::Vector4d x_{Eigen::Vector4d::Zero()};
  Eigen::Matrix4d P_{Eigen::Matrix4d::Identity()};
};

// Moves a point given in the old agent frame into the new one after the agent moved.
Vec2 ego_transform(const Vec2& p, double dt, const Odometry& odometry);

}  // namespace coulomb
