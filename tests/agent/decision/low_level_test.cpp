#include "coulomb/decision/low_level.h"

#include <gtest/gtest.h>

#include "test_world.h"

namespace coulomb {
namespace {

PsiResult moving(Vec2 v) {
  PsiResult p;
  p.chosen = VectorType::Move;
  p.reason = PsiReason::AtomicMovesOnly;
  p.decision_vector = v;
  return p;
}

TEST(LowLevel, SpeedFollowsTheFieldMagnitudeThroughTanh) {
  const Theta theta = test::small_theta();  // saturation 1.5
  const LowLevelModel model;
  const MotionCommand m = make_motion(AtomicDecision::Move, moving({0.0, 1.5}), ArplWorld{}, theta, model);
  EXPECT_NEAR(m.speed, model.max_speed * std::tanh(1.0), 1e-12);
  EXPECT_NEAR(m.velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(m.velocity.y(), m.speed, 1e-12);
  EXPECT_FALSE(m.handler_on);
  EXPECT_FALSE(m.kick);
}

TEST(LowLevel, FacesTheBallWhileGoingForIt) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 2.0, 30.0);
  const LowLevelModel model;
  const MotionCommand m = make_motion(AtomicDecision::MoveNHandleOn, moving({1, 0}), w, test::small_theta(), model);
  const double turn_cap = std::max(model.min_turn_omega, model.turn_acceleration / m.speed);
  EXPECT_NEAR(m.omega, std::min({model.max_omega, turn_cap, model.heading_gain * deg_to_rad(30.0)}), 1e-12);
  EXPECT_TRUE(m.handler_on);
}

TEST(LowLevel, ADrivingRobotTurnsOnlyAsFastAsItsWheelsKeepThePathStraight) {
  // The ball 90° to the left: standing, the robot turns at full rate; driving at speed v,
  // at most turn_acceleration / v, so ω·v stays within what the drive's ramp follows.
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 5.0, 90.0);
  const LowLevelModel model;
  const Theta theta = test::small_theta();
  const MotionCommand standing = make_motion(AtomicDecision::Rotate, moving({0.0, 1.0}), w, theta, model);
  EXPECT_EQ(standing.speed, 0.0);
  EXPECT_NEAR(standing.omega, model.max_omega, 1e-12);
  for (double pull : {0.5, 1.5, 6.0}) {
    const MotionCommand driving = make_motion(AtomicDecision::Move, moving({pull, 0.0}), w, theta, model);
    ASSERT_GT(driving.speed, 0.0);
    EXPECT_GT(driving.omega, 0.0);  // still toward the ball
    EXPECT_LE(driving.omega, std::max(model.min_turn_omega, model.turn_acceleration / driving.speed) + 1e-12);
    EXPECT_GE(driving.omega, model.min_turn_omega - 1e-12);
  }
  // At 2 m/s the cap is the drive's; nearer top speed the floor keeps the robot turning.
  const MotionCommand brisk = make_motion(AtomicDecision::Move, moving({1.5 * std::atanh(2.0 / 4.0), 0.0}), w, theta, model);
  EXPECT_NEAR(brisk.speed, 2.0, 1e-9);
  EXPECT_NEAR(brisk.omega * brisk.speed, model.turn_acceleration, 1e-9);
}

TEST(LowLevel, RotateTurnsOnTheSpot) {
  const MotionCommand m = make_motion(AtomicDecision::Rotate, moving({0, -1}), ArplWorld{}, test::small_theta(), {});
  EXPECT_EQ(m.speed, 0.0);
  EXPECT_EQ(m.velocity.norm(), 0.0);
  EXPECT_LT(m.omega, 0.0);  // toward -90°
}

TEST(LowLevel, StopIsAnEmergencyStop) {
  const MotionCommand m = make_motion(AtomicDecision::Stop, moving({3, 3}), ArplWorld{}, test::small_theta(), {});
  EXPECT_TRUE(m.emergency);
  EXPECT_EQ(m.velocity.norm(), 0.0);
  EXPECT_EQ(m.omega, 0.0);
}

