#include "coulomb/env/robot_body.h"

#include <cmath>

#include "coulomb/env/field_frame.h"

namespace coulomb {
namespace {
constexpr double kKickerRecharge = 0.5;  // s between kicks
OmniGeometry geometry(const RobotSpec& r) {
  OmniGeometry g;
  g.wheel_distance = r.wheel_distance;
  return g;
}
MotorProfile profile(const RobotSpec& r) {
  return {r.max_wheel_speed, r.acceleration, r.deceleration, r.emergency_deceleration};
}
}  // namespace

RobotBody::RobotBody(const SceneConfig& scene, int index)
    : scene_(scene), index_(index), kinematics_(geometry(scene.robot)), drivers_(profile(scene.robot)) {}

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
  std::normal_distribution<double> slip(0.0, scene_.odometry_slip_noise);
  for (double& s : w) s *= 1.0 + slip(rng);
  return w;
}

bool RobotBody::ball_in_mouth(const Simulation& sim) const {
  if (sim.ball_height() > 2.5 * scene_.ball.radius) return false;
  const Pose2 pose = sim.robot_pose(index_);
  const Polar b = relative(pose, sim.ball_position());
  return b.distance <= scene_.robot.mouth_depth && std::abs(b.angle) <= scene_.robot.mouth_half_angle;
}

Vec2 RobotBody::mouth_point(const Simulation& sim) const {
  const Pose2 pose = sim.robot_pose(index_);
  const double reach = scene_.robot.radius + scene_.ball.radius + 0.005;  // just clear of the body
  return Vec2(pose.x, pose.y) + reach * Vec2(std::cos(pose.yaw), std::sin(pose.yaw));
}

bool RobotBody::try_kick(const ActuatorCommand& command, Simulation& sim) {
  if (!command.kick || !kicker_ready(sim.time()) || !(holding_ || ball_in_mouth(sim))) return false;
  const Pose2 pose = sim.robot_pose(index_);
  const double power = std::clamp(command.kick_power, 0.0, 1.0);
  const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
  holding_ = false;
  sim.set_ball(mouth_point(sim) + 0.03 * heading,
               sim.robot_velocity_world(index_) + heading * (scene_.robot.kick_max_speed * power));
  kicker_ready_at_ = sim.time() + kKickerRecharge;
  return true;
}

void RobotBody::hold_ball(Simulation& sim) const {
  if (!holding_) return;
  const Vec2 p = mouth_point(sim);
  const Pose2 pose = sim.robot_pose(index_);
  // The ball moves with the mouth: the robot's velocity plus the mouth's swing.
  const double reach = scene_.robot.radius + scene_.ball.radius + 0.005;
  const Vec2 swing = sim.robot_yaw_rate(index_) * reach * Vec2(-std::sin(pose.yaw), std::cos(pose.yaw));
  sim.set_ball(p, sim.robot_velocity_world(index_) + swing);
}

}  // namespace coulomb
