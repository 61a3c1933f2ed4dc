#pragma once
// A snapshot (configs/snapshots/*.xml): what one agent perceives in one cycle — vision
// objects, referee commands so far, the coach's strategy and ball-owner report, the robot's
// own sensors. Turned into the raw percepts a gate would deliver, datagrams included, so
// `coulomb explain` runs the real stack on it.
#include <optional>
#include <string>
#include <vector>

#include "coulomb/params/theta.h"
#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

constexpr int kSnapshotFormatVersion = 1;

struct Snapshot {
  std::string file;
  std::string name;
  std::string description;
  std::uint8_t player_number{1};
  Role role{Role::Player};
  std::vector<RefereeCommand> referee;
  std::string strategy;  // a name from the team file
  int strategy_line{0};
  std::optional<BallOwner> owner;  // the coach's fused report, if any
  std::optional<VirtualPointData> virtual_point;
  std::optional<BravityCoeffData> bravity;
  bool ball_in_handler{false};
  KickerStatus kicker{KickerStatus::Ready};
  std::vector<VisionObject> vision;
  std::array<double, kWheelCount> wheel_speeds{};
};

// Throws ConfigError (file:line) for malformed XML, unknown names, missing attributes, NaN.
Snapshot load_snapshot(const std::string& path);
Snapshot parse_snapshot(const std::string& text, const std::string& name);

// The raw percepts of the snapshot; throws ConfigError if its strategy is not in θ.
RawPercepts snapshot_percepts(const Snapshot& snapshot, const Theta& theta, Stamp stamp);

}  // namespace coulomb