TEST(LowLevel, KicksOnlyWithAReadyKickerAndReleasesTheBall) {
  ArplWorld w;
  w.owner = BallOwner::Me;
  PsiResult p;
  p.chosen = VectorType::Kick;
  p.reason = PsiReason::KickChosen;
  p.decision_vector = {3, 0};
  p.kick = true;
  p.kick_power = 0.75;
  const LowLevelModel model;
  w.status.kicker_ready = true;
  MotionCommand m = make_motion(AtomicDecision::Kick, p, w, test::small_theta(), model);
  EXPECT_TRUE(m.kick);
  EXPECT_EQ(m.kick_power, 0.75);
  EXPECT_FALSE(m.handler_on);
  EXPECT_LE(m.speed, model.dribble_speed);
  w.status.kicker_ready = false;
  m = make_motion(AtomicDecision::Kick, p, w, test::small_theta(), model);
  EXPECT_FALSE(m.kick);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

double heading_off_ball(const MotionCommand& m, const ArplWorld& w) {
  return std::abs(normalize_deg(vec_angle_deg(m.velocity) - w.object(ObjectKind::Ball).angle));
}

TEST(LowLevel, ALooseBallBetweenTheRobotAndItsOwnGoalIsGoneRoundNotPushedIn) {
  const test::FieldPose me{-6.0, 0.2, 180.0};
  ArplWorld w = test::on_field(me);
  test::place_at(w, ObjectKind::Ball, 0, me, -7.5, 0.1);
  const Vec2 at_ball = polar_to_vec(1.0, w.object(ObjectKind::Ball).angle) * 3.0;
  const MotionCommand m = make_motion(AtomicDecision::MoveNHandleOn, moving(at_ball), w, test::small_theta(), {});
  EXPECT_GT(heading_off_ball(m, w), 20.0);
  EXPECT_GT(m.velocity.dot(at_ball), 0.0);  // still closing in, past its side
}

TEST(LowLevel, ALooseBallByATouchLineIsGoneRoundNotPushedOut) {
  const test::FieldPose me{0.0, 4.4, 90.0};
  ArplWorld w = test::on_field(me);
  test::place_at(w, ObjectKind::Ball, 0, me, 0.0, 5.6);
  const Vec2 at_ball(3.0, 0.0);
  const MotionCommand m = make_motion(AtomicDecision::MoveNHandleOn, moving(at_ball), w, test::small_theta(), {});
  EXPECT_GT(heading_off_ball(m, w), 20.0);
  // In midfield the same approach goes straight at it.
  const test::FieldPose mid{0.0, -1.2, 90.0};
  ArplWorld v = test::on_field(mid);
  test::place_at(v, ObjectKind::Ball, 0, mid, 0.0, 0.0);
  const MotionCommand straight = make_motion(AtomicDecision::MoveNHandleOn, moving(at_ball), v, test::small_theta(), {});
  EXPECT_LT(heading_off_ball(straight, v), 1e-6);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(LowLevel, ALooseBallInFrontOfTheOpponentGoalIsPushedStraightIn) {
  const test::FieldPose me{7.6, 0.2, 0.0};
  ArplWorld w = test::on_field(me);
  test::place_at(w, ObjectKind::Ball, 0, me, 8.6, 0.2);
  const MotionCommand m = make_motion(AtomicDecision::MoveNHandleOn, moving({3.0, 0.0}), w, test::small_theta(), {});
  EXPECT_LT(std::abs(normalize_deg(vec_angle_deg(m.velocity) - w.object(ObjectKind::Ball).angle)), 1e-6);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(LowLevel, ARobotSlowsOntoItsPlaceSoItCanStopThere) {
  const LowLevelModel model;
  const PsiResult pull = moving({300.0, 0.0});  // a 1/r² pull near its point: saturated
  const MotionCommand far = make_motion(AtomicDecision::Move, pull, ArplWorld{}, test::small_theta(), model, Vec2(6.0, 0.0));
  EXPECT_NEAR(far.speed, model.max_speed, 1e-6);
  const MotionCommand near =
      make_motion(AtomicDecision::Move, pull, ArplWorld{}, test::small_theta(), model, Vec2(0.3, 0.0));
  EXPECT_NEAR(near.velocity.x(), std::sqrt(2.0 * model.place_deceleration * 0.3), 1e-9);
  // Only the speed toward the place is cut: a push across it is left alone.
  const MotionCommand across =
      make_motion(AtomicDecision::Move, moving({0.0, 3.0}), ArplWorld{}, test::small_theta(), model, Vec2(0.3, 0.0));
  EXPECT_NEAR(across.velocity.y(), model.max_speed * std::tanh(2.0), 1e-9);  // not toward it: the tanh law
}

TEST(LowLevel, ARobotRunsFlatOutToAFarPlaceHoweverWeakItsPull) {
  const LowLevelModel model;
  const PsiResult weak = moving({0.3, 0.0});  // a far point's 1/r² pull
  const MotionCommand placed =
      make_motion(AtomicDecision::Move, weak, ArplWorld{}, test::small_theta(), model, Vec2(8.0, 0.0));
  EXPECT_NEAR(placed.velocity.x(), model.max_speed, 1e-9);
  // The same pull with no place to be keeps the tanh law.
  const MotionCommand unplaced = make_motion(AtomicDecision::Move, weak, ArplWorld{}, test::small_theta(), model);
  EXPECT_NEAR(unplaced.speed, model.max_speed * std::tanh(0.3 / 1.5), 1e-9);
}

TEST(LowLevel, ThePlaceIsTheVirtualPointAnAttractingMoveFieldPullsTo) {
  ArplWorld w;
  test::place(w, ObjectKind::VirtualPoint, 0, 1.5, 40.0);
  test::place(w, ObjectKind::Ball, 0, 3.0, -20.0);
  ChargeSet charges;
  charges.risk.fill(1.0);
  FieldSet fields;
  auto field_with_point_charge = [&](double q) {
    charges.object[static_cast<int>(VectorType::Move)][static_cast<int>(ObjectKind::VirtualPoint)] = q;
    charges.object[static_cast<int>(VectorType::Move)][static_cast<int>(ObjectKind::Ball)] = -1.0;
    compute_fields(w, charges, FieldModel{}, ArplScale(0.26, 20.0), fields);
    return place_to_arrive_at(fields[static_cast<int>(VectorType::Move)], w);
  };
  const std::optional<Vec2> place = field_with_point_charge(-10.0);
  ASSERT_TRUE(place.has_value());
  EXPECT_NEAR((*place - polar_to_vec(1.5, 40.0)).norm(), 0.0, 1e-9);
  EXPECT_FALSE(field_with_point_charge(10.0).has_value());  // pushed away from it: no place
  EXPECT_FALSE(field_with_point_charge(0.0).has_value());   // the ball alone is not a place
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(LowLevel, WithTheBallByATouchLineTheRobotCannotDriveItOver) {
  // Facing the left touch line (y = 6) with the ball held 0.35 m from it.
  const test::FieldPose me{0.0, 5.3, 90.0};
  ArplWorld w = test::on_field(me);
  w.owner = BallOwner::Me;
  w.status.ball_in_handler = true;
  test::place_at(w, ObjectKind::Ball, 0, me, 0.0, 5.65);
  PsiResult dribble;
  dribble.chosen = VectorType::Move;
  dribble.decision_vector = {3.0, 0.0};  // straight at the line
  const LowLevelModel model;
  const MotionCommand m = make_motion(AtomicDecision::MoveNHandleOn, dribble, w, test::small_theta(), model);
  EXPECT_NEAR(m.velocity.x(), std::sqrt(2.0 * model.line_deceleration * (0.35 - model.line_margin)), 1e-6);
  // Aiming with the ball nearer the line than the margin, the robot steps back in.
  test::place_at(w, ObjectKind::Ball, 0, me, 0.0, 5.85);
  PsiResult aiming;
  aiming.chosen = VectorType::Kick;
  aiming.decision_vector = {0.0, 3.0};
  const MotionCommand turning = make_motion(AtomicDecision::Kick, aiming, w, test::small_theta(), model);
  EXPECT_NEAR(turning.velocity.x(), -model.step_in_speed, 1e-6);
}

TEST(LowLevel, AtTheirRestartNoRobotClosesOnTheBallInsideTheRulesDistance) {
  ArplWorld w;
  w.game.play = PlayState::Stopped;
  w.game.side = SetPieceSide::Theirs;
  w.game.set_piece = SetPiece::FreeKick;
  const LowLevelModel model;
  const PsiResult through_the_ball = moving({3.0, 0.0});
  test::place(w, ObjectKind::Ball, 0, model.restart_keep_out + 0.5, 0.0);
  const MotionCommand outside = make_motion(AtomicDecision::Move, through_the_ball, w, test::small_theta(), model);
  EXPECT_NEAR(outside.velocity.x(), std::sqrt(2.0 * model.place_deceleration * 0.5), 1e-9);
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  const MotionCommand inside = make_motion(AtomicDecision::Move, through_the_ball, w, test::small_theta(), model);
  EXPECT_NEAR(inside.velocity.x(), -model.leave_speed, 1e-9);  // out, straight away from the ball
  // At our own restart the taker walks up to the ball.
  w.game.side = SetPieceSide::Ours;
  const MotionCommand ours = make_motion(AtomicDecision::Move, through_the_ball, w, test::small_theta(), model);
  EXPECT_GT(ours.velocity.x(), 1.0);
}

TEST(LowLevel, AtTheirRestartTheKeeperInItsGoalMouthMayStayWithinTheDistance) {
  ArplWorld w;
  w.game.play = PlayState::Stopped;
  w.game.side = SetPieceSide::Theirs;
  w.game.set_piece = SetPiece::FreeKick;
  w.role = Role::Goalie;
  const LowLevelModel model;
  const PsiResult toward_the_ball = moving({1.0, 0.0});
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  test::place(w, ObjectKind::OwnGoal, 0, 0.3, 180.0);  // standing on its goal line (Law 13)
  EXPECT_GT(make_motion(AtomicDecision::Move, toward_the_ball, w, test::small_theta(), model).velocity.x(), 0.0);
  test::place(w, ObjectKind::OwnGoal, 0, model.keeper_line_reach + 1.0, 180.0);  // out of its goal: not exempt
  EXPECT_NEAR(make_motion(AtomicDecision::Move, toward_the_ball, w, test::small_theta(), model).velocity.x(),
              -model.leave_speed, 1e-9);
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

// Where the straight line along `v` from the robot comes nearest `at`.
double miss_distance(const Vec2& v, const Vec2& at) {
  const Vec2 d = v.normalized();
  return (at - std::max(0.0, at.dot(d)) * d).norm();
}

TEST(LowLevel, ATakerWalkingToItsPlaceBehindTheBallGoesRoundItNotThroughIt) {
  // A free kick in midfield: the taker's place 0.8 m behind the ball, the taker coming from
  // the far side, all in a line.
  const test::FieldPose me{1.2, 0.0, 180.0};
  ArplWorld w = test::on_field(me);
  test::place_at(w, ObjectKind::Ball, 0, me, 0.0, 0.0);
  test::place_at(w, ObjectKind::VirtualPoint, 0, me, -0.8, 0.0);
  const ArplObject& point = w.object(ObjectKind::VirtualPoint);
  const Vec2 place = polar_to_vec(point.distance, point.angle);
  const LowLevelModel model;
  const MotionCommand m = make_motion(AtomicDecision::Move, moving(place * 10.0), w, test::small_theta(), model, place);
  const ArplObject& ball = w.object(ObjectKind::Ball);
  const Vec2 ball_at = polar_to_vec(ball.distance, ball.angle);
  EXPECT_GE(miss_distance(m.velocity, ball_at), model.ball_keep_off - 1e-6);
  EXPECT_GT(m.speed, 2.0);  // round it at speed, not stopped before it
  // Going for the ball itself (MoveNHandleOn), or as the keeper in play, nothing is skirted;
  // the keeper walking to take a goal kick is kept off the ball like any taker.
  const MotionCommand collect =
      make_motion(AtomicDecision::MoveNHandleOn, moving(ball_at * 10.0), w, test::small_theta(), model, place);
  EXPECT_LT(miss_distance(collect.velocity, ball_at), 1e-6);
  ArplWorld keeper = w;
  keeper.role = Role::Goalie;
  keeper.game.play = PlayState::Running;
  const MotionCommand guard = make_motion(AtomicDecision::Move, moving(place * 10.0), keeper, test::small_theta(), model, place);
  EXPECT_LT(miss_distance(guard.velocity, ball_at), 1e-6);
  keeper.game.play = PlayState::Stopped;
  const MotionCommand taker = make_motion(AtomicDecision::Move, moving(place * 10.0), keeper, test::small_theta(), model, place);
  EXPECT_GE(miss_distance(taker.velocity, ball_at), model.ball_keep_off - 1e-6);
}

TEST(LowLevel, ADefenderCrossingToItsPlaceKeepsClearOfALooseBallOnItsWay) {
  // Running across its half to a place 6 m away, the ball 1.5 m ahead, 0.3 m off its way.
  const test::FieldPose me{-4.0, 3.0, -90.0};
  ArplWorld w = test::on_field(me);
  test::place_at(w, ObjectKind::Ball, 0, me, -4.3, 1.5);
  test::place_at(w, ObjectKind::VirtualPoint, 0, me, -4.0, -3.0);
  const ArplObject& point = w.object(ObjectKind::VirtualPoint);
  const Vec2 place = polar_to_vec(point.distance, point.angle);
  const LowLevelModel model;
  const MotionCommand m = make_motion(AtomicDecision::Move, moving(place), w, test::small_theta(), model, place);
  const ArplObject& ball = w.object(ObjectKind::Ball);
  const Vec2 ball_at = polar_to_vec(ball.distance, ball.angle);
  EXPECT_GE(miss_distance(m.velocity, ball_at), model.ball_keep_off - 1e-6);
  // It passes on its place's side: the ball lies right of its way, so it goes left of the ball.
  EXPECT_LT(ball_at.y(), 0.0);
  EXPECT_GT(ball_at.x() * m.velocity.y() - ball_at.y() * m.velocity.x(), 0.0);
  // A place beside the ball, within the keep-off, is the tree's choice and is gone to straight.
  test::place_at(w, ObjectKind::VirtualPoint, 0, me, -4.3, 1.1);
  const Vec2 beside = polar_to_vec(w.object(ObjectKind::VirtualPoint).distance, w.object(ObjectKind::VirtualPoint).angle);
  const MotionCommand there = make_motion(AtomicDecision::Move, moving(beside), w, test::small_theta(), model, beside);
  EXPECT_NEAR(normalize_deg(vec_angle_deg(there.velocity) - vec_angle_deg(beside)), 0.0, 1e-6);
}

}  // namespace
}  // namespace coulomb
