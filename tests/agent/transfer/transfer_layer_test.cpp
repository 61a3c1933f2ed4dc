#include "coulomb/transfer/transfer_layer.h"

#include <gtest/gtest.h>

#include <limits>

#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

RawPercepts frame(double t, std::initializer_list<VisionObject> objects) {
  RawPercepts p;
  p.stamp = Stamp::from_seconds(t);
  p.vision_fresh = true;
  p.encoders.fresh = true;  // standing still
  for (const auto& o : objects) p.vision.push_back(o);
  return p;
}

const ObservedObject& at(const Observation& o, ObjectKind kind, int index = 0) { return o.objects[slot_of(kind, index)]; }

int count(const FaultReports& f, FaultKind kind) {
  int n = 0;
  for (const auto& r : f) n += r.kind == kind;
  return n;
}

TEST(TransferLayer, ParsesVisionTunnelObjectsIntoStandardSlots) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  const Observation& o = t.parse(frame(0.0, {{VisionId::Ball, 2.0, 10.0},
                                             {VisionId::OpGoalLeft, 5.0, 11.0},
                                             {VisionId::OpGoalRight, 5.0, -11.0},
                                             {VisionId::LeftOut, 3.0, 90.0},
                                             {VisionId::OpRightCorner, 7.0, -40.0},
                                             {VisionId::OpPlayer, 4.0, 30.0},
                                             {VisionId::OpPlayer, 6.0, -30.0}}),
                                 faults);
  EXPECT_TRUE(faults.empty());
  EXPECT_TRUE(at(o, ObjectKind::Ball).seen);
  EXPECT_NEAR(at(o, ObjectKind::Ball).polar.distance, 2.0, 1e-12);
  // The goal is the midpoint of its two posts.
  EXPECT_NEAR(at(o, ObjectKind::OppGoal).polar.angle, 0.0, 1e-9);
  EXPECT_NEAR(at(o, ObjectKind::OppGoal).polar.distance, 5.0 * std::cos(deg_to_rad(11.0)), 1e-9);
  EXPECT_TRUE(at(o, ObjectKind::LeftLine).seen);
  EXPECT_TRUE(at(o, ObjectKind::Corner, 2).seen);
  EXPECT_TRUE(at(o, ObjectKind::Opponent, 0).seen);
  EXPECT_TRUE(at(o, ObjectKind::Opponent, 1).seen);
  EXPECT_FALSE(at(o, ObjectKind::Opponent, 2).seen);
}

TEST(TransferLayer, RejectsNaNInfAndOutOfRangeWithAFaultInsteadOfPassingThemOn) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  const Observation& o = t.parse(frame(0.0, {{VisionId::Ball, kNaN, 0.0},
                                             {VisionId::OpGoalLeft, kInf, 3.0},
                                             {VisionId::TmPlayer, 50.0, 0.0},
                                             {VisionId::OpPlayer, -1.0, 0.0},
                                             {VisionId::Center, 3.0, kNaN},
                                             {VisionId::MidLine, 2.0, 720.0}}),
                                 faults);
  EXPECT_EQ(count(faults, FaultKind::NotANumber), 2);
  EXPECT_EQ(count(faults, FaultKind::Infinite), 1);
  EXPECT_EQ(count(faults, FaultKind::OutOfRange), 3);
  for (const auto& f : faults) {
    EXPECT_EQ(f.reporter, LayerId::Transfer);
    EXPECT_EQ(f.channel, Channel::Vision);
  }
  for (const ObservedObject& obj : o.objects) EXPECT_FALSE(obj.seen);
}

TEST(TransferLayer, RejectsAnUnknownVisionIdWithAFault) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  t.parse(frame(0.0, {{static_cast<VisionId>(77), 1.0, 0.0}}), faults);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::OutOfRange);
}

TEST(TransferLayer, AnImpossibleJumpIsReportedAndDroppedUntilItPersists) {
  TransferConfig config;
  config.jump_reject_limit = 2;
  TransferLayer t(config);
  FaultReports faults;
  t.parse(frame(0.0, {{VisionId::Center, 3.0, 0.0}}), faults);
  const double dt = 1.0 / 30.0;
  // The centre mark cannot move 4 m in one frame while the robot stands still.
  const Observation& o1 = t.parse(frame(dt, {{VisionId::Center, 7.0, 0.0}}), faults);
  EXPECT_FALSE(at(o1, ObjectKind::CenterMark).seen);
  ASSERT_EQ(count(faults, FaultKind::ImpossibleJump), 1);
  EXPECT_EQ(faults[0].slot, slot_of(ObjectKind::CenterMark, 0));
  t.parse(frame(2 * dt, {{VisionId::Center, 7.0, 0.0}}), faults);
  const Observation& o3 = t.parse(frame(3 * dt, {{VisionId::Center, 7.0, 0.0}}), faults);
  EXPECT_TRUE(at(o3, ObjectKind::CenterMark).seen);  // third time in a row: it really is there
  EXPECT_EQ(count(faults, FaultKind::ImpossibleJump), 2);
}

