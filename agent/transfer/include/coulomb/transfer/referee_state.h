#pragma once
// Turns the refbox's command stream into the game state the decision tree tests.
#include "coulomb/protocol/referee.h"

namespace coulomb {

class RefereeState {
 public:
  explicit RefereeState(TeamColor ours) : ours_(ours) {}
  void apply(RefereeCommand command);
  const GameState& state() const { return state_; }
  void restore(const GameState& state) { state_ = state; }
  void reset() { state_ = GameState{}; }

 private:
  void set_piece(SetPiece piece, TeamColor team);
  TeamColor ours_;
  GameState state_;
};

}  // namespace coulomb
