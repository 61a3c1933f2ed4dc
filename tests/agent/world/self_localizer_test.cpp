#include "coulomb/world/self_localizer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coulomb {
namespace {

constexpr double kDeg = kPi / 180.0;

// What a noise-free camera at `truth` reports: every point landmark and line of the map.
Observation frame_at(const FieldPose& truth, const FieldMap& map, double seconds, bool with_lines = true) {
  Observation obs;
  obs.stamp = Stamp::from_seconds(seconds);
  obs.vision_fresh = true;
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const ObjectKind kind = kind_of_slot(slot);
    if (const auto p = map.point(kind, index_in_kind(slot)))
      obs.objects[static_cast<std::size_t>(slot)] = ObservedObject::at(to_agent(truth, *p));
    else if (const auto l = map.line(kind); l && with_lines)
      obs.objects[static_cast<std::size_t>(slot)] = ObservedObject::at(to_agent(truth, FieldMap::foot(*l, truth.position)));
  }
  return obs;
}

LocalizationConfig config_for(Localization method) {
  LocalizationConfig c;
  c.method = method;
  c.seed = 7;
  return c;
}

void expect_pose_near(const PoseEstimate& e, const FieldPose& truth, double metres, double degrees) {
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.pose.position.x(), truth.position.x(), metres);
  EXPECT_NEAR(e.pose.position.y(), truth.position.y(), metres);
  EXPECT_NEAR(std::remainder(e.pose.heading - truth.heading, 2.0 * kPi), 0.0, degrees * kDeg);
}

TEST(SelfLocalizer, ArplHasNoLocalizerAndEveryAbsoluteMethodHasOne) {
  EXPECT_EQ(make_self_localizer(config_for(Localization::Arpl)), nullptr);
  for (Localization m : {Localization::TwoFlag, Localization::Trilateration, Localization::ParticleFilter})
    EXPECT_NE(make_self_localizer(config_for(m)), nullptr);
}

TEST(SelfLocalizer, TwoPointsSeenAtTheirTrueBearingsGiveTheExactPose) {
  const FieldPose truth{Vec2(-3.0, 2.0), 40.0 * kDeg};
  const Vec2 m1(-9.0, 0.0), m2(0.0, 0.0);
  const auto pose = pose_from_two_points(m1, to_agent(truth, m1), m2, to_agent(truth, m2));
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x(), -3.0, 1e-9);
  EXPECT_NEAR(pose->position.y(), 2.0, 1e-9);
  EXPECT_NEAR(pose->heading, truth.heading, 1e-9);
  EXPECT_FALSE(pose_from_two_points(m1, to_agent(truth, m1), m1 + Vec2(0.1, 0.0), to_agent(truth, m1 + Vec2(0.1, 0.0))));
}

TEST(SelfLocalizer, EachMethodFindsTheTruePoseFromANoiseFreeFrame) {
  const FieldMap map;
  const FieldPose truth{Vec2(2.5, -1.5), -120.0 * kDeg};
  for (Localization m : {Localization::TwoFlag, Localization::Trilateration}) {
    auto localizer = make_self_localizer(config_for(m));
    expect_pose_near(localizer->update(frame_at(truth, map, 1.0), 0.0), truth, 1e-6, 1e-6);
  }
}

TEST(SelfLocalizer, WithoutLandmarksTheFixedPoseIsCarriedByOdometry) {
  const FieldMap map;
  auto localizer = make_self_localizer(config_for(Localization::TwoFlag));
  FieldPose truth{Vec2(0.0, 0.0), 0.0};
  ASSERT_TRUE(localizer->update(frame_at(truth, map, 0.0), 0.0).valid);
  Observation blind;
  blind.vision_fresh = true;
  blind.odometry = {true, 1.0, 0.0, 0.0};  // 1 m/s straight ahead, for half a second
  const PoseEstimate& e = localizer->update(blind, 0.5);
  expect_pose_near(e, {Vec2(0.5, 0.0), 0.0}, 1e-9, 1e-9);
  EXPECT_DOUBLE_EQ(e.since_fix, 0.5);
}

