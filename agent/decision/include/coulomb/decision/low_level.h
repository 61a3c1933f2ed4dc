#pragma once
// The low-level decision (thesis §2.3): the atomic decision, ψ's vector and the world become
// one motion command — velocity along F_T with speed from |F_T|, a heading to face, the
// kicker and the ball handler.
#include <optional>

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
  // Moving to a place (not to the ball), a robot (but the keeper in play) whose way and velocity run within
  // `ball_keep_off` of a ball nearer than `round_range` (centres) goes round it on its place's side: a defender running back through
  // the ball played it toward its own goal, a taker walking round the ball to its restart place
  // brushed it and then pushed it into its own net.
  double ball_keep_off{0.6};
  // Keeping the ball in: with the ball held or just ahead, the speed toward a line is cut so
  // the robot could stop before the ball is within `line_margin` of it (momentum after a
  // touch, or a turn while aiming, carried balls over the touch line into throw-ins); a
  // robot aiming with the ball nearer than that steps back in at `step_in_speed`.
  double line_margin{0.25};
  double line_deceleration{2.5};
  double step_in_speed{0.4};
  // Their restart (MSL Law 13: opponents at 3 m until the ball is in play): no robot closes
  // on the ball nearer than `restart_keep_out` (centre to ball: 3 m to the body, the radius,
  // a margin). A robot inside leaves it straight away from the ball; one beyond it whose
  // place lies across the circle goes round, or waits at its edge, instead of walking
  // through and holding the restart up.
  double restart_keep_out{3.6};
  double leave_speed{1.5};  // m/s away from the ball at least, for a robot inside that circle
  // The keeper within this of its goal centre is exempt: at a penalty, and at a free kick
  // nearer its goal than the distance (Law 13), it may stand on its goal line between the posts.
  double keeper_line_reach{1.2};
  // Arriving: toward the virtual point the move field pulls to (a place to be), the speed is
  // cut so the robot could stop on it with `place_deceleration`. The 1/r² pull saturates the
  // speed right up to the point, so without it a robot ran through its place at full speed
  // and swung about it by a metre or more.
  double place_deceleration{3.0};
  // Turning while driving: a body turning at ω keeps its path straight only if its wheels
  // change the body-frame velocity by ω·|v| per second. The drive ramps slower than that at
  // speed, so a fast turn swept the robot round in an arc (seen: a keeper walking to take a
  // goal kick circled its place and came in on the field side of the ball). The turn rate is
  // capped at `turn_acceleration / |v|` (the drive's rim ramp: DriveSpec sets it), never
  // below `min_turn_omega`.
  double turn_acceleration{3.5};  // m/s^2
  double min_turn_omega{1.0};     // rad/s
  KickerModel lob() const {
    KickerModel kicker;  // the ball and the pass and shot speeds as KickerModel has them
    kicker.max_speed = kick_max_speed;
    kicker.max_elevation_deg = max_lob_deg;
    return kicker;
  }
};

// The virtual point an attracting move field pulls toward, in the agent frame; none when the
// field has no attracting virtual point.
std::optional<Vec2> place_to_arrive_at(const Field& move, const ArplWorld& world);

// speed = max_speed * tanh(|F_T| / speed_saturation), or max_speed moving toward a place,
// capped at dribble_speed with the ball,
// then each robot ahead limits the speed toward it (collision avoidance above), and, moving
// along F_move, the speed toward `place` so the robot can stop on it.
MotionCommand make_motion(AtomicDecision atomic, const PsiResult& psi, const ArplWorld& world, const Theta& theta,
                          const LowLevelModel& model, const std::optional<Vec2>& place = std::nullopt);

}  // namespace coulomb
