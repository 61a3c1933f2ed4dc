#pragma once
// Three omni-wheels at 120° (program 5.9): inverse kinematics from a body twist to wheel rim
// speeds, forward kinematics back, and the motor profile of program 5.4 (maximum velocity,
// acceleration, deceleration and emergency-deceleration profiles) applied to wheel commands.
#include <Eigen/Core>
#include <array>

#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

using WheelSpeeds = std::array<double, kWheelCount>;

struct BodyTwist {
  double vx{0.0}, vy{0.0};  // m/s, body frame (x ahead, y left)
  double omega{0.0};        // rad/s, counter-clockwise
};

struct OmniGeometry {
  double wheel_distance{0.20};  // m, robot centre to wheel contact
  std::array<double, kWheelCount> wheel_angles_deg{60.0, 180.0, 300.0};  // wheel positions
};

struct MotorProfile {
  double max_wheel_speed{3.0};         // m/s at the rim
  double acceleration{6.0};            // m/s^2 while a wheel speeds up
  double deceleration{8.0};            // m/s^2 while a wheel slows down
  double emergency_deceleration{20.0}; // m/s^2 for Stop/Halt
};

class OmniKinematics {
 public:
  explicit OmniKinematics(const OmniGeometry& geometry);
  WheelSpeeds inverse(const BodyTwist& twist) const;
  BodyTwist forward(const WheelSpeeds& wheels) const;

 private:
  Eigen::Matrix3d inverse_;  // twist -> wheels
  Eigen::Matrix3d forward_;  // wheels -> twist
};

// Scales all wheels by one factor so the fastest obeys the limit: the direction of motion is
// kept, only its speed drops.
WheelSpeeds limit_speed(const WheelSpeeds& wheels, double max_wheel_speed);

// Mutable state of the motor profile: the last commanded wheel speeds.
class WheelProfiler {
 public:
  explicit WheelProfiler(const MotorProfile& profile) : profile_(profile) {}
  // Moves from the last command toward `target` within the acceleration (or deceleration)
  // limits over dt; the same factor scales every wheel's step so ramps keep the direction.
  WheelSpeeds step(const WheelSpeeds& target, double dt, bool emergency);
  const WheelSpeeds& last() const { return last_; }
  void reset() { last_ = {}; }

 private:
  MotorProfile profile_;
  WheelSpeeds last_{};
};

}  // namespace coulomb
