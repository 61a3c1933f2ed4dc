#include "coulomb/env/localization_drill.h"

#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "coulomb/core/number_text.h"
#include "coulomb/core/splitmix.h"
#include "coulomb/env/field_frame.h"
#include "coulomb/env/robot_body.h"
#include "coulomb/env/scene_localization.h"
#include "coulomb/env/sim_gate.h"
#include "coulomb/env/simulation.h"
#include "coulomb/stack/agent_stack.h"

namespace coulomb {
namespace {

constexpr std::array<VisionId, 14> kLandmarks = {
    VisionId::TmGoalLeft,    VisionId::TmGoalRight,   VisionId::OpGoalLeft,    VisionId::OpGoalRight, VisionId::TmOut,
    VisionId::OpOut,         VisionId::LeftOut,       VisionId::RightOut,      VisionId::MidLine,     VisionId::TmLeftCorner,
    VisionId::TmRightCorner, VisionId::OpLeftCorner,  VisionId::OpRightCorner, VisionId::Center};

int landmark_index(VisionId id) {
  for (std::size_t i = 0; i < kLandmarks.size(); ++i)
    if (kLandmarks[i] == id) return static_cast<int>(i);
  return -1;
}

// Each landmark hidden or not by a two-state chain: spells of `hidden_seconds` on average,
// hidden `share` of the time in the long run.
class LandmarkOcclusion {
 public:
  LandmarkOcclusion(double share, double hidden_seconds, double dt, std::uint64_t seed) : rng_(seed) {
    if (share <= 0.0) return;
    if (share >= 1.0) {
      always_ = true;
      return;
    }
    reveal_ = std::min(1.0, dt / hidden_seconds);
    hide_ = std::min(1.0, reveal_ * share / std::max(1e-9, 1.0 - share));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (bool& h : hidden_) h = unit(rng_) < share;
  }
  void step() {
    if (reveal_ == 0.0) return;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (bool& h : hidden_) h = h ? unit(rng_) >= reveal_ : unit(rng_) < hide_;
  }
  bool hidden(VisionId id) const {
    const int i = landmark_index(id);
    return i >= 0 && (always_ || hidden_[static_cast<std::size_t>(i)]);
  }

