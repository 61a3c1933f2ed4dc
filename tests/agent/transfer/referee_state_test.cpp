#include "coulomb/transfer/referee_state.h"

#include <gtest/gtest.h>

namespace coulomb {
namespace {

TEST(RefereeState, KickOffForTheOtherTeamIsTheirsAndStaysSoAfterStartUntilTheBallIsInPlay) {
  RefereeState r(TeamColor::Magenta);
  r.apply(RefereeCommand::FirstHalf);
  r.apply(RefereeCommand::KickOffCyan);
  EXPECT_EQ(r.state().play, PlayState::Stopped);
  EXPECT_EQ(r.state().set_piece, SetPiece::KickOff);
  EXPECT_EQ(r.state().side, SetPieceSide::Theirs);
  EXPECT_EQ(r.state().half, Half::First);
  r.apply(RefereeCommand::Start);
  EXPECT_EQ(r.state().play, PlayState::Running);
  // The World Model clears it once the ball moves (MSL: the taker is protected until then).
  EXPECT_EQ(r.state().set_piece, SetPiece::KickOff);
  EXPECT_EQ(r.state().side, SetPieceSide::Theirs);
  r.apply(RefereeCommand::Stop);
  EXPECT_EQ(r.state().side, SetPieceSide::None);
}

RefereeCommandData relay(std::uint16_t serial, std::initializer_list<RefereeCommand> recent) {
  RefereeCommandData r;
  r.serial = serial;
  for (RefereeCommand c : recent) r.recent.push_back(c);
  return r;
}

TEST(RefereeState, ARelayedCommandHeardAgainIsAppliedOnce) {
  // The coach repeats its newest commands so that a lost datagram loses none: a GOAL heard
  // three times is one goal.
  RefereeState r(TeamColor::Magenta);
  r.apply_relayed(relay(7, {RefereeCommand::Stop, RefereeCommand::GoalMagenta}));
  r.apply_relayed(relay(7, {RefereeCommand::Stop, RefereeCommand::GoalMagenta}));
  r.apply_relayed(relay(8, {RefereeCommand::Stop, RefereeCommand::GoalMagenta, RefereeCommand::KickOffCyan}));
  EXPECT_EQ(r.state().goals_for, 1);
  EXPECT_EQ(r.state().set_piece, SetPiece::KickOff);
  EXPECT_EQ(r.state().relayed_serial, 8);
}

TEST(RefereeState, CommandsLostOnTheWayAreTakenFromTheNextRelayInOrder) {
  RefereeState r(TeamColor::Magenta);
  r.apply_relayed(relay(20, {RefereeCommand::Stop}));
  // 21 (FREEKICK) and 22 (START) were lost; 23 (STOP) carries them.
  r.apply_relayed(relay(23, {RefereeCommand::Stop, RefereeCommand::FreeKickMagenta, RefereeCommand::Start,
                             RefereeCommand::Stop}));
  EXPECT_EQ(r.state().play, PlayState::Stopped);
  EXPECT_EQ(r.state().last_command, RefereeCommand::Stop);
  // A relay reordered behind a newer one changes nothing.
  r.apply_relayed(relay(22, {RefereeCommand::FreeKickMagenta, RefereeCommand::Start}));
  EXPECT_EQ(r.state().play, PlayState::Stopped);
  EXPECT_EQ(r.state().relayed_serial, 23);
}

TEST(RefereeState, SerialsWrapAndACoachStartedAgainIsHeard) {
  RefereeState r(TeamColor::Cyan);
  r.apply_relayed(relay(65535, {RefereeCommand::Stop}));
  r.apply_relayed(relay(0, {RefereeCommand::Stop, RefereeCommand::Start}));  // 65535 + 1
  EXPECT_EQ(r.state().play, PlayState::Running);
  // The base station restarted and numbers from 1 again: far behind, so new.
  r.apply_relayed(relay(1, {RefereeCommand::Stop}));
  EXPECT_EQ(r.state().play, PlayState::Stopped);
  EXPECT_EQ(r.state().relayed_serial, 1);
}

TEST(RefereeState, ADroppedBallIsNobodysOnceStarted) {
  RefereeState r(TeamColor::Magenta);
  r.apply(RefereeCommand::DroppedBall);
  EXPECT_EQ(r.state().set_piece, SetPiece::DroppedBall);
  r.apply(RefereeCommand::Start);
  EXPECT_EQ(r.state().play, PlayState::Running);
  EXPECT_EQ(r.state().set_piece, SetPiece::None);
}

TEST(RefereeState, OwnSetPiecesAreOurs) {
  RefereeState r(TeamColor::Cyan);
  r.apply(RefereeCommand::CornerCyan);
  EXPECT_EQ(r.state().set_piece, SetPiece::Corner);
  EXPECT_EQ(r.state().side, SetPieceSide::Ours);
  r.apply(RefereeCommand::Cancel);
  EXPECT_EQ(r.state().set_piece, SetPiece::None);
}

TEST(RefereeState, GoalsCountForTheRightTeamAndCanBeTakenBack) {
  RefereeState r(TeamColor::Magenta);
  r.apply(RefereeCommand::GoalMagenta);
  r.apply(RefereeCommand::GoalMagenta);
  r.apply(RefereeCommand::GoalCyan);
  r.apply(RefereeCommand::SubGoalMagenta);
  EXPECT_EQ(r.state().goals_for, 1);
  EXPECT_EQ(r.state().goals_against, 1);
}

TEST(RefereeState, HaltStopsAndEndGameEnds) {
  RefereeState r(TeamColor::Magenta);
  r.apply(RefereeCommand::Start);
  r.apply(RefereeCommand::Halt);
  EXPECT_EQ(r.state().play, PlayState::Halted);
  r.apply(RefereeCommand::EndGame);
  EXPECT_EQ(r.state().play, PlayState::Ended);
  r.apply(RefereeCommand::Start);
  EXPECT_EQ(r.state().play, PlayState::Ended);
}

}  // namespace
}  // namespace coulomb