TEST(TransferLayer, WhenEveryLandmarkJumpsTheAgentWasMovedNotTheField) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  t.parse(frame(0.0, {{VisionId::Center, 3.0, 0.0}, {VisionId::OpGoalLeft, 6.0, 10.0}, {VisionId::OpGoalRight, 6.0, -10.0},
                      {VisionId::LeftOut, 2.0, 90.0}, {VisionId::OpOut, 7.0, 0.0}}),
          faults);
  // Carried 3 m back: everything ahead is 3 m farther at once; the side line is where it was.
  const Observation& o = t.parse(frame(1.0 / 30, {{VisionId::Center, 6.0, 0.0}, {VisionId::OpGoalLeft, 9.0, 7.0},
                                                  {VisionId::OpGoalRight, 9.0, -7.0}, {VisionId::LeftOut, 2.0, 90.0},
                                                  {VisionId::OpOut, 10.0, 0.0}}),
                                 faults);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::ImpossibleJump);
  EXPECT_EQ(faults[0].slot, -1);
  EXPECT_TRUE(o.relocated);
  EXPECT_TRUE(at(o, ObjectKind::CenterMark).seen);
  EXPECT_TRUE(at(o, ObjectKind::OppGoal).seen);
}

TEST(TransferLayer, MedianFilterRemovesASingleFrameSpike) {
  TransferConfig config;
  config.jump_margin = 5.0;  // let the spike through the jump test to reach the filter
  TransferLayer t(config);
  FaultReports faults;
  const double dt = 1.0 / 30.0;
  t.parse(frame(0, {{VisionId::Ball, 2.0, 0.0}}), faults);
  t.parse(frame(dt, {{VisionId::Ball, 2.0, 0.0}}), faults);
  const Observation& spike = t.parse(frame(2 * dt, {{VisionId::Ball, 2.6, 0.0}}), faults);
  EXPECT_NEAR(at(spike, ObjectKind::Ball).polar.distance, 2.0, 1e-12);
  const Observation& after = t.parse(frame(3 * dt, {{VisionId::Ball, 2.0, 0.0}}), faults);
  EXPECT_NEAR(at(after, ObjectKind::Ball).polar.distance, 2.0, 1e-12);
}

TEST(TransferLayer, RobotsKeepTheirSlotsFromFrameToFrame) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  const double dt = 1.0 / 30.0;
  t.parse(frame(0, {{VisionId::OpPlayer, 2.0, 0.0}, {VisionId::OpPlayer, 5.0, 90.0}}), faults);
  // Same robots, listed in the other order and slightly moved.
  const Observation& o = t.parse(frame(dt, {{VisionId::OpPlayer, 5.05, 90.0}, {VisionId::OpPlayer, 2.05, 1.0}}), faults);
  EXPECT_NEAR(at(o, ObjectKind::Opponent, 0).polar.distance, 2.05, 1e-9);
  EXPECT_NEAR(at(o, ObjectKind::Opponent, 1).polar.distance, 5.05, 1e-9);
}

TEST(TransferLayer, EncodersGiveOdometryAndBadEncodersAFault) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  RawPercepts p = frame(0, {});
  p.encoders.speeds = t.kinematics().inverse({1.0, 0.5, 0.2});
  const Observation& o = t.parse(p, faults);
  EXPECT_TRUE(o.odometry.valid);
  EXPECT_NEAR(o.odometry.vx, 1.0, 1e-12);
  EXPECT_NEAR(o.odometry.omega, 0.2, 1e-12);
  p.encoders.speeds[1] = kNaN;
  const Observation& bad = t.parse(p, faults);
  EXPECT_FALSE(bad.odometry.valid);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].channel, Channel::Encoders);
}

TEST(TransferLayer, CorruptDatagramsAreFaultsAndGoodOnesBecomeNews) {
  TransferConfig config;
  config.player_number = 2;
  TransferLayer t(config);
  FaultReports faults;
  RawPercepts p = frame(0, {});
  p.datagrams.push_back(encode_datagram(CoachDatagram{2, StrategyData{3}}));
  p.datagrams.push_back(encode_datagram(CoachDatagram{4, StrategyData{1}}));  // for someone else
  p.datagrams.push_back(encode_datagram(PlayerDatagram{5, BallOwningData{true}}));
  RawDatagram broken = encode_datagram(CoachDatagram{0, BravityCoeffData{2.0, 2.0}});
  broken.bytes[6] ^= 0xff;
  p.datagrams.push_back(broken);
  const Observation& o = t.parse(p, faults);
  ASSERT_TRUE(o.intranet.strategy.has_value());
  EXPECT_EQ(*o.intranet.strategy, 3);
  EXPECT_TRUE(o.intranet.teammate_owns_ball);
  EXPECT_FALSE(o.intranet.bravity.has_value());
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::CorruptDatagram);
}

TEST(TransferLayer, ACorruptMotionCommandNeverReachesTheMotors) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  MotionCommand m;
  m.velocity = {1.0, 0.0};
  for (int i = 0; i < 30; ++i) t.encode(m, 1.0 / 30.0, faults);
  ASSERT_TRUE(faults.empty());
  m.omega = kNaN;
  const ActuatorCommand out = t.encode(m, 1.0 / 30.0, faults);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::CorruptCommand);
  for (double w : out.wheel_speeds) EXPECT_TRUE(std::isfinite(w));
  for (double w : t.last_wheel_targets()) EXPECT_EQ(w, 0.0);
  EXPECT_FALSE(out.kick);
}

TEST(TransferLayer, EncodeTurnsAMotionCommandIntoLimitedWheelSpeeds) {
  TransferLayer t(TransferConfig{});
  FaultReports faults;
  MotionCommand m;
  m.velocity = {0.5, 0.0};
  ActuatorCommand out;
  for (int i = 0; i < 60; ++i) out = t.encode(m, 1.0 / 30.0, faults);
  const BodyTwist achieved = t.kinematics().forward(out.wheel_speeds);
  EXPECT_NEAR(achieved.vx, 0.5, 1e-9);
  EXPECT_NEAR(achieved.vy, 0.0, 1e-9);
}

}  // namespace
}  // namespace coulomb
