#include "coulomb/decision/psi.h"

#include <gtest/gtest.h>

#include "coulomb/world/own_goal_guard.h"
#include "test_world.h"

namespace coulomb {
namespace {

FieldSet fields(Vec2 move, Vec2 kick) {
  FieldSet f;
  f[static_cast<int>(VectorType::Move)].vector = move;
  f[static_cast<int>(VectorType::Kick)].vector = kick;
  return f;
}

ArplWorld holding_ball() {
  ArplWorld w;
  w.owner = BallOwner::Me;
  return w;
}

// On the field at `me`, the ball mine and lying at (ball_x, ball_y).
ArplWorld holding_ball_at(test::FieldPose me, double ball_x, double ball_y) {
  ArplWorld w = test::on_field(me);
  w.owner = BallOwner::Me;
  test::place_at(w, ObjectKind::Ball, 0, me, ball_x, ball_y);
  return w;
}

// F_kick straight ahead.
FieldSet kick_ahead() { return fields({0.0, 0.0}, {3.0, 0.0}); }

TEST(Psi, AtomicDecisionsThatNeverKickTakeTheMoveVector) {
  const Theta theta = test::small_theta();
  for (AtomicDecision a : {AtomicDecision::Move, AtomicDecision::MoveNHandleOn, AtomicDecision::Rotate}) {
    const PsiResult r = select_vector(a, fields({1, 0}, {0, 9}), holding_ball(), theta);
    EXPECT_EQ(r.chosen, VectorType::Move);
    EXPECT_EQ(r.reason, PsiReason::AtomicMovesOnly);
    EXPECT_EQ(r.decision_vector, Vec2(1, 0));
    EXPECT_FALSE(r.kick);
  }
}

TEST(Psi, StopChoosesNothing) {
  const PsiResult r = select_vector(AtomicDecision::Stop, fields({1, 0}, {5, 0}), holding_ball(), test::small_theta());
  EXPECT_EQ(r.reason, PsiReason::Stopped);
  EXPECT_EQ(r.decision_vector.norm(), 0.0);
}

TEST(Psi, NoKickWithoutTheBall) {
  ArplWorld w;
  w.owner = BallOwner::Free;
  const PsiResult r = select_vector(AtomicDecision::MoveNKick, fields({1, 0}, {5, 0}), w, test::small_theta());
  EXPECT_EQ(r.reason, PsiReason::BallNotHeld);
  EXPECT_EQ(r.chosen, VectorType::Move);
}

TEST(Psi, MoveNKickKicksOnlyWhenTheKickVectorDominatesByTau) {
  Theta theta = test::small_theta();
  theta.set_psi(PsiParam::KickRatio, 2.0);
  EXPECT_EQ(select_vector(AtomicDecision::MoveNKick, fields({1, 0}, {1.9, 0}), holding_ball(), theta).reason,
            PsiReason::MoveDominates);
  const PsiResult r = select_vector(AtomicDecision::MoveNKick, fields({1, 0}, {2.1, 0}), holding_ball(), theta);
  EXPECT_EQ(r.chosen, VectorType::Kick);
  EXPECT_TRUE(r.kick);
  EXPECT_NEAR(r.kick_power, 2.1 / 4.0, 1e-12);
  // Kick ignores tau.
  EXPECT_EQ(select_vector(AtomicDecision::Kick, fields({1, 0}, {1.9, 0}), holding_ball(), theta).chosen, VectorType::Kick);
}

TEST(Psi, AnOpponentInsideTheConeAndNearerThanTheClearanceBlocksTheKick) {
  const Theta theta = test::small_theta();  // cone ±10°, clearance 1.5 m
  ArplWorld w = holding_ball();
  test::place(w, ObjectKind::Opponent, 2, 1.0, 25.0);  // 5° off the kick direction of 20°
  const FieldSet f = fields({0.1, 0}, {std::cos(deg_to_rad(20.0)) * 3, std::sin(deg_to_rad(20.0)) * 3});
  PsiResult r = select_vector(AtomicDecision::MoveNKick, f, w, theta);
  EXPECT_EQ(r.reason, PsiReason::ConeBlocked);
  EXPECT_EQ(r.blocking_slot, slot_of(ObjectKind::Opponent, 2));
  test::place(w, ObjectKind::Opponent, 2, 2.0, 25.0);  // beyond the clearance
  EXPECT_NE(select_vector(AtomicDecision::MoveNKick, f, w, theta).reason, PsiReason::ConeBlocked);
  test::place(w, ObjectKind::Opponent, 2, 1.0, 35.0);  // outside the cone
  EXPECT_NE(select_vector(AtomicDecision::MoveNKick, f, w, theta).reason, PsiReason::ConeBlocked);
}

TEST(Psi, TheKickerFiresOnlyWhenAimedWithinTolerance) {
  const Theta theta = test::small_theta();  // aim tolerance 6°
  const PsiResult aiming = select_vector(AtomicDecision::Kick, fields({0, 0}, {3, 1}), holding_ball(), theta);  // 18°
  EXPECT_EQ(aiming.reason, PsiReason::Aiming);
  EXPECT_FALSE(aiming.kick);
  const PsiResult fire = select_vector(AtomicDecision::Kick, fields({0, 0}, {3, 0.2}), holding_ball(), theta);  // 3.8°
  EXPECT_EQ(fire.reason, PsiReason::KickChosen);
  EXPECT_TRUE(fire.kick);
  EXPECT_NEAR(fire.kick_power, std::hypot(3.0, 0.2) / 4.0, 1e-12);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Psi, NearTheOwnGoalWithTheGoalBehindTheBallIsClearedAtOnceStraightAhead) {
  const Theta theta = test::small_theta();
  ArplWorld w;
  w.owner = BallOwner::Me;
  test::place(w, ObjectKind::OwnGoal, 0, 1.0, 170.0);
  FieldSet f;
  f[static_cast<int>(VectorType::Kick)].vector = {0.0, 3.0};  // F_kick 90° to the left
  const PsiResult r = select_vector(AtomicDecision::Kick, f, w, theta);
  EXPECT_EQ(r.reason, PsiReason::Clearance);
  EXPECT_TRUE(r.kick);  // no turning to aim
  EXPECT_EQ(r.kick_power, 1.0);
  EXPECT_NEAR(vec_angle_deg(r.decision_vector), 0.0, 1e-9);
  // With the goal beside the robot it never kicks toward it: it turns to clear wide instead.
  test::place(w, ObjectKind::OwnGoal, 0, 1.0, 80.0);
  const PsiResult wide = select_vector(AtomicDecision::Kick, f, w, theta);
  EXPECT_EQ(wide.reason, PsiReason::Aiming);
  EXPECT_FALSE(wide.kick);
  EXPECT_GE(std::abs(normalize_deg(vec_angle_deg(wide.decision_vector) - 80.0)), 35.0);
}

TEST(Psi, AClearanceGoesOverARobotInItsWayOrIsNotKicked) {
  const Theta theta = test::small_theta();
  const KickerModel kicker;
  ArplWorld w;
  w.owner = BallOwner::Me;
  test::place(w, ObjectKind::OwnGoal, 0, 1.0, 170.0);
  FieldSet f;
  f[static_cast<int>(VectorType::Kick)].vector = {0.0, 3.0};
  // A teammate crossing 1.5 m straight ahead: a flat clearance would hit it. A lob clears it.
  test::place(w, ObjectKind::Teammate, 0, 1.5, 5.0);
  const PsiResult over = select_vector(AtomicDecision::Kick, f, w, theta, kicker);
  EXPECT_EQ(over.reason, PsiReason::Clearance);
  EXPECT_TRUE(over.kick);
  EXPECT_EQ(over.blocking_slot, slot_of(ObjectKind::Teammate, 0));
  ASSERT_GT(over.kick_elevation_deg, 0.0);
  const LobShot flight{over.kick_elevation_deg, over.kick_power * kicker.max_speed};
  const LobGeometry clear_of;
  EXPECT_GE(lob_height(flight, 1.5 - clear_of.blocker_radius, clear_of.launch_height, kicker.gravity),
            clear_of.clear_height - 0.05);
  // Right against the robot no flight clears it: nothing is kicked into it, whatever F_kick
  // says (straight ahead too), and the robot keeps the ball on F_move.
  test::place(w, ObjectKind::Teammate, 0, 0.3, 0.0);
  f[static_cast<int>(VectorType::Move)].vector = {0.0, -1.0};
  for (const Vec2& aim : {Vec2(0.0, 3.0), Vec2(3.0, 0.0)}) {
    f[static_cast<int>(VectorType::Kick)].vector = aim;
    const PsiResult held = select_vector(AtomicDecision::Kick, f, w, theta, kicker);
    EXPECT_FALSE(held.kick);
    EXPECT_EQ(held.reason, PsiReason::ConeBlocked);
    EXPECT_EQ(held.chosen, VectorType::Move);
    EXPECT_EQ(held.decision_vector, Vec2(0.0, -1.0));
  }
  f[static_cast<int>(VectorType::Kick)].vector = {0.0, 3.0};
  // An opponent 1 m to the side of the line, or 3.5 m ahead, is not in the way: flat and hard.
  test::place(w, ObjectKind::Teammate, 0, 2.0, 40.0);
  test::place(w, ObjectKind::Opponent, 0, 3.5, 0.0);
  const PsiResult flat = select_vector(AtomicDecision::Kick, f, w, theta, kicker);
  EXPECT_EQ(flat.reason, PsiReason::Clearance);
  EXPECT_EQ(flat.kick_elevation_deg, 0.0);
  EXPECT_EQ(flat.kick_power, 1.0);
}

TEST(Psi, AKickWhosePathEntersTheOwnGoalIsRefusedEvenOutsideTheGoalsCone) {
  const Theta theta = test::small_theta();
  // Beside the own goal, facing up-left: the goal's centre is 66° off, but the ball's path
  // crosses the goal line 1.1 m from the centre, inside the mouth.
  const ArplWorld w = holding_ball_at({-8.2, 0.3, 135.0}, -8.45, 0.55);
  ASSERT_GT(std::abs(w.object(ObjectKind::OwnGoal).angle), 35.0);
  const PsiResult r = select_vector(AtomicDecision::Kick, kick_ahead(), w, theta);
  EXPECT_FALSE(r.kick);
  EXPECT_EQ(r.reason, PsiReason::Aiming);  // turning to the nearest direction that clears wide
  EXPECT_FALSE(toward_own_goal(w, vec_angle_deg(r.decision_vector)));
  // Turned to face along the goal line (up the field's left side), it clears at once.
  const PsiResult cleared =
      select_vector(AtomicDecision::Kick, kick_ahead(), holding_ball_at({-8.2, 0.3, 90.0}, -8.2, 0.65), theta);
  EXPECT_TRUE(cleared.kick);
  EXPECT_NEAR(vec_angle_deg(cleared.decision_vector), 0.0, theta.psi(PsiParam::AimTolerance));
}

TEST(Psi, AKickAtTheOwnGoalFromBeyondTheCamerasRangeIsRefusedToo) {
  const Theta theta = test::small_theta();
  // 11.5 m from the own goal (the World Model mirrors it from the opponent goal out there),
  // facing it: a hard kick reaches it.
  const ArplWorld w = holding_ball_at({2.5, 0.5, 180.0}, 2.2, 0.5);
  ASSERT_GT(w.object(ObjectKind::OwnGoal).distance, kOwnGoalGuardRange);
  EXPECT_TRUE(toward_own_goal(w, 0.0));
  EXPECT_FALSE(select_vector(AtomicDecision::Kick, kick_ahead(), w, theta).kick);
  // A push (the low level's test) is judged within the cone's range only.
  EXPECT_FALSE(path_enters_own_goal(w, polar_to_vec(0.3, 0.0), 0.0));
  EXPECT_TRUE(path_enters_own_goal(w, polar_to_vec(0.3, 0.0), 0.0, kOwnGoalPathRange));
}

TEST(Psi, ABallOnTheOwnGoalLineIsNotClearedStraightAheadWhenThatIsIntoTheGoal) {
  const Theta theta = test::small_theta();
  // The keeper stands beside its goal's centre, which is 146° behind it, facing up-left; the
  // ball lies on the goal line: straight ahead has a component into the net.
  const test::FieldPose me{-8.86, 0.66, 112.0};
  const ArplWorld w = holding_ball_at(me, -9.13, 0.89);
  ASSERT_GT(std::abs(w.object(ObjectKind::OwnGoal).angle), 110.0);
  const PsiResult r = select_vector(AtomicDecision::Kick, kick_ahead(), w, theta);
  EXPECT_EQ(r.reason, PsiReason::Aiming);
  EXPECT_FALSE(r.kick);
  // It turns until the kick points out of the goal (up the field, x growing).
  EXPECT_LE(me.yaw_deg + vec_angle_deg(r.decision_vector), 90.0 + 1e-9);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Psi, APassArrivesAtItsReceiverAtTheReceivingSpeedHoweverStrongThePull) {
  const Theta theta = test::small_theta();
  const KickerModel kicker;
  ArplWorld w;
  w.owner = BallOwner::Me;
  test::place(w, ObjectKind::VirtualPoint, 0, 6.0, 0.0);
  const double v0 = std::sqrt(kicker.pass_arrival_speed * kicker.pass_arrival_speed + 2.0 * kicker.ball_deceleration * 6.0);
  for (double pull : {0.2, 3.0, 30.0}) {
    const PsiResult r = select_vector(AtomicDecision::Kick, fields({0.0, 0.0}, {pull, 0.0}), w, theta, kicker);
    EXPECT_TRUE(r.kick);
    EXPECT_NEAR(r.kick_power, v0 / kicker.max_speed, 1e-12) << pull;
  }
}

TEST(Psi, AShotIntoTheMouthStillHasShotSpeedAtTheGoalLine) {
  const Theta theta = test::small_theta();
  const KickerModel kicker;
  ArplWorld w;
  w.owner = BallOwner::Me;
  test::place(w, ObjectKind::OppGoal, 0, 7.0, 3.0);  // 0.37 m off the centre: inside the mouth
  const double v0 = std::sqrt(kicker.shot_arrival_speed * kicker.shot_arrival_speed + 2.0 * kicker.ball_deceleration * 7.0);
  const PsiResult shot = select_vector(AtomicDecision::Kick, fields({0.0, 0.0}, {0.5, 0.0}), w, theta, kicker);
  EXPECT_TRUE(shot.kick);
  EXPECT_NEAR(shot.kick_power, v0 / kicker.max_speed, 1e-12);
  // Wide of the post it is no shot: the field's power stands.
  test::place(w, ObjectKind::OppGoal, 0, 7.0, 12.0);
  const PsiResult wide = select_vector(AtomicDecision::Kick, fields({0.0, 0.0}, {0.5, 0.0}), w, theta, kicker);
  EXPECT_NEAR(wide.kick_power, 0.5 / theta.psi(PsiParam::KickFull), 1e-12);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Psi, ADefenderBesideItsGoalLineDoesNotClearAlongTheSeenLineIntoTheNet) {
  const Theta theta = test::small_theta();
  // Seed 2, 114 s: a defender ran down its own goal line to the ball, 0.14 m in front of the
  // line inside the mouth, and cleared straight ahead, 17° into the goal. It saw the line's
  // nearest point 0.19 m away but 16° off (at that range a few cm of noise do that), so
  // straight ahead looked like along the line.
  const test::FieldPose me{-8.85, -0.21, -106.3};
  ArplWorld w = holding_ball_at(me, -8.86, -0.50);
  ArplObject& line = w.objects[slot_of(ObjectKind::OwnGoalLine, 0)];
  line.angle = normalize_deg(line.angle - 16.0);
  const PsiResult r = select_vector(AtomicDecision::Kick, kick_ahead(), w, theta);
  EXPECT_NE(r.reason, PsiReason::Clearance);
  EXPECT_FALSE(r.kick);
  const ArplObject& ball = w.object(ObjectKind::Ball);
  EXPECT_TRUE(path_enters_own_goal(w, polar_to_vec(ball.distance, ball.angle), 0.0));
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Psi, NearItsGoalARobotNeverTurnsTheBallPastIt) {
  const Theta theta = test::small_theta();
  // Seed 6, 314 s: a defender had the ball in front of its own goal, 41° to the robot's
  // left, and turned left toward a pass along the goal line, sweeping the ball into the net.
  const test::FieldPose me{-7.85, -0.06, 136.0};
  const ArplWorld w = holding_ball_at(me, -8.07, 0.15);
  ASSERT_NEAR(w.object(ObjectKind::OwnGoal).angle, 41.0, 3.0);
  const PsiResult r = select_vector(AtomicDecision::Kick, fields({0.0, 0.0}, polar_to_vec(3.0, 130.0)), w, theta);
  const double aim = vec_angle_deg(r.decision_vector);
  // Either cleared at once straight ahead, or turned right, away from the goal.
  EXPECT_TRUE(r.reason == PsiReason::Clearance || aim < 0.0) << to_string(r.reason) << " at " << aim;
  EXPECT_FALSE(toward_own_goal(w, aim));
  if (r.kick) {
    EXPECT_NEAR(aim, 0.0, 1e-9);
  }
  // Far from the own goal the same turn is made the short way, toward the pass.
  const PsiResult far = select_vector(AtomicDecision::Kick, fields({0.0, 0.0}, polar_to_vec(3.0, 130.0)),
                                      holding_ball_at({0.0, 0.0, 136.0}, -0.22, 0.21), theta);
  EXPECT_EQ(far.reason, PsiReason::Aiming);
  EXPECT_NEAR(vec_angle_deg(far.decision_vector), 130.0, 1e-9);
}

// The ψ state names a choice point's situation: the goal's fuzzy band, where F_kick points,
// ψ's own cone test and the nearest opponent's band.
TEST(PsiChoicePoints, AStateSaysWhereTheGoalIsWhereTheKickGoesTheConeAndThePressure) {
  const Theta theta = test::small_theta();
  const ArplScale scale(0.26, 20.0);
  auto state = [&](const ArplWorld& w) { return psi_choice_state_name(psi_state_of(AtomicDecision::Kick, kick_ahead(), w, theta)); };
  ArplWorld w = holding_ball();
  EXPECT_EQ(state(w), "Far.Other.Open.Free");  // nothing seen
  test::place(w, ObjectKind::OppGoal, 0, scale.to_real(FuzzyDistance::Middle), 0.0);
  EXPECT_EQ(state(w), "Near.Shot.Open.Free");
  test::place(w, ObjectKind::OppGoal, 0, scale.to_real(FuzzyDistance::SoFar), 40.0);
  test::place(w, ObjectKind::VirtualPoint, 0, 4.0, 5.0);
  EXPECT_EQ(state(w), "Mid.Pass.Open.Free");
  test::place(w, ObjectKind::Opponent, 1, scale.to_real(FuzzyDistance::SoNear), 3.0);  // in the cone, nearer than 1.5 m
  EXPECT_EQ(state(w), "Mid.Pass.Closed.Pressed");
  test::place(w, ObjectKind::Opponent, 1, scale.to_real(FuzzyDistance::Near), -90.0);
  EXPECT_EQ(state(w), "Mid.Pass.Open.Marked");
  // Not a choice point: an atomic that never kicks, the ball not mine, the keeper.
  EXPECT_EQ(psi_state_of(AtomicDecision::MoveNHandleOn, kick_ahead(), w, theta), -1);
  ArplWorld keeper = w;
  keeper.role = Role::Goalie;
  EXPECT_EQ(psi_state_of(AtomicDecision::Kick, kick_ahead(), keeper, theta), -1);
  ArplWorld loose = w;
  loose.owner = BallOwner::Free;
  EXPECT_EQ(psi_state_of(AtomicDecision::Kick, kick_ahead(), loose, theta), -1);
}

TEST(PsiChoicePoints, ALearnedMoveKeepsTheBallWhereTheTestsWouldKick) {
  Theta theta = test::small_theta();
  const PsiResult rule = select_vector(AtomicDecision::Kick, kick_ahead(), holding_ball(), theta);
  EXPECT_EQ(rule.reason, PsiReason::KickChosen);
  EXPECT_EQ(rule.choice, PsiChoice::Rule);
  EXPECT_EQ(psi_choice_state_name(rule.choice_state), "Far.Other.Open.Free");
  theta.set_psi_choice(rule.choice_state, PsiChoice::Move);
  const PsiResult learned = select_vector(AtomicDecision::Kick, kick_ahead(), holding_ball(), theta);
  EXPECT_EQ(learned.reason, PsiReason::LearnedMove);
  EXPECT_EQ(learned.choice, PsiChoice::Move);
  EXPECT_EQ(learned.chosen, VectorType::Move);
  EXPECT_FALSE(learned.kick);
}

TEST(PsiChoicePoints, ALearnedKickSkipsBothTestsAndKicksIntoAClosedConeNoLobClears) {
  Theta theta = test::small_theta();
  ArplWorld w = holding_ball();
  test::place(w, ObjectKind::Opponent, 0, 1.0, 2.0);  // in the cone; no goal to lob at
  const FieldSet f = fields({5.0, 0.0}, {3.0, 0.0});  // F_move dominates too
  EXPECT_EQ(select_vector(AtomicDecision::MoveNKick, f, w, theta).reason, PsiReason::MoveDominates);
  EXPECT_EQ(select_vector(AtomicDecision::Kick, f, w, theta).reason, PsiReason::ConeBlocked);
  theta.set_psi_choice(psi_state_of(AtomicDecision::Kick, f, w, theta), PsiChoice::Kick);
  for (AtomicDecision a : {AtomicDecision::MoveNKick, AtomicDecision::Kick}) {
    const PsiResult r = select_vector(a, f, w, theta);
    EXPECT_EQ(r.reason, PsiReason::KickedIntoCone);
    EXPECT_EQ(r.chosen, VectorType::Kick);
    EXPECT_TRUE(r.kick);
    EXPECT_EQ(r.blocking_slot, slot_of(ObjectKind::Opponent, 0));
  }
}

TEST(PsiChoicePoints, NearTheOwnGoalTheGuardsDecideNeverALearnedChoice) {
  Theta theta = test::small_theta();
  for (int s = 0; s < kPsiChoiceStates; ++s) theta.set_psi_choice(s, PsiChoice::Move);
  ArplWorld w = holding_ball();
  test::place(w, ObjectKind::OwnGoal, 0, 2.5, 180.0);  // right behind: a clearance
  const PsiResult r = select_vector(AtomicDecision::Kick, kick_ahead(), w, theta);
  EXPECT_EQ(r.choice_state, -1);
  EXPECT_EQ(r.reason, PsiReason::Clearance);
  EXPECT_TRUE(r.kick);
}

TEST(PsiChoicePoints, AfterTwoMetresOfCarryingTheTestsDecideSoALearnedMoveCannotCarryIntoAFoul) {
  Theta theta = test::small_theta();
  for (int s = 0; s < kPsiChoiceStates; ++s) theta.set_psi_choice(s, PsiChoice::Move);
  ArplWorld w = holding_ball();
  w.carried = 1.9;
  EXPECT_EQ(select_vector(AtomicDecision::Kick, kick_ahead(), w, theta).reason, PsiReason::LearnedMove);
  w.carried = 2.0;  // the rules allow 3 m; no ψ state sees how far the ball has gone
  const PsiResult r = select_vector(AtomicDecision::Kick, kick_ahead(), w, theta);
  EXPECT_EQ(r.choice_state, -1);
  EXPECT_EQ(r.choice, PsiChoice::Rule);
  EXPECT_EQ(r.reason, select_vector(AtomicDecision::Kick, kick_ahead(), w, test::small_theta()).reason);
}

}  // namespace
}  // namespace coulomb
