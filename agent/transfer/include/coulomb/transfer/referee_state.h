#pragma once
// Turns the refbox's command stream into the game state the decision tree tests.
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

// Datagrams reordered on the network arrive at most this many serials late.
constexpr int kRelayReorderWindow = 64;

class RefereeState {
 public:
  explicit RefereeState(TeamColor ours) : ours_(ours) {}
  void apply(RefereeCommand command);
  // The coach's relay of the box (RefereeCommandData): each serial is applied once, in order.
  // A serial far behind the last one applied (more than kRelayReorderWindow) means the coach
  // started again and numbers from 1: its commands are taken as new.
  void apply_relayed(const RefereeCommandData& relayed);
  const GameState& state() const { return state_; }
  void restore(const GameState& state) { state_ = state; }
  void reset() { state_ = GameState{}; }

 private:
  void set_piece(SetPiece piece, TeamColor team);
  TeamColor ours_;
  GameState state_;
};

}  // namespace coulomb
