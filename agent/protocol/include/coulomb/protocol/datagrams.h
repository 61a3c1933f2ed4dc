#pragma once
// Team-intranet datagrams between players and coach (program 5.6). The Transfer layer's
// intranet codec turns them into bytes and back.
#include <array>
#include <cstdint>
#include <optional>
#include <variant>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/protocol/object_kind.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

enum class AgentType : std::uint8_t { Coach, Player, Goalie };
enum class BallOwner : std::uint8_t { Me, Teammate, Opponent, Invisible, Free, Count };
constexpr int kBallOwnerCount = static_cast<int>(BallOwner::Count);
enum class PlayerDataType : std::uint8_t { World, BallOwning, GUI, Report, BugReport, DecisionVector, VisionColors };
enum class CoachDataType : std::uint8_t {
  World,
  BravityCoeff,
  VirtualPoint,
  Strategy,
  Command,
  RefereeCommand,
  VisionCalibrationData,
  HalfTimeColor,
  ManualControlCommand
};

// Player -> team. The field lines let the coach place the sender on the field (the lines'
// nearest points: their distances give the position, their angles the heading), so it can
// fuse every player's ball and hand it to a robot that lost it.
enum class ReportedLine : std::uint8_t { OwnGoal, OppGoal, Left, Right, Count };
constexpr int kReportedLineCount = static_cast<int>(ReportedLine::Count);
struct LineSighting {
  bool seen{false};
  bool beyond{false};  // the sender stands outside this line (ArplObject::beyond)
  Polar nearest{};     // the line's nearest point, relative to the sender
};
struct PlayerWorldData {
  bool ball_seen{false};
  Polar ball{};  // relative to the sender
  std::array<LineSighting, kReportedLineCount> lines{};
  BallOwner owner{BallOwner::Invisible};  // as the sender's own eyes see it (not the coach's word)
};
struct BallOwningData {
  bool owning{false};
};
struct DecisionVectorData {
  std::uint16_t local{0};
  Polar decision_vector{};  // F_T as (magnitude, angle)
};
struct ReportData {
  std::uint16_t faults{0};
  std::uint16_t restarts{0};
};
using PlayerPayload = std::variant<PlayerWorldData, BallOwningData, DecisionVectorData, ReportData>;

struct PlayerDatagram {
  std::uint8_t player_number{0};
  PlayerPayload payload{PlayerWorldData{}};
};

// What a player tells its team in one cycle (program 5.6): the ball as it sees it, whether
// it owns the ball, the decision it runs and, every so often, its health.
struct TeamReport {
  AgentType sender{AgentType::Player};
  PlayerWorldData world;
  BallOwningData owning;
  DecisionVectorData decision;
  std::optional<ReportData> health;
};

// Coach -> players. target_player 0 addresses every player.
struct CoachWorldData {
  bool ball_seen{false};
  Polar ball{};  // relative to the target player
  BallOwner owner{BallOwner::Invisible};
};
// What a coach may send: the risk coefficients' own bounds, and a point within any hall.
constexpr double kMaxBravityCoeff = 10.0;
constexpr double kMaxCoachDistance = 30.0;  // m: more than any hall's diagonal
struct BravityCoeffData {
  double move{1.0};
  double kick{1.0};
};
struct VirtualPointData {
  bool active{false};
  Polar point{};  // relative to the target player
};
struct StrategyData {
  std::uint8_t strategy{0};  // index into the team file's strategy list
};
// The referee box's commands as the coach relays them (the box talks to the base station
// only): the newest few, the last of them numbered `serial`. A base station numbers every
// command it relays from 1 (modulo 2^16) within its `session`, a number it draws at start,
// so a station started again is told from an old one. It sends them again, so a lost
// datagram loses no command; a player applies each serial once, in order (a repeated GOAL
// would count twice).
constexpr std::size_t kRelayedRefereeCommands = 4;
struct RefereeCommandData {
  std::uint32_t session{0};
  std::uint16_t serial{0};
  BoundedVector<RefereeCommand, kRelayedRefereeCommands> recent;  // oldest first; recent.back() is `serial`
};
using CoachPayload = std::variant<CoachWorldData, BravityCoeffData, VirtualPointData, StrategyData, RefereeCommandData>;

struct CoachDatagram {
  std::uint8_t target_player{0};
  CoachPayload payload{StrategyData{}};
};

}  // namespace coulomb
