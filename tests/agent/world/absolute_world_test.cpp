#include "coulomb/world/absolute_world.h"

#include <gtest/gtest.h>

namespace coulomb {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Rig {
  FieldMap map;
  AbsoluteWorld world{map, AbsoluteTrackModel{}};
  ArplScale scale{0.26, 20.0};
  ArplWorld out;
  Observation obs;
  Rig() { obs.vision_fresh = true; }
  const ArplWorld& express(const FieldPose& pose, double dt = 1.0 / 30.0) {
    world.express({true, pose, 0.0}, obs, dt, scale, out);
    return out;
  }
};

TEST(AbsoluteWorld, LandmarksComeFromTheMapThroughThePoseSeenOrNot) {
  Rig rig;
  // At the centre facing the opponent goal: the own goal is 9 m behind, though nobody saw it.
  const ArplWorld& w = rig.express({Vec2(0.0, 0.0), 0.0});
  const ArplObject& own = w.object(ObjectKind::OwnGoal);
  ASSERT_TRUE(own.known());
  EXPECT_FALSE(own.visible);
  EXPECT_NEAR(own.distance, 9.0, 1e-9);
  EXPECT_NEAR(std::abs(own.angle), 180.0, 1e-9);
  EXPECT_NEAR(w.object(ObjectKind::LeftLine).distance, 6.0, 1e-9);
  EXPECT_NEAR(w.object(ObjectKind::LeftLine).angle, 90.0, 1e-9);
}

TEST(AbsoluteWorld, ASeenBallIsKeptInTheFieldAndTurnsAsTheAgentTurns) {
  Rig rig;
  rig.obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Ball, 0))] = ObservedObject::at(Vec2(2.0, 0.0));
  const ArplWorld& seen = rig.express({Vec2(1.0, 1.0), 0.0});
  EXPECT_NEAR(seen.object(ObjectKind::Ball).distance, 2.0, 1e-9);
  EXPECT_TRUE(seen.object(ObjectKind::Ball).visible);
  // Out of sight, the agent turned a quarter left: the still ball is now on its right.
  rig.obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Ball, 0))] = ObservedObject{};
  const ArplWorld& turned = rig.express({Vec2(1.0, 1.0), 90.0 * kDeg});
  const ArplObject& ball = turned.object(ObjectKind::Ball);
  ASSERT_TRUE(ball.known());
  EXPECT_FALSE(ball.visible);
  EXPECT_NEAR(ball.distance, 2.0, 1e-9);
  EXPECT_NEAR(ball.angle, -90.0, 1e-9);
}

TEST(AbsoluteWorld, AnUnseenBallIsForgottenAfterItsLifetime) {
  Rig rig;
  rig.obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Ball, 0))] = ObservedObject::at(Vec2(2.0, 0.0));
  rig.express({Vec2(0.0, 0.0), 0.0});
  rig.obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Ball, 0))] = ObservedObject{};
  EXPECT_TRUE(rig.express({Vec2(0.0, 0.0), 0.0}, 1.0).object(ObjectKind::Ball).known());
  EXPECT_FALSE(rig.express({Vec2(0.0, 0.0), 0.0}, 1.0).object(ObjectKind::Ball).known());  // 2 s > 1.5 s
}

TEST(AbsoluteWorld, WithoutAPoseTheWorldKnowsNothing) {
  Rig rig;
  rig.obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Ball, 0))] = ObservedObject::at(Vec2(2.0, 0.0));
  rig.out.objects[static_cast<std::size_t>(slot_of(ObjectKind::OwnGoal, 0))].source = ObjectSource::Vision;
  rig.world.express(PoseEstimate{}, rig.obs, 0.1, rig.scale, rig.out);
  for (const ArplObject& o : rig.out.objects) EXPECT_FALSE(o.known());
}

}  // namespace
}  // namespace coulomb
