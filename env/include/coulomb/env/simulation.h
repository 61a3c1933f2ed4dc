#pragma once
// The MuJoCo side of a match: constant model and mutable data held by RAII owners, the ids
// of the ball and robots resolved once, and typed access to their state. Nothing here
// allocates after construction.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "coulomb/core/angle.h"
#include "coulomb/env/mjcf.h"
#include "coulomb/env/scene_config.h"

namespace coulomb {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Compiles MJCF text through MuJoCo's virtual file system; throws SimError with MuJoCo's
// own message when it does not compile.
ModelPtr compile_mjcf(const std::string& xml, const std::string& name);

constexpr int kRobots = 2 * kPlayersPerTeam;
// Robots 0..4 play for team 0 (Magenta), 5..9 for team 1; the first of each is the goalie.
constexpr int team_of(int robot) { return robot / kPlayersPerTeam; }

struct Pose2 {
  double x{0.0}, y{0.0}, yaw{0.0};  // field frame, radians
};

// Everything a match did to the physics besides stepping it: controls, and the state it set
// by hand (held ball, kicks, referee placements). Replaying it on a fresh model reproduces the
// match's physics without the agents: the "bare physics of the same scene" of DESIGN §6.
struct PhysicsScript {
  struct Override {
    long step;
    std::vector<double> qpos, qvel;  // the whole state after the intervention
  };
  std::vector<std::vector<double>> ctrl;  // per step, only when it changed
  std::vector<long> ctrl_steps;
  std::vector<std::array<double, 2>> ball_force;  // the handler's pull, only when it changed
  std::vector<long> ball_force_steps;
  std::vector<Override> overrides;
};

class Simulation {
 public:
  explicit Simulation(const SceneConfig& scene);
  // A branch: the same model and an exact copy of the data (mj_copyData), so stepping both
  // gives the same states bit for bit. It records nothing until asked.
  Simulation(const Simulation& other);
  Simulation& operator=(const Simulation&) = delete;

  const mjModel& model() const { return *model_; }
  mjData& data() { return *data_; }
  const mjData& data() const { return *data_; }
  const SceneConfig& scene() const { return scene_; }

  Pose2 robot_pose(int robot) const;
  // Body-frame twist of a robot, measured.
  Vec2 robot_velocity_world(int robot) const;
  double robot_yaw_rate(int robot) const;
  void set_robot_pose(int robot, const Pose2& pose);
  // Velocity servo targets, field frame.
  void command_robot(int robot, double vx_world, double vy_world, double yaw_rate);

  Vec2 ball_position() const;
  double ball_height() const;
  Vec2 ball_velocity() const;
  void set_ball(const Vec2& position, const Vec2& velocity);
  double ball_vertical_velocity() const;
  // Touching the floor, still: velocity only.
  void set_ball_velocity(const Vec2& velocity);
  // A kick: the ball leaves from where it is with this velocity (vz > 0 lifts it) and no spin.
  void kick_ball(const Vec2& horizontal, double vertical);
  // A horizontal force on the ball (the ball handler's pull), held until changed.
  void set_ball_force(const Vec2& force);
  Vec2 ball_force() const;

  void step() {
    if (script_ != nullptr) record_step();
    mj_step(model_.get(), data_.get());
    ++steps_;
  }
  long steps() const { return steps_; }
  // Records every control and hand-set state into `script` from now on (nullptr: stop).
  void record(PhysicsScript* script) { script_ = script; }
  // Steps a fresh simulation through a recorded script: physics only.
  void replay(const PhysicsScript& script, long steps);
  double time() const { return data_->time; }
  // Which robot touched the ball in the last step (-1: none). With several, the one of
  // `prefer_team` if it is among them (the ball stays with that team), else the nearest:
  // never "whichever MuJoCo listed first", which would favour one team.
  int robot_touching_ball(int prefer_team = -1) const;
  // Robot pairs in contact now, one bit per pair (see pair_index in play_frame.h).
  std::uint64_t robot_contact_pairs() const;
  // The robot whose body is `geom`, or -1.
  int robot_of_geom(int geom) const;

 private:
  SceneConfig scene_;
  ModelPtr model_;
  DataPtr data_;
  int ball_qpos_{0}, ball_qvel_{0}, ball_geom_{0};
  std::array<int, kRobots> qpos_{}, qvel_{}, actuator_{}, geom_{};
  void record_step();
  void touched() { state_touched_ = true; }
  PhysicsScript* script_{nullptr};
  long steps_{0};
  bool state_touched_{false};
  std::vector<double> last_ctrl_;
  std::array<double, 2> last_ball_force_{};
  int ball_body_{0};
};

}  // namespace coulomb
