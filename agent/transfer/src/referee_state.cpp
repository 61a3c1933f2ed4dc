#include "coulomb/transfer/referee_state.h"

#include <algorithm>
#include <cstdint>

namespace coulomb {

int RefereeState::apply_relayed(const RefereeCommandData& relayed) {
  const int n = static_cast<int>(relayed.recent.size());
  if (n == 0) return 0;
  const bool new_session = state_.relayed_serial < 0 || relayed.session != state_.relayed_session;
  // Serials count modulo 2^16: the difference is taken as a signed 16-bit number.
  const int ahead = new_session ? n
                    : static_cast<std::int16_t>(static_cast<std::uint16_t>(relayed.serial - state_.relayed_serial));
  const int fresh = std::clamp(ahead, 0, n);
  for (int i = n - fresh; i < n; ++i) apply(relayed.recent[static_cast<std::size_t>(i)]);
  if (fresh > 0) {
    state_.relayed_session = relayed.session;
    state_.relayed_serial = relayed.serial;
  }
  return std::max(0, ahead - n);
}

void RefereeState::set_piece(SetPiece piece, TeamColor team) {
  state_.play = PlayState::Stopped;
  state_.set_piece = piece;
  state_.side = team == ours_ ? SetPieceSide::Ours : SetPieceSide::Theirs;
}

void RefereeState::apply(RefereeCommand c) {
  using R = RefereeCommand;
  using C = TeamColor;
  state_.last_command = c;
  switch (c) {
    case R::Stop:
      state_.play = PlayState::Stopped;
      state_.set_piece = SetPiece::None;
      state_.side = SetPieceSide::None;
      break;
    case R::Start:
      // The restart is taken now; whose it was stays until the ball is in play (the World
      // Model decides that from the ball's motion). A dropped ball is anybody's at once.
      if (state_.play != PlayState::Ended) state_.play = PlayState::Running;
      if (state_.set_piece == SetPiece::DroppedBall) {
        state_.set_piece = SetPiece::None;
        state_.side = SetPieceSide::None;
      }
      break;
    case R::Halt: state_.play = PlayState::Halted; break;
    case R::FirstHalf: state_.half = Half::First; break;
    case R::HalfTime:
      state_.half = Half::HalfTime;
      state_.play = PlayState::Stopped;
      break;
    case R::SecondHalf: state_.half = Half::Second; break;
    case R::EndGame:
      state_.half = Half::Over;
      state_.play = PlayState::Ended;
      break;
    case R::Cancel:
      state_.set_piece = SetPiece::None;
      state_.side = SetPieceSide::None;
      break;
    case R::GoalMagenta: ++(ours_ == C::Magenta ? state_.goals_for : state_.goals_against); break;
    case R::GoalCyan: ++(ours_ == C::Cyan ? state_.goals_for : state_.goals_against); break;
    case R::SubGoalMagenta: {
      int& g = ours_ == C::Magenta ? state_.goals_for : state_.goals_against;
      if (g > 0) --g;
      break;
    }
    case R::SubGoalCyan: {
      int& g = ours_ == C::Cyan ? state_.goals_for : state_.goals_against;
      if (g > 0) --g;
      break;
    }
    case R::KickOffMagenta: set_piece(SetPiece::KickOff, C::Magenta); break;
    case R::KickOffCyan: set_piece(SetPiece::KickOff, C::Cyan); break;
    case R::FreeKickMagenta: set_piece(SetPiece::FreeKick, C::Magenta); break;
    case R::FreeKickCyan: set_piece(SetPiece::FreeKick, C::Cyan); break;
    case R::GoalKickMagenta: set_piece(SetPiece::GoalKick, C::Magenta); break;
    case R::GoalKickCyan: set_piece(SetPiece::GoalKick, C::Cyan); break;
    case R::ThrowinMagenta: set_piece(SetPiece::ThrowIn, C::Magenta); break;
    case R::ThrowinCyan: set_piece(SetPiece::ThrowIn, C::Cyan); break;
    case R::CornerMagenta: set_piece(SetPiece::Corner, C::Magenta); break;
    case R::CornerCyan: set_piece(SetPiece::Corner, C::Cyan); break;
    case R::PenaltyMagenta: set_piece(SetPiece::Penalty, C::Magenta); break;
    case R::PenaltyCyan: set_piece(SetPiece::Penalty, C::Cyan); break;
    case R::DroppedBall:
      state_.play = PlayState::Stopped;
      state_.set_piece = SetPiece::DroppedBall;
      state_.side = SetPieceSide::None;
      break;
    case R::Ready:
    case R::Restart:
    case R::Dummy:
    case R::Count:
      break;
  }
}

}  // namespace coulomb
