#pragma once
// Field coordinates: x along the field (goals at x = ±length/2), y across (touch lines at
// ±width/2), yaw counter-clockwise. A team's frame rotates the field so that the team always
// attacks +x: its own goal is at -x and "left" is +y, which is how the VisionTunnel names
// (TmGoalLeft, OpRightCorner, ...) are meant.
#include "coulomb/core/angle.h"
#include "coulomb/env/simulation.h"
#include "coulomb/protocol/object_kind.h"

namespace coulomb {

struct TeamFrame {
  int attack_sign{1};  // +1: attacks +x

  Vec2 to_team(const Vec2& field) const { return field * attack_sign; }
  Vec2 to_field(const Vec2& team) const { return team * attack_sign; }
  Pose2 to_team(const Pose2& p) const {
    return {p.x * attack_sign, p.y * attack_sign, attack_sign > 0 ? p.yaw : p.yaw + kPi};
  }
};

// Laws 13 and 14: the keeper may stand on its own goal line between the posts, nearer the
// ball than the restart distance; "on the line" is its centre within this of the line.
constexpr double kKeeperOnGoalLine = 0.5;  // m
inline bool on_own_goal_line(const FieldSpec& field, const TeamFrame& frame, const Vec2& p) {
  const Vec2 t = frame.to_team(p);
  return t.x() <= -field.length / 2 + kKeeperOnGoalLine && std::abs(t.y()) <= field.goal_width / 2;
}

// A team-frame point as the robot at `pose` (team frame) sees it: distance and angle.
inline Polar relative(const Pose2& pose, const Vec2& point) {
  const Vec2 d = point - Vec2(pose.x, pose.y);
  return {d.norm(), normalize_deg(vec_angle_deg(d) - rad_to_deg(pose.yaw))};
}

// A robot-frame vector in the field (or team) frame it is expressed against.
inline Vec2 rotate(const Vec2& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace coulomb
