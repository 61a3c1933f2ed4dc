#pragma once
// Turns the refbox's command stream into the game state the decision tree tests.
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

class RefereeState {
 public:
  explicit RefereeState(TeamColor ours) : ours_(ours) {}
  void apply(RefereeCommand command);
  // The coach's relay of the box (RefereeCommandData): each serial of a session is applied
  // once, in order; a relay behind the last serial applied (reordered on the way) changes
  // nothing. A new session (the base station started again) is taken whole. Returns how
  // many commands were lost: relayed while this player heard none of the relays that held them.
  int apply_relayed(const RefereeCommandData& relayed);
  const GameState& state() const { return state_; }
  void restore(const GameState& state) { state_ = state; }
  void reset() { state_ = GameState{}; }

 private:
  void set_piece(SetPiece piece, TeamColor team);
  TeamColor ours_;
  GameState state_;
};

}  // namespace coulomb
