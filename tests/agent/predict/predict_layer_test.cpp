#include "coulomb/predict/predict_layer.h"

#include <gtest/gtest.h>

namespace coulomb {
namespace {

constexpr int kBall = slot_of(ObjectKind::Ball, 0);
constexpr double kDt = 1.0 / 30.0;

Observation observe(int cycle, bool seen, double distance, double angle = 0.0) {
  Observation o;
  o.stamp = Stamp::from_seconds(cycle * kDt);
  o.odometry.valid = true;  // standing still
  if (seen) o.objects[kBall] = ObservedObject::at(Polar{distance, angle});
  return o;
}

TEST(PredictLayer, TracksAMovingBallAndPredictsNStepsAhead) {
  PredictConfig config;
  config.steps_ahead = 15;
  PredictLayer p(config);
  FaultReports faults;
  // The ball rolls straight away at 1.5 m/s.
  for (int c = 0; c < 60; ++c) p.update(observe(c, true, 2.0 + 1.5 * c * kDt), faults);
  EXPECT_TRUE(faults.empty());
  const TrackedObject& ball = p.prediction().objects[kBall];
  EXPECT_EQ(ball.source, TrackSource::Measured);
  EXPECT_NEAR(ball.velocity.x(), 1.5, 0.05);
  const double now = 2.0 + 1.5 * 59 * kDt;
  EXPECT_NEAR(ball.now.distance, now, 0.02);
  EXPECT_NEAR(ball.ahead.distance, now + 1.5 * 15 * kDt, 0.05);
}

TEST(PredictLayer, ReplacesAnOutlierByTheMeanOfLastValidAndPredictedAndReportsIt) {
  PredictLayer p(PredictConfig{});
  FaultReports faults;
  for (int c = 0; c < 30; ++c) p.update(observe(c, true, 3.0), faults);
  ASSERT_TRUE(faults.empty());
  const Prediction& out = p.update(observe(30, true, 6.0), faults);  // 3 m off: a bad frame
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::PredictionDiscrepancy);
  EXPECT_EQ(faults[0].reporter, LayerId::Predict);
  EXPECT_EQ(faults[0].slot, kBall);
  EXPECT_NEAR(faults[0].value, 3.0, 0.01);
  const TrackedObject& ball = out.objects[kBall];
  EXPECT_EQ(ball.source, TrackSource::Replaced);
  // last valid 3.0 and predicted 3.0 average to 3.0: the spike is gone.
  EXPECT_NEAR(ball.now.distance, 3.0, 0.01);
  EXPECT_GT(ball.noise_factor, 0.0);
}

TEST(PredictLayer, TheReplacementIsTheMidpointOfLastValidAndPredictedForAMovingBall) {
  PredictLayer p(PredictConfig{});
  FaultReports faults;
  // 1.5 m/s away from the agent: prediction and last valid value differ by one step.
  for (int c = 0; c < 60; ++c) p.update(observe(c, true, 2.0 + 1.5 * c * kDt), faults);
  ASSERT_TRUE(faults.empty());
  const double last_valid = 2.0 + 1.5 * 59 * kDt;
  const double predicted = last_valid + 1.5 * kDt;
  const TrackedObject& ball = p.update(observe(60, true, last_valid + 4.0), faults).objects[kBall];
  ASSERT_EQ(ball.source, TrackSource::Replaced);
  // The filter takes the midpoint (last valid + predicted) / 2 as its measurement: the
  // estimate lands between the two, nowhere near the outlier.
  EXPECT_GT(ball.now.distance, last_valid - 0.02);
  EXPECT_LT(ball.now.distance, predicted + 0.02);
}

TEST(PredictLayer, FollowsAnObjectThatReallyMovedAfterRepeatedDiscrepancies) {
  PredictConfig config;
  config.max_replacements = 3;
  PredictLayer p(config);
  FaultReports faults;
  for (int c = 0; c < 30; ++c) p.update(observe(c, true, 3.0), faults);
  for (int c = 30; c < 33; ++c) EXPECT_EQ(p.update(observe(c, true, 6.0), faults).objects[kBall].source, TrackSource::Replaced);
  const TrackedObject& ball = p.update(observe(33, true, 6.0), faults).objects[kBall];
  EXPECT_EQ(ball.source, TrackSource::Measured);
  EXPECT_NEAR(ball.now.distance, 6.0, 1e-9);
  EXPECT_EQ(faults.size(), 3u);
}

TEST(PredictLayer, CoastsOnThePredictionThenForgetsALostObject) {
  PredictConfig config;
  config.ball_lifetime = 0.5;
  PredictLayer p(config);
  FaultReports faults;
  for (int c = 0; c < 30; ++c) p.update(observe(c, true, 2.0), faults);
  EXPECT_EQ(p.update(observe(31, false, 0.0), faults).objects[kBall].source, TrackSource::Predicted);
  EXPECT_EQ(p.update(observe(60, false, 0.0), faults).objects[kBall].source, TrackSource::None);
}

TEST(PredictLayer, EgoMotionMovesStaticObjectsInTheAgentFrame) {
  PredictLayer p(PredictConfig{});
  FaultReports faults;
  Observation o = observe(0, true, 4.0);
  p.update(o, faults);
  // The agent drives toward the object at 1 m/s for 30 cycles without seeing it.
  for (int c = 1; c <= 30; ++c) {
    Observation blind = observe(c, false, 0.0);
    blind.odometry = {true, 1.0, 0.0, 0.0};
    p.update(blind, faults);
  }
  EXPECT_NEAR(p.prediction().objects[kBall].now.distance, 3.0, 1e-6);
}

TEST(PredictLayer, RestartForgetsEveryTrack) {
  PredictLayer p(PredictConfig{});
  FaultReports faults;
  p.update(observe(0, true, 2.0), faults);
  p.restart();
  EXPECT_EQ(p.prediction().objects[kBall].source, TrackSource::None);
}

}  // namespace
}  // namespace coulomb
