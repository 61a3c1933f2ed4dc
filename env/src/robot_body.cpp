#include "coulomb/env/robot_body.h"

#include <algorithm>
#include <cmath>

#include "coulomb/env/field_frame.h"

namespace coulomb {
namespace {
constexpr double kKickerRecharge = 0.5;  // s between kicks
// The handler is a critically damped spring on the ball (natural frequency 60 rad/s) whose
// force is capped: strong enough to carry the ball through any turn the drive allows, too weak
// to press it through another robot.
constexpr double kHandlerOmega = 60.0;
constexpr double kHandlerMaxForce = 25.0;  // N
}  // namespace

RobotBody::RobotBody(const SceneConfig& scene, int index)
    : scene_(&scene), index_(index), kinematics_(scene.robot.drive.geometry), drivers_(scene.robot.drive.motors) {}

void RobotBody::apply(const ActuatorCommand& command, Simulation& sim, double dt) {
  bool valid = true;
  for (double w : command.wheel_speeds) valid = valid && std::isfinite(w);
  const WheelSpeeds wheels = drivers_.step(valid ? command.wheel_speeds : WheelSpeeds{}, dt, !valid);
  const BodyTwist t = kinematics_.forward(wheels);
  const Pose2 pose = sim.robot_pose(index_);
  const Vec2 v = rotate({t.vx, t.vy}, pose.yaw);
  sim.command_robot(index_, v.x(), v.y(), t.omega);
  handler_on_ = command.handler_on;
  if (!handler_on_) holding_ = false;
}

WheelSpeeds RobotBody::encoders(const Simulation& sim, std::mt19937_64& rng) const {
  const Pose2 pose = sim.robot_pose(index_);
  const Vec2 v = rotate(sim.robot_velocity_world(index_), -pose.yaw);
  WheelSpeeds w = kinematics_.inverse({v.x(), v.y(), sim.robot_yaw_rate(index_)});
  std::normal_distribution<double> slip(0.0, scene_->odometry_slip_noise);
  for (double& s : w) s *= 1.0 + slip(rng);
  return w;
}

bool RobotBody::ball_in_mouth(const Simulation& sim) const {
  if (sim.ball_height() > 2.5 * scene_->ball.radius) return false;
  const Pose2 pose = sim.robot_pose(index_);
  const Polar b = relative(pose, sim.ball_position());
  return b.distance <= scene_->robot.mouth_depth && std::abs(b.angle) <= scene_->robot.mouth_half_angle;
}

Vec2 RobotBody::mouth_point(const Simulation& sim) const {
  const Pose2 pose = sim.robot_pose(index_);
  const double reach = scene_->robot.radius + scene_->ball.radius + 0.005;  // just clear of the body
  return Vec2(pose.x, pose.y) + reach * Vec2(std::cos(pose.yaw), std::sin(pose.yaw));
}

bool RobotBody::try_kick(const ActuatorCommand& command, Simulation& sim, std::mt19937_64& rng) {
  if (!command.kick || !kicker_ready(sim.time()) || !(holding_ || ball_in_mouth(sim))) return false;
  const Pose2 pose = sim.robot_pose(index_);
  const double power = std::clamp(command.kick_power, 0.0, 1.0);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  const double yaw = pose.yaw + deg_to_rad(scene_->robot.kick_direction_noise * unit_normal(rng));
  const double spread = std::max(0.0, 1.0 + scene_->robot.kick_speed_noise * unit_normal(rng));
  const Vec2 heading(std::cos(yaw), std::sin(yaw));
  const double elevation = deg_to_rad(std::clamp(command.kick_elevation_deg, 0.0, scene_->robot.drive.max_lob_deg));
  const double speed = scene_->robot.drive.kick_max_speed * power * spread;
  holding_ = false;
  // The ball leaves from where it is (in the mouth), so it is never put inside another body.
  sim.kick_ball(sim.robot_velocity_world(index_) + heading * (speed * std::cos(elevation)), speed * std::sin(elevation));
  kicker_ready_at_ = sim.time() + kKickerRecharge;
  return true;
}

void RobotBody::hold_ball(Simulation& sim) const {
  if (!holding_) return;
  const Pose2 pose = sim.robot_pose(index_);
  // The ball is pulled toward the mouth, which moves with the robot's velocity plus its swing,
  // by a force, never placed: MuJoCo's contacts keep it out of other robots, and a ball that a
  // body blocks falls out of the mouth (the match then drops it).
  const double reach = scene_->robot.radius + scene_->ball.radius + 0.005;
  const Vec2 swing = sim.robot_yaw_rate(index_) * reach * Vec2(-std::sin(pose.yaw), std::cos(pose.yaw));
  const Vec2 target_velocity = sim.robot_velocity_world(index_) + swing;
  const double m = scene_->ball.mass;
  Vec2 force = m * kHandlerOmega * kHandlerOmega * (mouth_point(sim) - sim.ball_position()) +
               2.0 * m * kHandlerOmega * (target_velocity - sim.ball_velocity());
  if (force.norm() > kHandlerMaxForce) force *= kHandlerMaxForce / force.norm();
  sim.set_ball_force(force);
}

double RobotBody::mouth_gap(const Simulation& sim) const { return (mouth_point(sim) - sim.ball_position()).norm(); }

}  // namespace coulomb
