#pragma once
// World Model -> Decision: the agent's world in Agent Relative Polar Localization (thesis
// ch. 3): every object as a fuzzy distance class plus distance and angle, relative to the agent.
#include <array>
#include <cstdint>

#include "coulomb/core/stamp.h"
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/object_kind.h"
#include "coulomb/protocol/observation.h"
#include "coulomb/protocol/referee.h"
#include "coulomb/protocol/version.h"

namespace coulomb {

enum class FuzzyDistance : std::uint8_t { Close, TooNear, SoNear, Near, Middle, SoFar, Far, TooFar, Infinite, Count };
constexpr int kFuzzyClassCount = static_cast<int>(FuzzyDistance::Count);

enum class ObjectSource : std::uint8_t { None, Vision, Predicted, Intranet, Coach, Tree, Count };
constexpr int kObjectSourceCount = static_cast<int>(ObjectSource::Count);

struct ArplObject {
  FuzzyDistance fuzzy{FuzzyDistance::Infinite};
  double distance{0.0};
  double angle{0.0};
  bool visible{false};  // seen by this agent's vision this cycle
  ObjectSource source{ObjectSource::None};
  FuzzyDistance ahead_fuzzy{FuzzyDistance::Infinite};  // Predict's n-steps-ahead estimate
  double ahead_distance{0.0};
  double ahead_angle{0.0};
  bool beyond{false};  // a line the agent stands outside of: it acts from the field's side

  bool known() const { return source != ObjectSource::None; }
};

enum class Role : std::uint8_t { Player, Goalie, Count };
constexpr int kRoleCount = static_cast<int>(Role::Count);

struct ArplWorld {
  std::uint16_t version{kProtocolVersion};
  Stamp stamp{};
  std::array<ArplObject, kSlotCount> objects{};
  BallOwner owner{BallOwner::Invisible};
  GameState game;
  RobotStatus status;
  Role role{Role::Player};
  std::uint8_t player{1};     // shirt number, 1 .. 5
  // Known teammates nearer the ball than this agent: 0 is the one who goes for it.
  std::uint8_t ball_rank{0};
  double carried{0.0};
  // The teammate slot with the best free lane for a pass (-1: none): no known opponent near
  // the lane, 1.5-10 m away, the most forward first.
  std::int8_t pass_target{-1};        // m moved (odometry) since the ball entered the handler: MSL's dribbling limit
  std::uint8_t coach_strategy{0};
  double noise_factor{0.0};

  const ArplObject& object(ObjectKind kind, int index = 0) const { return objects[slot_of(kind, index)]; }
};

}  // namespace coulomb
