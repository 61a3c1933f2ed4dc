#include "coulomb/env/localization_drill.h"

#include <gtest/gtest.h>

#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

DrillConfig drill(DrillTask task, Localization method, double dropout = 0.0, std::uint64_t seed = 3) {
  DrillConfig c;
  c.scene = load_scene_config(std::string(COULOMB_SOURCE_DIR) + "/configs/scenes/msl.xml");
  c.team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/localization-drills.xml");
  c.task = task;
  c.localization = method;
  c.landmark_dropout = dropout;
  c.seed = seed;
  return c;
}

TEST(LocalizationDrill, TheSameSeedAndMethodGiveTheSameDrill) {
  const DrillResult a = run_drill(drill(DrillTask::GoToPosition, Localization::ParticleFilter, 0.3));
  const DrillResult b = run_drill(drill(DrillTask::GoToPosition, Localization::ParticleFilter, 0.3));
  EXPECT_EQ(a.error, b.error);
  EXPECT_EQ(a.pose_error, b.pose_error);
  EXPECT_EQ(a.cycles, b.cycles);
}

TEST(LocalizationDrill, EveryMethodStartsFromTheSameFrame) {
  // Same seed: the same start, the same camera draws; the first frames differ in nothing.
  std::vector<WorldModelInput> arpl, filter;
  DrillConfig a = drill(DrillTask::FollowBall, Localization::Arpl, 0.3), b = drill(DrillTask::FollowBall, Localization::ParticleFilter, 0.3);
  a.criteria.follow_seconds = b.criteria.follow_seconds = 0.1;
  run_drill(a, &arpl);
  run_drill(b, &filter);
  ASSERT_FALSE(arpl.empty());
  ASSERT_EQ(arpl.size(), filter.size());
  for (int slot = 0; slot < kSlotCount; ++slot) {
    EXPECT_EQ(arpl[0].observation.objects[static_cast<std::size_t>(slot)].seen, filter[0].observation.objects[static_cast<std::size_t>(slot)].seen);
    EXPECT_EQ(arpl[0].observation.objects[static_cast<std::size_t>(slot)].point, filter[0].observation.objects[static_cast<std::size_t>(slot)].point);
  }
}

TEST(LocalizationDrill, TheRobotReachesItsTargetAndTheAbsolutePoseIsTracked) {
  const DrillResult arpl = run_drill(drill(DrillTask::GoToPosition, Localization::Arpl));
  EXPECT_TRUE(arpl.success) << arpl.error;
  EXPECT_LT(arpl.error, 0.3);
  EXPECT_EQ(arpl.pose_error, -1.0);  // ARPL has no pose to be wrong about
  const DrillResult filter = run_drill(drill(DrillTask::GoToPosition, Localization::ParticleFilter));
  EXPECT_TRUE(filter.success) << filter.error;
  EXPECT_GE(filter.pose_error, 0.0);
  EXPECT_LT(filter.pose_error, 0.2);
  EXPECT_GT(filter.decision_ready, 0.95);
}

TEST(LocalizationDrill, TheDribblerCarriesTheBallToTheOpponentGoal) {
  const DrillResult r = run_drill(drill(DrillTask::DribbleToGoal, Localization::TwoFlag));
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.ball_lost);
  EXPECT_EQ(r.error, r.seconds);  // the dribble's error is its time to the goal
  EXPECT_LT(r.seconds, 15.0);     // it ends at the goal, before the limit
}

TEST(LocalizationDrill, ADrillLastsExactlyItsCycles) {
  DrillConfig c = drill(DrillTask::FollowBall, Localization::Arpl);
  c.criteria.follow_seconds = 1.0;
  const DrillResult r = run_drill(c);
  EXPECT_EQ(r.cycles, 30);
  EXPECT_DOUBLE_EQ(r.seconds, 30 * c.scene.control_period());
}

TEST(LocalizationDrill, WithEveryLandmarkHiddenAnAbsoluteWorldNeverBecomesReady) {
  DrillConfig c = drill(DrillTask::GoToPosition, Localization::Trilateration, 1.0);
  c.criteria.position_seconds = 2.0;
  const DrillResult r = run_drill(c);
  EXPECT_EQ(r.decision_ready, 0.0);
  EXPECT_FALSE(r.success);
}

}  // namespace
}  // namespace coulomb
