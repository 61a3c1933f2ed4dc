#pragma once
// The thesis's RefereeCommand set (program 5.6) and the game state the Transfer layer
// derives from it.
#include <cstdint>

namespace coulomb {

enum class RefereeCommand : std::uint8_t {
  Stop,
  Start,
  Halt,
  Ready,
  FirstHalf,
  HalfTime,
  SecondHalf,
  EndGame,
  Cancel,
  GoalMagenta,
  GoalCyan,
  SubGoalMagenta,
  SubGoalCyan,
  Restart,
  KickOffMagenta,
  KickOffCyan,
  FreeKickMagenta,
  FreeKickCyan,
  GoalKickMagenta,
  GoalKickCyan,
  ThrowinMagenta,
  ThrowinCyan,
  CornerMagenta,
  CornerCyan,
  PenaltyMagenta,
  PenaltyCyan,
  DroppedBall,
  Dummy,
  Count
};

// Every enum ends in Count, which sizes its name table (names.cpp): a value added without a
// name is a compile error there, not a null pointer at run time.
enum class TeamColor : std::uint8_t { Magenta, Cyan, Count };
constexpr int kTeamColorCount = static_cast<int>(TeamColor::Count);

enum class PlayState : std::uint8_t { Halted, Stopped, Running, Ended, Count };
constexpr int kPlayStateCount = static_cast<int>(PlayState::Count);
enum class SetPiece : std::uint8_t { None, KickOff, FreeKick, GoalKick, ThrowIn, Corner, Penalty, DroppedBall, Count };
constexpr int kSetPieceCount = static_cast<int>(SetPiece::Count);
enum class SetPieceSide : std::uint8_t { None, Ours, Theirs, Count };
constexpr int kSetPieceSideCount = static_cast<int>(SetPieceSide::Count);
enum class Half : std::uint8_t { PreGame, First, HalfTime, Second, Over, Count };
constexpr int kHalfCount = static_cast<int>(Half::Count);

struct GameState {
  RefereeCommand last_command{RefereeCommand::Stop};
  PlayState play{PlayState::Stopped};
  SetPiece set_piece{SetPiece::None};
  SetPieceSide side{SetPieceSide::None};
  Half half{Half::PreGame};
  int goals_for{0};
  int goals_against{0};
  // The base station's session and the serial of the last referee command it relayed and
  // this player applied (RefereeCommandData); serial -1: none yet. Kept with the game so a
  // robot resumed from its checkpoint does not apply a command twice.
  std::uint32_t relayed_session{0};
  int relayed_serial{-1};
};

}  // namespace coulomb
