#pragma once
// The simulated MSL scene (configs/scenes/*.xml): field geometry, ball, robots, physics,
// sensor noise, intranet and referee timing. Constant for a match.
#include <string>

#include "coulomb/stack/drive_spec.h"
#include "coulomb/stack/drive_spec_file.h"

namespace coulomb {

constexpr int kSceneFormatVersion = kDriveSceneFormatVersion;  // one reader of the drive

struct FieldSpec {
  double length{18.0}, width{12.0}, border{1.0};
  double goal_width{2.0}, goal_height{1.0}, goal_depth{0.6};
  double center_circle_radius{2.0};
  double penalty_area_width{6.5}, penalty_area_depth{2.25};
  double goal_area_width{3.5}, goal_area_depth{0.75};
  double line_width{0.125};
};

struct BallSpec {
  double radius{0.11}, mass{0.43}, rolling_friction{0.008};  // 0.008: a rolling ball slows at ~0.4 m/s², as ψ plans with (KickerModel)
};

// The body the scene simulates; `drive` is the one spec the simulated drive and the agent's
// kinematics, motor profile and speed limits all read (Match hands it to every agent).
struct RobotSpec {
  double radius{0.25}, height{0.8}, mass{30.0};
  DriveSpec drive;
  double mouth_depth{0.40};             // ball centre this near the robot centre ...
  double mouth_half_angle{25.0};        // ... and within this angle: in the mouth
  double handler_max_turn_rate{4.0};    // rad/s above which a held ball escapes
  double handler_steal_distance{0.5};   // an opponent this near a held ball can take it
  // A real kicker's spread: the ball leaves off the robot's heading by a normal error of
  // this sigma (degrees) and at a speed off the commanded one by this relative sigma.
  // Without it every shot went where it was aimed (426 of 430 on target).
  double kick_direction_noise{2.0};
  double kick_speed_noise{0.05};
};

struct PhysicsSpec {
  double timestep{1.0 / 480.0};
  int control_steps{16};  // physics steps per agent cycle: 16 * 1/480 s = 30 Hz
};

struct VisionSpec {
  double range{9.0};
  double distance_noise{0.02}, distance_noise_per_m{0.03};  // sigma = a + b * distance
  double angle_noise{1.0};                                  // sigma, degrees
  double dropout{0.03};                                     // chance an object is missed
  double false_positive{0.02};                              // chance per frame of a ghost obstacle
  bool occlusion{true};
};

struct SceneConfig {
  std::string name{"msl"};
  std::string file;
  FieldSpec field;
  BallSpec ball;
  RobotSpec robot;
  PhysicsSpec physics;
  VisionSpec vision;
  double odometry_slip_noise{0.03};  // relative sigma of each wheel encoder
  double intranet_latency{0.05};     // s
  double intranet_loss{0.02};        // chance a datagram is lost
  double half_minutes{10.0};
  // The referee (MSL Rules 2018/2019; configs/README.md).
  double min_distance{3.0};          // non-taking team's distance (body to ball) at restarts
  double drop_ball_distance{1.0};    // every robot's distance at a dropped ball
  double carry_limit{3.0};           // farthest a robot may move with the ball in its handler
  double min_setup_seconds{1.0};     // from a set-piece command, at least this before Start ...
  double setup_seconds{5.0};         // ... and at most this: then robots still in the way are moved
  double restart_seconds{7.0};       // after Start the ball is in play once moved, or after this
  double in_play_distance{0.3};      // the ball has moved (from its spot) this far: in play
  double push_speed{1.5};            // m/s driven into an opponent at contact: charging
  double push_distance{0.5};         // m an opponent is shoved while in contact: pushing
  double area_seconds{1.0};          // longer than this in a goal area it may not be in: a foul
  double penalty_distance{3.0};      // penalty mark from the goal line
  double stalemate_seconds{15.0};    // ball stuck this long: dropped ball

  // The file this was parsed from, so that another process (an MPI rank) rebuilds exactly this
  // scene: empty for a scene built in code.
  std::string source, source_name;

  double control_period() const { return physics.timestep * physics.control_steps; }
};

// Throws ConfigError (file:line) for malformed files and impossible values.
SceneConfig load_scene_config(const std::string& path);
SceneConfig parse_scene_config(const std::string& text, const std::string& name);

}  // namespace coulomb
