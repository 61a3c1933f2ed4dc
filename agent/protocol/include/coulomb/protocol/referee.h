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

enum class TeamColor : std::uint8_t { Magenta, Cyan };

enum class PlayState : std::uint8_t { Halted, Stopped, Running, Ended };
enum class SetPiece : std::uint8_t { None, KickOff, FreeKick, GoalKick, ThrowIn, Corner, Penalty, DroppedBall };
enum class SetPieceSide : std::uint8_t { None, Ours, Theirs };
enum class Half : std::uint8_t { PreGame, First, HalfTime, Second, Over };

struct GameState {
  RefereeCommand last_command{RefereeCommand::Stop};
  PlayState play{PlayState::Stopped};
  SetPiece set_piece{SetPiece::None};
  SetPieceSide side{SetPieceSide::None};
  Half half{Half::PreGame};
  int goals_for{0};
  int goals_against{0};
};

}  // namespace coulomb
