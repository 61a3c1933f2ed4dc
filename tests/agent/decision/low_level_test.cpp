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
  EXPECT_NEAR(m.omega, std::min(model.max_omega, model.heading_gain * deg_to_rad(30.0)), 1e-12);
  EXPECT_TRUE(m.handler_on);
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