 private:
  std::mt19937_64 rng_;
  double reveal_{0.0}, hide_{0.0};
  bool always_{false};
  std::array<bool, kLandmarks.size()> hidden_{};
};

Pose2 random_pose(std::mt19937_64& rng, double x_lo, double x_hi, double y_lo, double y_hi, double yaw_lo, double yaw_hi) {
  return {std::uniform_real_distribution<double>(x_lo, x_hi)(rng), std::uniform_real_distribution<double>(y_lo, y_hi)(rng),
          std::uniform_real_distribution<double>(yaw_lo, yaw_hi)(rng)};
}

// The ball's scripted path: a 1:2 Lissajous curve 7 m long and 4 m wide round a random centre,
// 1.4 m/s on average and 2.1 m/s at its fastest: a ball an MSL robot has to chase.
struct BallPath {
  Vec2 centre{0.0, 0.0};
  double phase{0.0};
  static constexpr double kOmega = 2.0 * kPi / 16.0, kA = 3.5, kB = 2.0;
  Vec2 at(double t) const { return centre + Vec2(kA * std::sin(kOmega * t), kB * std::sin(2.0 * kOmega * t + phase)); }
  Vec2 velocity(double t) const {
    return {kA * kOmega * std::cos(kOmega * t), 2.0 * kB * kOmega * std::cos(2.0 * kOmega * t + phase)};
  }
};

// What the task's tree reads: without it the world is not ready for the decision.
bool decision_ready(DrillTask task, const ArplWorld& w) {
  switch (task) {
    case DrillTask::FollowBall: return w.object(ObjectKind::Ball).known();
    case DrillTask::DribbleToGoal: return w.object(ObjectKind::OppGoal).known();
    case DrillTask::GoToPosition: return w.object(ObjectKind::OwnGoal).known() && w.object(ObjectKind::CenterMark).known();
    case DrillTask::Count: break;
  }
  return false;
}

}  // namespace

const char* to_string(DrillTask task) {
  switch (task) {
    case DrillTask::FollowBall: return "follow-ball";
    case DrillTask::DribbleToGoal: return "dribble-to-goal";
    case DrillTask::GoToPosition: return "go-to-position";
    case DrillTask::Count: break;
  }
  return "?";
}

DrillResult run_drill(const DrillConfig& config, std::vector<WorldModelInput>* record) {
  const SceneConfig& scene = config.scene;
  const DrillCriteria& k = config.criteria;
  Simulation sim(scene);
  const double L = scene.field.length / 2, W = scene.field.width / 2, dt = scene.control_period();
  const int player = static_cast<int>(config.task) + 2;  // the tree reads the task from the shirt number
  const int robot = player - 1;                           // team 0 attacks +x: team frame = field frame
  const TeamFrame frame{1};
  // The others stand far beyond the walls, out of every camera's range.
  for (int r = 0; r < kRobots; ++r)
    if (r != robot) sim.set_robot_pose(r, {-20.0 + 4.0 * r, 40.0, 0.0});

  // One generator per purpose, each from the seed alone: every method gets the same draws.
  std::mt19937_64 setup(splitmix64(config.seed ^ (0xd411ULL + static_cast<std::uint64_t>(config.task))));
  std::mt19937_64 sensor_rng(splitmix64(config.seed * 1000003ULL + 7));
  LandmarkOcclusion occlusion(config.landmark_dropout, config.hidden_seconds, dt, splitmix64(config.seed ^ 0x0cc1ULL));

  TeamFile team = config.team;
  team.localization = config.localization;
  BallPath path;
  Vec2 target(0.0, 0.0);
  Pose2 start;
  const Vec2 parked_ball(0.0, -40.0);  // beyond the other wall from the parked robots
  switch (config.task) {
    case DrillTask::FollowBall: {
      path.centre = {std::uniform_real_distribution<double>(-2.5, 2.5)(setup), std::uniform_real_distribution<double>(-1.5, 1.5)(setup)};
      path.phase = std::uniform_real_distribution<double>(0.0, 2.0 * kPi)(setup);
      const double away = std::uniform_real_distribution<double>(3.0, 5.0)(setup);
      const double bearing = std::uniform_real_distribution<double>(-kPi, kPi)(setup);
      const Vec2 p = path.at(0.0) + away * Vec2(std::cos(bearing), std::sin(bearing));
      start = {std::clamp(p.x(), -L + 0.5, L - 0.5), std::clamp(p.y(), -W + 0.5, W - 0.5),
               std::uniform_real_distribution<double>(-kPi, kPi)(setup)};
      break;
    }
    case DrillTask::DribbleToGoal: start = random_pose(setup, -L + 3.0, -2.0, -W + 2.0, W - 2.0, -kPi / 2, kPi / 2); break;
    case DrillTask::GoToPosition: {
      start = random_pose(setup, -L + 1.0, L - 1.0, -W + 1.0, W - 1.0, -kPi, kPi);
      do {
        target = {std::uniform_real_distribution<double>(-L + 2.0, L - 2.0)(setup),
                  std::uniform_real_distribution<double>(-W + 1.5, W - 1.5)(setup)};
      } while ((target - Vec2(start.x, start.y)).norm() < 3.0);
      const int depth = team.theta.tree_param_index("drill.depth"), width = team.theta.tree_param_index("drill.width");
      if (depth < 0 || width < 0)
        throw std::invalid_argument(team.name + ": the drill team declares no tree parameters drill.depth and drill.width");
      const Bounds d = team.theta.info(static_cast<std::size_t>(depth)).bounds, w = team.theta.info(static_cast<std::size_t>(width)).bounds;
      if (target.x() + L < d.lower || target.x() + L > d.upper || target.y() < w.lower || target.y() > w.upper)
        throw std::invalid_argument(team.name + ": drill.depth and drill.width bounds do not span the scene's field (" +
                          fixed_text(scene.field.length, 1) + " m x " + fixed_text(scene.field.width, 1) + " m)");
      team.theta.set(static_cast<std::size_t>(depth), target.x() + L);
      team.theta.set(static_cast<std::size_t>(width), target.y());
      break;
    }
    case DrillTask::Count: break;
  }
  sim.set_robot_pose(robot, start);

  RobotBody body(scene, robot);
  auto gate = std::make_unique<Gate>();
  auto in = std::make_unique<SimInput>();
  auto out = std::make_unique<SimOutput>();
  SimInput* input = in.get();
  SimOutput* output = out.get();
  gate->add_input(std::move(in));
  gate->add_output(std::move(out));
  AgentConfig agent;
  agent.drive = scene.robot.drive;
  agent.player_number = static_cast<std::uint8_t>(player);
  agent.predict.cycle_period = dt;
  agent.tree_poll_cycles = 0;
  agent.world.localization = scene_localization(scene, config.localization);
  agent.world.localization.seed = splitmix64(config.seed ^ 0x10ca1ULL);
  AgentStack stack(agent, team, std::move(gate));

  switch (config.task) {
    case DrillTask::FollowBall: sim.set_ball(path.at(0.0), path.velocity(0.0)); break;
    case DrillTask::DribbleToGoal:
      sim.set_ball(body.mouth_point(sim), {0.0, 0.0});
      body.grab();
      break;
    case DrillTask::GoToPosition: sim.set_ball(parked_ball, {0.0, 0.0}); break;
    case DrillTask::Count: break;
  }

  const double limit = config.task == DrillTask::FollowBall      ? k.follow_seconds
                       : config.task == DrillTask::DribbleToGoal ? k.dribble_seconds
                                                                 : k.position_seconds;
  DrillResult result;
  std::int64_t ready = 0, followed = 0, follow_cycles = 0, posed = 0;
  double follow_distance = 0.0, pose_error = 0.0, heading_error = 0.0;
  const Vec2 goal(L, 0.0);
  // Counted in cycles: the simulation's clock sums a binary timestep and runs a hair short.
  const auto cycles = static_cast<std::int64_t>(std::lround(limit / dt));
  while (result.cycles < cycles) {
    const double t = sim.time();
    RawPercepts& p = input->next();
    p = kNoPercepts;
    sense_vision(sim, scene, frame, robot, sensor_rng, p);
    occlusion.step();
    std::size_t kept = 0;  // the hidden landmarks taken out in place
    for (const VisionObject& v : p.vision)
      if (!occlusion.hidden(v.id)) p.vision[kept++] = v;
    p.vision.truncate(kept);
    p.encoders.fresh = true;
    p.encoders.speeds = body.encoders(sim, sensor_rng);
    p.ball_in_handler = body.holding();
    p.kicker = KickerStatus::Ready;
    if (result.cycles == 0) p.referee.push_back(RefereeCommand::Start);
    const CycleTrace& trace = stack.cycle(Stamp::from_seconds(t));
    ++result.cycles;
    if (record != nullptr) record->push_back({stack.observation(), stack.prediction()});
    ready += decision_ready(config.task, trace.world);
    if (const PoseEstimate* pose = stack.world_pose(); pose != nullptr && pose->valid) {
      const Pose2 truth = sim.robot_pose(robot);
      pose_error += (pose->pose.position - Vec2(truth.x, truth.y)).norm();
      heading_error += std::abs(rad_to_deg(std::remainder(pose->pose.heading - truth.yaw, 2.0 * kPi)));
      ++posed;
    }
    ActuatorCommand command = output->last();
    command.kick = false;  // no drill kicks
    body.apply(command, sim, dt);
    if (config.task == DrillTask::DribbleToGoal && body.holding() &&
        (std::abs(sim.robot_yaw_rate(robot)) > scene.robot.handler_max_turn_rate || body.mouth_gap(sim) > kBlockedBallGap))
      body.release();
    for (int s = 0; s < scene.physics.control_steps; ++s) {
      const double ts = sim.time();
      if (config.task == DrillTask::FollowBall) sim.set_ball(path.at(ts), path.velocity(ts));
      else if (config.task == DrillTask::GoToPosition) sim.set_ball(parked_ball, {0.0, 0.0});
      else body.hold_ball(sim);
      sim.step();
    }
    const Pose2 now = sim.robot_pose(robot);
    const Vec2 at(now.x, now.y);
    if (config.task == DrillTask::FollowBall && sim.time() >= k.follow_settle) {
      const double d = (at - sim.ball_position()).norm();
      follow_distance += d;
      followed += d <= k.follow_radius;
      ++follow_cycles;
    }
    if (config.task == DrillTask::DribbleToGoal) {
      if (!body.holding()) {
        result.ball_lost = true;
        break;
      }
      if ((sim.ball_position() - goal).norm() <= k.dribble_radius) {
        result.success = true;
        break;
      }
    }
  }
  result.seconds = static_cast<double>(result.cycles) * dt;
  result.posed = result.cycles > 0 ? static_cast<double>(posed) / static_cast<double>(result.cycles) : 0.0;
  result.decision_ready = result.cycles > 0 ? static_cast<double>(ready) / static_cast<double>(result.cycles) : 0.0;
  if (config.localization != Localization::Arpl) {
    result.pose_error = posed > 0 ? pose_error / static_cast<double>(posed) : -1.0;
    result.heading_error = posed > 0 ? heading_error / static_cast<double>(posed) : -1.0;
  }
  const Pose2 end = sim.robot_pose(robot);
  switch (config.task) {
    case DrillTask::FollowBall:
      result.error = follow_cycles > 0 ? follow_distance / static_cast<double>(follow_cycles) : 0.0;
      result.success = follow_cycles > 0 && static_cast<double>(followed) >= k.follow_share * static_cast<double>(follow_cycles);
      break;
    case DrillTask::DribbleToGoal: result.error = result.success ? result.seconds : k.dribble_seconds; break;
    case DrillTask::GoToPosition:
      result.error = (Vec2(end.x, end.y) - target).norm();
      result.success = result.error <= k.position_radius;
      break;
    case DrillTask::Count: break;
  }
  return result;
}

}  // namespace coulomb