TEST(SelfLocalizer, NothingIsKnownBeforeTheFirstFixOrAfterTheRobotWasMoved) {
  const FieldMap map;
  auto localizer = make_self_localizer(config_for(Localization::TwoFlag));
  Observation one_flag;
  one_flag.vision_fresh = true;
  one_flag.objects[static_cast<std::size_t>(slot_of(ObjectKind::CenterMark, 0))] = ObservedObject::at(Vec2(2.0, 0.0));
  EXPECT_FALSE(localizer->update(one_flag, 0.0).valid);  // one flag gives no pose
  ASSERT_TRUE(localizer->update(frame_at({Vec2(1.0, 1.0), 0.0}, map, 0.1), 0.1).valid);
  one_flag.relocated = true;
  EXPECT_FALSE(localizer->update(one_flag, 0.1).valid);
}

TEST(SelfLocalizer, TrilaterationRefusesLandmarksOnOneLine) {
  // Both goals and the centre mark lie on the field's long axis: the side is open.
  const FieldMap map;
  const FieldPose truth{Vec2(1.0, 3.0), 0.3};
  Observation obs;
  obs.vision_fresh = true;
  for (ObjectKind k : {ObjectKind::OwnGoal, ObjectKind::OppGoal, ObjectKind::CenterMark})
    obs.objects[static_cast<std::size_t>(slot_of(k, 0))] = ObservedObject::at(to_agent(truth, *map.point(k, 0)));
  auto localizer = make_self_localizer(config_for(Localization::Trilateration));
  EXPECT_FALSE(localizer->update(obs, 0.0).valid);
  obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Corner, 3))] = ObservedObject::at(to_agent(truth, *map.point(ObjectKind::Corner, 3)));
  expect_pose_near(localizer->update(obs, 0.0), truth, 1e-6, 1e-6);
}

TEST(SelfLocalizer, TheParticleFilterFindsTheRobotFromAnywhereAndFollowsIt) {
  const FieldMap map;
  auto localizer = make_self_localizer(config_for(Localization::ParticleFilter));
  FieldPose truth{Vec2(-4.0, 2.0), 100.0 * kDeg};
  const Odometry forward{true, 1.0, 0.0, 0.2};
  for (int k = 0; k < 90; ++k) {  // three seconds at 30 Hz, driving a curve
    truth = dead_reckon(truth, forward, 1.0 / 30.0);
    localizer->update([&] {
      Observation o = frame_at(truth, map, k / 30.0);
      o.odometry = forward;
      return o;
    }(), 1.0 / 30.0);
  }
  Observation last = frame_at(truth, map, 3.0);
  last.odometry = forward;
  expect_pose_near(localizer->update(last, 1.0 / 30.0), truth, 0.1, 2.0);
}

TEST(SelfLocalizer, TheParticleFilterIsSeededAndACopyContinuesExactly) {
  const FieldMap map;
  auto a = make_self_localizer(config_for(Localization::ParticleFilter));
  auto b = make_self_localizer(config_for(Localization::ParticleFilter));
  const FieldPose truth{Vec2(3.0, -2.0), 0.5};
  for (int k = 0; k < 5; ++k) {
    a->update(frame_at(truth, map, k / 30.0), 1.0 / 30.0);
    b->update(frame_at(truth, map, k / 30.0), 1.0 / 30.0);
  }
  auto copy = a->clone();
  for (int k = 5; k < 10; ++k) {
    const Observation o = frame_at(truth, map, k / 30.0);
    const PoseEstimate ea = a->update(o, 1.0 / 30.0), eb = b->update(o, 1.0 / 30.0), ec = copy->update(o, 1.0 / 30.0);
    EXPECT_EQ(ea.pose.position, eb.pose.position);
    EXPECT_EQ(ea.pose.position, ec.pose.position);
    EXPECT_EQ(ea.pose.heading, ec.pose.heading);
  }
}

}  // namespace
}  // namespace coulomb
