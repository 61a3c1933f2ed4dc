#pragma once
// The low-level decision (thesis §2.3): the atomic decision, ψ's vector and the world become
// one motion command — velocity along F_T with speed from |F_T|, a heading to face, the
// kicker and the ball handler.
#include "coulomb/decision/psi.h"
#include "coulomb/protocol/motion_command.h"

namespace coulomb {

// Speeds and kicker limits come from the robot's DriveSpec (coulomb/stack/drive_spec.h).
struct LowLevelModel {
  double max_speed{4.0};       // m/s
  double dribble_speed{2.5};   // m/s while the ball is mine
  double max_omega{6.0};       // rad/s
  double dribble_omega{3.0};   // rad/s while the ball is mine: faster turns lose it
  double heading_gain{5.0};    // rad/s per rad of heading error
  double kick_max_speed{8.0};  // m/s of ball at kick power 1: what a lob can reach
  double max_lob_deg{50.0};
  // Collision avoidance: toward a robot nearer than `avoid_range` (centres), the speed is cut
  // so that it could still stop at `contact_distance` with `avoid_deceleration`, plus a crawl:
  // robots do not charge into each other (MSL Law 12).
  double avoid_range{2.5};
  double contact_distance{0.6};
  double avoid_deceleration{2.0};  // below the drive's own: vision lags a cycle, the drive ramps
  double contact_speed{0.2};
  // Receiving: toward a ball not yet mine the speed is cut the same way, to arrive at the mouth
  // at `arrive_speed` (a robot that runs onto the ball at full speed knocks it away).
  double mouth_distance{0.4};
  double arrive_speed{1.0};
  double arrive_deceleration{2.5};
  // A loose ball nearer than `round_range` that a straight approach would push into the own
  // goal, or over a line within `out_guard`, is gone round, through a point `round_distance`
  // beside it.
  double round_range{3.0};
  double out_guard{1.0};
  double round_distance{0.7};
  KickerModel lob() const { return {kick_max_speed, max_lob_deg, 9.81, 0.4, 1.5}; }
};

// speed = max_speed * tanh(|F_T| / speed_saturation), capped at dribble_speed with the ball,
// then each robot ahead limits the speed toward it (collision avoidance above).
MotionCommand make_motion(AtomicDecision atomic, const PsiResult& psi, const ArplWorld& world, const Theta& theta,
                          const LowLevelModel& model);

}  // namespace coulomb
