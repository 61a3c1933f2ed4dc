#pragma once
// Transfer -> Predict / World Model: the percepts parsed into standard types, filtered and
// validated. Nothing here is NaN, infinite or out of range: Transfer reported and dropped it.
#include <array>
#include <cstdint>
#include <optional>

#include "coulomb/core/angle.h"
#include "coulomb/core/stamp.h"
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/fault_report.h"
#include "coulomb/protocol/object_kind.h"
#include "coulomb/protocol/raw_percepts.h"
#include "coulomb/protocol/referee.h"
#include "coulomb/protocol/version.h"

namespace coulomb {

struct ObservedObject {
  bool seen{false};
  Polar polar{};
  Vec2 point{0.0, 0.0};  // the same place in the agent frame: Transfer found it, Predict filters in it
  static ObservedObject at(const Vec2& p) { return {true, {p.norm(), vec_angle_deg(p)}, p}; }
  static ObservedObject at(const Polar& p) { return {true, p, polar_to_vec(p.distance, p.angle)}; }
};

// Ego-motion measured by the wheel encoders, body frame.
struct Odometry {
  bool valid{false};
  double vx{0.0}, vy{0.0};  // m/s
  double omega{0.0};        // rad/s
};

// What the team intranet told this agent this cycle (the last value of each kind).
struct IntranetNews {
  std::optional<std::uint8_t> strategy;
  std::optional<BravityCoeffData> bravity;
  std::optional<VirtualPointData> virtual_point;
  std::optional<CoachWorldData> coach_world;
  bool teammate_owns_ball{false};
};

struct RobotStatus {
  bool ball_in_handler{false};
  bool kicker_ready{true};
};

struct Observation {
  std::uint16_t version{kProtocolVersion};
  Stamp stamp{};
  bool vision_fresh{false};
  bool relocated{false};  // the landmarks all jumped: the agent itself was moved
  std::array<ObservedObject, kSlotCount> objects{};
  Odometry odometry;
  GameState game;
  IntranetNews intranet;
  RobotStatus status;
};

}  // namespace coulomb
