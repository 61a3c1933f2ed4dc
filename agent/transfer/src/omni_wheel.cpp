#include "coulomb/transfer/omni_wheel.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "coulomb/core/angle.h"

namespace coulomb {

OmniKinematics::OmniKinematics(const OmniGeometry& g) {
  // Wheel i sits at angle a_i and drives tangentially: v_i = -sin(a_i) vx + cos(a_i) vy + L w.
  for (int i = 0; i < kWheelCount; ++i) {
    const double a = deg_to_rad(g.wheel_angles_deg[i]);
    inverse_(i, 0) = -std::sin(a);
    inverse_(i, 1) = std::cos(a);
    inverse_(i, 2) = g.wheel_distance;
  }
  forward_ = inverse_.inverse();
}

WheelSpeeds OmniKinematics::inverse(const BodyTwist& t) const {
  const Eigen::Vector3d w = inverse_ * Eigen::Vector3d(t.vx, t.vy, t.omega);
  return {w(0), w(1), w(2)};
}

BodyTwist OmniKinematics::forward(const WheelSpeeds& wheels) const {
  const Eigen::Vector3d t = forward_ * Eigen::Vector3d(wheels[0], wheels[1], wheels[2]);
  return {t(0), t(1), t(2)};
}

WheelSpeeds limit_speed(const WheelSpeeds& wheels, double max_wheel_speed) {
  double fastest = 0.0;
  for (double w : wheels) fastest = std::max(fastest, std::abs(w));
  if (fastest <= max_wheel_speed || fastest == 0.0) return wheels;
  const double s = max_wheel_speed / fastest;
  return {wheels[0] * s, wheels[1] * s, wheels[2] * s};
}

WheelSpeeds WheelProfiler::step(const WheelSpeeds& requested, double dt, bool emergency) {
  dt = std::max(dt, 0.0);  // a clock that stepped back must not drive the wheels backwards
  const WheelSpeeds target = limit_speed(requested, profile_.max_wheel_speed);
  double scale = 1.0;
  for (int i = 0; i < kWheelCount; ++i) {
    const double delta = target[i] - last_[i];
    if (delta == 0.0) continue;
    const bool speeding_up = std::abs(target[i]) > std::abs(last_[i]) && target[i] * last_[i] >= 0.0;
    const double rate = emergency ? profile_.emergency_deceleration
                                  : (speeding_up ? profile_.acceleration : profile_.deceleration);
    scale = std::min(scale, rate * dt / std::abs(delta));
  }
  scale = std::clamp(scale, 0.0, 1.0);
  for (int i = 0; i < kWheelCount; ++i) last_[i] += scale * (target[i] - last_[i]);
  return last_;
}

}  // namespace coulomb
