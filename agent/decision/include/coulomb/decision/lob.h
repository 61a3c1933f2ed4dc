#pragma once
// The lob (MSL kickers lift the ball with a lever): a ballistic flight from the mouth that
// clears a blocking robot and comes down under the crossbar, or lands short and rolls in.
// Drag is ignored: over MSL distances (< 10 m) a size-5 ball loses a few per cent of its speed.
#include <optional>

namespace coulomb {

struct LobGeometry {
  double blocker_distance{0.0};  // m, to the blocking robot's centre
  double blocker_radius{0.26};   // m: the ball must be above the robot this far either side
  double clear_height{0.95};     // m of ball centre over the blocker (robot 0.8 m + ball + margin)
  double target_distance{0.0};   // m, to the goal line
  double under_bar{0.8};         // m of ball centre at the goal line if still in the air
  double launch_height{0.11};    // m: the ball's centre when kicked (its radius)
};

struct LobShot {
  double elevation_deg{0.0};
  double speed{0.0};  // m/s at launch
};

// The kicker and the ball as ψ plans with them.
struct KickerModel {
  double max_speed{8.0};
  double max_elevation_deg{50.0};
  double gravity{9.81};
  double ball_deceleration{0.4};   // m/s^2 of a rolling size-5 ball on the carpet
  double pass_arrival_speed{3.0};  // m/s a pass still has at its receiver
  double shot_arrival_speed{6.0};  // m/s a shot still has at the goal line
};

// The flattest feasible lob (the shortest flight, least time for a keeper), or none.
std::optional<LobShot> plan_lob(const LobGeometry& g, const KickerModel& limits);

// Height of the ball centre after `distance` metres of flight (the ground is not modelled).
double lob_height(const LobShot& s, double distance, double launch_height, double gravity);

}  // namespace coulomb
