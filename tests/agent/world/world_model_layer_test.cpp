#include "coulomb/world/world_model_layer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_world.h"

namespace coulomb {
namespace {

struct Rig {
  WorldModelLayer layer{WorldModelConfig{}, ArplScale(0.26, 20.0), Role::Player, 0, 2};
  Observation obs;
  Prediction prediction;
  Rig() { obs.game.play = PlayState::Running; }
  void track(ObjectKind kind, int index, double distance, double angle, Vec2 velocity = {0.0, 0.0}) {
    TrackedObject& t = prediction.objects[static_cast<std::size_t>(slot_of(kind, index))];
    t.source = TrackSource::Measured;
    t.now = t.ahead = {distance, angle};
    t.velocity = velocity;
  }
  const ArplWorld& cycle(double seconds) {
    obs.stamp = prediction.stamp = Stamp::from_seconds(seconds);
    return layer.update(obs, prediction);
  }
};

TEST(WorldModelLayer, BallRankCountsTheTeammatesNearerTheBall) {
  Rig rig;
  rig.track(ObjectKind::Ball, 0, 3.0, 0.0);
  rig.track(ObjectKind::Teammate, 0, 5.0, 60.0);  // 4.4 m from the ball
  EXPECT_EQ(rig.cycle(1.0).ball_rank, 0);
  rig.track(ObjectKind::Teammate, 1, 2.0, 20.0);  // 1.3 m from the ball
  EXPECT_EQ(rig.cycle(1.1).ball_rank, 1);
}

TEST(WorldModelLayer, ALostGoalAndLineAreTheMirrorImagesOfTheirCounterpartsThroughTheCentre) {
  Rig rig;
  // Deep in the other half at (6, 2), facing the opponent goal: the own goal is out of sight.
  rig.track(ObjectKind::OppGoal, 0, std::hypot(3.0, 2.0), rad_to_deg(std::atan2(-2.0, 3.0)));
  rig.track(ObjectKind::OppGoalLine, 0, 3.0, 0.0);
  rig.track(ObjectKind::CenterMark, 0, std::hypot(6.0, 2.0), rad_to_deg(std::atan2(-2.0, -6.0)));
  const ArplWorld& w = rig.cycle(1.0);
  const ArplObject& own = w.object(ObjectKind::OwnGoal);
  ASSERT_TRUE(own.known());
  EXPECT_FALSE(own.visible);
  const Vec2 goal = polar_to_vec(own.distance, own.angle);  // (-9, 0) seen from (6, 2)
  EXPECT_NEAR(goal.x(), -15.0, 1e-9);
  EXPECT_NEAR(goal.y(), -2.0, 1e-9);
  const ArplObject& line = w.object(ObjectKind::OwnGoalLine);
  ASSERT_TRUE(line.known());
  EXPECT_NEAR(line.distance, 15.0, 1e-9);
  EXPECT_NEAR(std::abs(line.angle), 180.0, 1e-9);
  // Seen, a landmark is taken as seen.
  rig.track(ObjectKind::OwnGoal, 0, 14.0, 170.0);
  EXPECT_NEAR(rig.cycle(1.1).object(ObjectKind::OwnGoal).distance, 14.0, 1e-12);
}

TEST(WorldModelLayer, ThePassTargetIsTheMostForwardTeammateWithAFreeLane) {
  Rig rig;
  rig.track(ObjectKind::OppGoal, 0, 8.0, 0.0);
  rig.track(ObjectKind::Teammate, 0, 4.0, 0.0);   // straight at the goal ...
  rig.track(ObjectKind::Teammate, 1, 5.0, 50.0);  // ... or to the side, still forward
  rig.track(ObjectKind::Teammate, 2, 3.0, 180.0);  // never back
  EXPECT_EQ(rig.cycle(1.0).pass_target, 0);
  rig.track(ObjectKind::Opponent, 0, 2.0, 3.0);   // an opponent in the forward lane
  EXPECT_EQ(rig.cycle(1.1).pass_target, 1);
  rig.track(ObjectKind::Opponent, 1, 2.5, 48.0);  // and in the other
  EXPECT_EQ(rig.cycle(1.2).pass_target, -1);
}

TEST(WorldModelLayer, ARestartStaysWhoseItIsAfterStartUntilTheBallMovesOrTheRulesTimeIsOut) {
  Rig rig;
  rig.track(ObjectKind::Ball, 0, 4.0, 0.0);
  rig.obs.game.set_piece = SetPiece::FreeKick;
  rig.obs.game.side = SetPieceSide::Theirs;
  EXPECT_EQ(rig.cycle(10.0).game.side, SetPieceSide::Theirs);
  EXPECT_EQ(rig.cycle(16.9).game.side, SetPieceSide::Theirs);
  EXPECT_EQ(rig.cycle(17.1).game.side, SetPieceSide::None);  // 7 s: in play
  EXPECT_EQ(rig.cycle(17.2).game.set_piece, SetPiece::None);  // and stays so
  rig.obs.game.play = PlayState::Stopped;                      // the next restart
  EXPECT_EQ(rig.cycle(20.0).game.side, SetPieceSide::Theirs);
  rig.obs.game.play = PlayState::Running;
  EXPECT_EQ(rig.cycle(21.0).game.side, SetPieceSide::Theirs);
  rig.track(ObjectKind::Ball, 0, 4.0, 0.0, {3.0, 0.0});        // kicked: fast for three cycles
  EXPECT_EQ(rig.cycle(21.1).game.side, SetPieceSide::Theirs);  // one noisy estimate is not a kick
  EXPECT_EQ(rig.cycle(21.13).game.side, SetPieceSide::Theirs);
  EXPECT_EQ(rig.cycle(21.17).game.side, SetPieceSide::None);
}

TEST(WorldModelLayer, CarriedIsTheOdometryDistanceSinceTheBallEnteredTheHandler) {
  Rig rig;
  rig.obs.odometry = {true, 2.0, 0.0, 0.0};
  EXPECT_EQ(rig.cycle(0.0).carried, 0.0);
  rig.obs.status.ball_in_handler = true;
  rig.cycle(1.0);
  for (int k = 1; k <= 30; ++k) rig.cycle(1.0 + k / 30.0);
  EXPECT_NEAR(rig.cycle(2.0 + 1 / 30.0).carried, 2.0 + 2.0 / 30.0, 1e-6);
  rig.obs.odometry = {true, 0.0, 0.0, 1.0};  // turning on the spot adds nothing
  EXPECT_NEAR(rig.cycle(2.1).carried, 2.0 + 2.0 / 30.0, 1e-6);
  rig.obs.status.ball_in_handler = false;
  EXPECT_EQ(rig.cycle(2.2).carried, 0.0);
}

TEST(WorldModelLayer, AnAbsoluteWorldModelPlacesAHiddenGoalThroughItsPoseAndACopyKeepsThatPose) {
  WorldModelConfig config;
  config.localization.method = Localization::TwoFlag;
  WorldModelLayer layer(config, ArplScale(0.26, 20.0), Role::Player, 0, 2);
  Observation obs;
  obs.vision_fresh = true;
  Prediction prediction;
  // At (-3, 0) facing the opponent goal: the centre mark 3 m ahead and the own-right corner.
  obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::CenterMark, 0))] = ObservedObject::at(Vec2(3.0, 0.0));
  obs.objects[static_cast<std::size_t>(slot_of(ObjectKind::Corner, 0))] = ObservedObject::at(Vec2(-6.0, -6.0));
  obs.stamp = prediction.stamp = Stamp::from_seconds(1.0);
  const ArplWorld& w = layer.update(obs, prediction);
  ASSERT_NE(layer.pose(), nullptr);
  ASSERT_TRUE(layer.pose()->valid);
  const ArplObject& goal = w.object(ObjectKind::OppGoal);
  ASSERT_TRUE(goal.known());  // never seen: the map and the pose place it
  EXPECT_NEAR(goal.distance, 12.0, 1e-9);
  EXPECT_NEAR(goal.angle, 0.0, 1e-9);
  const WorldModelLayer copy(layer);
  EXPECT_EQ(copy.pose()->pose.position, layer.pose()->pose.position);
  EXPECT_EQ(WorldModelLayer(WorldModelConfig{}, ArplScale(0.26, 20.0), Role::Player, 0, 2).pose(), nullptr);  // ARPL has no pose
}

}  // namespace
}  // namespace coulomb
