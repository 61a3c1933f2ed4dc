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

RefereeCommandData relay(std::uint16_t serial, std::initializer_list<RefereeCommand> recent, std::uint32_t session = 5) {
  RefereeCommandData r;
  r.session = session;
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
  EXPECT_EQ(r.apply_relayed(relay(20, {RefereeCommand::GoalMagenta})), 0);
  // 21, 22 and 23 were lost on the way; 24 carries them.
  const auto goal = RefereeCommand::GoalMagenta;
  EXPECT_EQ(r.apply_relayed(relay(24, {goal, goal, goal, goal})), 0);
  EXPECT_EQ(r.state().goals_for, 5);
  // A relay reordered behind a newer one changes nothing.
  EXPECT_EQ(r.apply_relayed(relay(23, {goal, goal, goal})), 0);
  EXPECT_EQ(r.state().goals_for, 5);
  EXPECT_EQ(r.state().relayed_serial, 24);
  // More went by than a relay holds: the four it holds are applied, the rest counted as lost.
  EXPECT_EQ(r.apply_relayed(relay(30, {goal, goal, goal, goal})), 2);
  EXPECT_EQ(r.state().goals_for, 9);
}

TEST(RefereeState, SerialsWrapAroundTheirSixteenBits) {
  RefereeState r(TeamColor::Cyan);
  r.apply_relayed(relay(65535, {RefereeCommand::Stop}));
  r.apply_relayed(relay(0, {RefereeCommand::Stop, RefereeCommand::Start}));  // 65535 + 1
  EXPECT_EQ(r.state().play, PlayState::Running);
  EXPECT_EQ(r.state().relayed_serial, 0);
}

TEST(RefereeState, ABaseStationStartedAgainIsANewSessionHeardAtOnce) {
  // It numbers from 1 again: in the old session that would be behind, but its session differs.
  RefereeState r(TeamColor::Cyan);
  r.apply_relayed(relay(30, {RefereeCommand::Stop, RefereeCommand::Start}, 5));
  EXPECT_EQ(r.state().play, PlayState::Running);
  r.apply_relayed(relay(1, {RefereeCommand::Stop}, 6));
  EXPECT_EQ(r.state().play, PlayState::Stopped);
  EXPECT_EQ(r.state().relayed_session, 6u);
  EXPECT_EQ(r.state().relayed_serial, 1);
  r.apply_relayed(relay(1, {RefereeCommand::Stop}, 6));  // heard again: nothing new
  r.apply_relayed(relay(2, {RefereeCommand::Stop, RefereeCommand::Start}, 6));
  EXPECT_EQ(r.state().play, PlayState::Running);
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
