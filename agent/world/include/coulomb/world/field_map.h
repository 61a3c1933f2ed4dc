#pragma once
// The field as an absolute localizer knows it: the MSL field's landmarks in the team frame
// (own goal at -x, "left" +y, as the VisionTunnel names mean it). ARPL needs none of this.
#include <optional>

#include "coulomb/core/angle.h"
#include "coulomb/protocol/object_kind.h"

namespace coulomb {

// A pose in the team frame: metres, heading in radians counter-clockwise from +x.
struct FieldPose {
  Vec2 position{0.0, 0.0};
  double heading{0.0};
};

// A point of the agent frame in the team frame, and back.
inline Vec2 to_field(const FieldPose& pose, const Vec2& relative) {
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  return pose.position + Vec2(c * relative.x() - s * relative.y(), s * relative.x() + c * relative.y());
}
inline Vec2 to_agent(const FieldPose& pose, const Vec2& field) {
  const Vec2 d = field - pose.position;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

struct FieldMap {
  double length{18.0}, width{12.0};

  // Goals (their centres), corners and the centre mark; nullopt for any other kind.
  std::optional<Vec2> point(ObjectKind kind, int index) const;
  // A line as {p : normal·p = offset}; nullopt unless is_line(kind).
  struct Line {
    Vec2 normal;
    double offset;
  };
  std::optional<Line> line(ObjectKind kind) const;
  // Where vision reports a line from `position`: its nearest point (the foot of the perpendicular).
  static Vec2 foot(const Line& line, const Vec2& position) {
    return position - (line.normal.dot(position) - line.offset) * line.normal;
  }
};

// True for the kinds an absolute localizer fixes the pose on (goal centres, corners, centre).
constexpr bool is_point_landmark(ObjectKind kind) {
  return kind == ObjectKind::OwnGoal || kind == ObjectKind::OppGoal || kind == ObjectKind::Corner || kind == ObjectKind::CenterMark;
}
// Everything that does not move: point landmarks and lines.
constexpr bool is_static_landmark(ObjectKind kind) { return is_point_landmark(kind) || is_line(kind); }

}  // namespace coulomb
