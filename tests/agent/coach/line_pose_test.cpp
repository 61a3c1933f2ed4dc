#include "coulomb/coach/line_pose.h"

#include <gtest/gtest.h>

namespace coulomb {
namespace {

// What a robot at `position` (team frame) facing `heading_deg` reports of the four lines of
// an 18 x 12 m field.
PlayerWorldData lines_seen_from(Vec2 position, double heading_deg) {
  const LinePose truth{position, heading_deg};
  const std::array<Vec2, kReportedLineCount> nearest{Vec2(-9.0, position.y()), Vec2(9.0, position.y()),
                                                     Vec2(position.x(), 6.0), Vec2(position.x(), -6.0)};
  PlayerWorldData report;
  for (std::size_t i = 0; i < nearest.size(); ++i) report.lines[i] = LineSighting{true, false, seen_from(truth, nearest[i])};
  return report;
}

TEST(LinePose, AGoalLineAndATouchLinePlaceTheRobotAndItsHeading) {
  for (const double heading : {0.0, 37.0, 135.0, -100.0, 180.0}) {
    PlayerWorldData report = lines_seen_from(Vec2(-3.0, 2.5), heading);
    report.lines[static_cast<std::size_t>(ReportedLine::OppGoal)].seen = false;
    report.lines[static_cast<std::size_t>(ReportedLine::Right)].seen = false;
    const auto pose = pose_from_lines(report, FieldSize{});
    ASSERT_TRUE(pose.has_value()) << heading;
    EXPECT_NEAR(pose->position.x(), -3.0, 1e-9);
    EXPECT_NEAR(pose->position.y(), 2.5, 1e-9);
    EXPECT_NEAR(normalize_deg(pose->heading_deg - heading), 0.0, 1e-9);
  }
}

TEST(LinePose, WithoutAGoalLineOrATouchLineTheRobotIsNotPlaced) {
  PlayerWorldData report = lines_seen_from(Vec2(1.0, 0.0), 20.0);
  report.lines[static_cast<std::size_t>(ReportedLine::OwnGoal)].seen = false;
  report.lines[static_cast<std::size_t>(ReportedLine::OppGoal)].seen = false;
  EXPECT_FALSE(pose_from_lines(report, FieldSize{}).has_value());
  report = lines_seen_from(Vec2(1.0, 0.0), 20.0);
  report.lines[static_cast<std::size_t>(ReportedLine::Left)].seen = false;
  report.lines[static_cast<std::size_t>(ReportedLine::Right)].seen = false;
  EXPECT_FALSE(pose_from_lines(report, FieldSize{}).has_value());
}

TEST(LinePose, NoisyLinesAreAveraged) {
  PlayerWorldData report = lines_seen_from(Vec2(2.0, -1.0), 60.0);
  report.lines[0].nearest.distance += 0.2;  // own goal line seen 0.2 m too far: x reads +0.2 ...
  report.lines[1].nearest.distance += 0.2;  // ... and the far one -0.2: they cancel
  report.lines[2].nearest.angle += 2.0;     // one line's angle off by 2°: the heading by 0.5°
  const auto pose = pose_from_lines(report, FieldSize{});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x(), 2.0, 1e-9);
  EXPECT_NEAR(pose->heading_deg, 60.0 - 0.5, 0.01);
}

TEST(LinePose, ALineTheRobotStandsBeyondIsCountedFromItsOtherSide) {
  // A keeper 0.3 m behind its goal line: that line's nearest point lies toward the field.
  PlayerWorldData report = lines_seen_from(Vec2(-9.3, 0.4), 30.0);
  report.lines[static_cast<std::size_t>(ReportedLine::OwnGoal)].beyond = true;
  report.lines[static_cast<std::size_t>(ReportedLine::OppGoal)].seen = false;
  report.lines[static_cast<std::size_t>(ReportedLine::Right)].seen = false;
  const auto pose = pose_from_lines(report, FieldSize{});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x(), -9.3, 1e-9);
  EXPECT_NEAR(pose->position.y(), 0.4, 1e-9);
  EXPECT_NEAR(normalize_deg(pose->heading_deg - 30.0), 0.0, 1e-9);
}

TEST(LinePose, SeenFromAndPlacedFromAreInverse) {
  const LinePose pose{Vec2(-4.0, 3.0), -75.0};
  const Vec2 ball(1.5, -2.0);
  const Vec2 back = placed_from(pose, seen_from(pose, ball));
  EXPECT_NEAR((back - ball).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace coulomb
