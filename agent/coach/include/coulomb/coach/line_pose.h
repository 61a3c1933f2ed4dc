#pragma once
// Where a player stands, from the field lines it reports (PlayerWorldData::lines): the angle
// to a line's nearest point is that line's normal turned into the robot's frame, so it gives
// the heading; its distance gives one coordinate. A goal line and a touch line place the robot.
// The coach works in its team's frame: own goal at x = -half_length, left touch line at
// y = +half_width (field_frame.h in the simulator).
#include <optional>

#include "coulomb/core/angle.h"
#include "coulomb/protocol/datagrams.h"

namespace coulomb {

struct FieldSize {
  double half_length{9.0};  // m, centre to goal line
  double half_width{6.0};   // m, centre to touch line
};

struct LinePose {
  Vec2 position{0.0, 0.0};
  double heading_deg{0.0};
};

// nullopt unless a goal line and a touch line are seen. A line the robot stands beyond
// (LineSighting::beyond) lies the other way and is counted from the other side.
std::optional<LinePose> pose_from_lines(const PlayerWorldData& report, const FieldSize& field);

// Agent-frame polar of a team-frame point, as the robot at `pose` sees it.
Polar seen_from(const LinePose& pose, const Vec2& point);
// Team-frame point of an agent-frame polar seen from `pose`.
Vec2 placed_from(const LinePose& pose, const Polar& seen);

}  // namespace coulomb
