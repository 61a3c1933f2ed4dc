#pragma once
// Decision -> Transfer (the low-level decision) and Transfer -> Gate (actuator commands).
#include <array>
#include <cstdint>

#include "coulomb/core/angle.h"
#include "coulomb/core/stamp.h"
#include "coulomb/protocol/raw_percepts.h"
#include "coulomb/protocol/version.h"

namespace coulomb {

enum class VectorType : std::uint8_t { Move, Kick, Count };
constexpr int kVectorTypeCount = static_cast<int>(VectorType::Count);

enum class AtomicDecision : std::uint8_t { Move, MoveNKick, MoveNHandleOn, Stop, Rotate, Kick, Count };
constexpr int kAtomicDecisionCount = static_cast<int>(AtomicDecision::Count);

// Why ψ picked what it picked: the explanation a researcher reads in `coulomb explain`.
enum class PsiReason : std::uint8_t {
  AtomicMovesOnly,  // the atomic decision never kicks
  BallNotHeld,
  MoveDominates,    // |F_kick| < tau * |F_move|
  ConeBlocked,      // an obstacle inside the kick cone
  Aiming,           // kick chosen, still turning toward it
  KickChosen,
  Stopped,
  LobChosen,        // the cone is blocked, and a lob clears the blocker under the bar
  TowardOwnGoal,    // the kick would go toward the own goal: never
  Clearance,        // near the own goal, behind or to be turned past: kicked at once, straight ahead
  ClearedWide,      // F_kick went toward the own goal: kicked at the nearest direction that does not
  LearnedMove,      // the learned ψ choice (psi_choice.h) for this state keeps the ball
  KickedIntoCone,   // the learned ψ choice kicks though the cone is closed and no lob clears it
  Count
};
constexpr int kPsiReasonCount = static_cast<int>(PsiReason::Count);

struct MotionCommand {
  std::uint16_t version{kProtocolVersion};
  Stamp stamp{};
  AtomicDecision atomic{AtomicDecision::Stop};
  VectorType chosen{VectorType::Move};
  PsiReason reason{PsiReason::Stopped};
  Vec2 decision_vector{0.0, 0.0};  // F_T
  double speed{0.0};               // m/s along F_T
  Vec2 velocity{0.0, 0.0};         // body frame, m/s
  double omega{0.0};               // rad/s, counter-clockwise
  bool kick{false};
  double kick_power{0.0};  // 0..1
  double kick_elevation_deg{0.0};  // 0: flat; the lob lever lifts the ball this steeply
  bool handler_on{false};
  bool emergency{false};   // stop with the emergency deceleration profile
};

// A player's datagrams to its team in one cycle: World, BallOwning, DecisionVector, Report.
constexpr std::size_t kMaxTeamDatagrams = 4;

struct ActuatorCommand {
  std::uint16_t version{kProtocolVersion};
  Stamp stamp{};
  std::array<double, kWheelCount> wheel_speeds{};  // wheel rim speeds, m/s
  bool kick{false};
  double kick_power{0.0};
  double kick_elevation_deg{0.0};
  bool handler_on{false};
  // What the player tells its team this cycle (the Transfer layer's intranet bytes): the
  // gate's intranet channel seals and sends them; the device channels ignore them.
  BoundedVector<RawDatagram, kMaxTeamDatagrams> intranet;
};

}  // namespace coulomb
