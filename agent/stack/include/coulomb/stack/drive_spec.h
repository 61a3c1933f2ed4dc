#pragma once
// The robot's drive and kicker as one spec (DESIGN §5): the simulated body and the agent's
// kinematics, motor profile and speed limits all read this same value, so the robot the agent
// commands is the robot the scene simulates (and the one an exported bundle describes).
#include "coulomb/decision/low_level.h"
#include "coulomb/transfer/omni_wheel.h"

namespace coulomb {

struct DriveSpec {
  OmniGeometry geometry;
  // Wheel rim limits: a 3.5 m/s rim speed gives 3.5-4.0 m/s body speed (by direction); a rim
  // ramp a gives the body up to a / cos 30° (1.15 a), so 3.5 / 4.0 m/s^2 keep it within the
  // 3-5 m/s^2 MSL robots reach (4.5 let braking reach 5.2).
  MotorProfile motors{3.5, 3.5, 4.0, 9.0};
  double top_speed{4.0};       // m/s the low level commands at most
  double dribble_speed{2.5};   // m/s with the ball in the handler
  double max_omega{6.0};       // rad/s
  double dribble_omega{3.0};   // rad/s with the ball: faster turns lose it
  double kick_max_speed{8.0};  // ball speed at kick power 1, m/s
  double max_lob_deg{50.0};    // steepest elevation the lob lever reaches
};

// The low-level limits a drive spec implies; heading_gain and min_turn_omega stay the model's own.
inline LowLevelModel low_level_for(const DriveSpec& d, LowLevelModel model = {}) {
  model.max_speed = d.top_speed;
  model.dribble_speed = d.dribble_speed;
  model.max_omega = d.max_omega;
  model.dribble_omega = d.dribble_omega;
  model.kick_max_speed = d.kick_max_speed;
  model.max_lob_deg = d.max_lob_deg;
  model.turn_acceleration = d.motors.acceleration;
  return model;
}

}  // namespace coulomb
