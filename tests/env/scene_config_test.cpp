#include "coulomb/env/scene_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coulomb/core/errors.h"
#include "env_fixtures.h"

namespace coulomb {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& body) {
  try {
    parse_scene_config("<coulomb-scene format=\"1\" name=\"s\">\n" + body + "\n</coulomb-scene>", "scene.xml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneConfig, TheShippedSceneIsTheMslField) {
  const SceneConfig s = test::msl();
  EXPECT_EQ(s.field.length, 18.0);
  EXPECT_EQ(s.field.width, 12.0);
  EXPECT_GE(s.field.border, 1.0);
  EXPECT_EQ(s.field.goal_width, 2.0);
  EXPECT_EQ(s.field.goal_height, 1.0);
  EXPECT_NEAR(s.ball.radius, 0.11, 1e-12);
  EXPECT_LE(2 * s.robot.radius, 0.52);
  EXPECT_LE(s.robot.height, 0.80);
  EXPECT_LE(s.robot.mass, 40.0);
  EXPECT_NEAR(s.control_period(), 1.0 / 30.0, 1e-9);
}

TEST(SceneConfig, ImpossibleValuesNameFileAndLine) {
  EXPECT_THAT(error_of("<robot mass=\"-3\"/>"), HasSubstr("scene.xml:2: robot mass = -3.000000 is impossible"));
  EXPECT_THAT(error_of("<field width=\"6\" goal_width=\"7\"/>"),
              HasSubstr("scene.xml:2: goal_width must be smaller than the field width"));
  EXPECT_THAT(error_of("<ball radius=\"x\"/>"), HasSubstr("scene.xml:2: 'radius' is not a number"));
  EXPECT_THAT(error_of("<robot colour=\"red\"/>"), HasSubstr("scene.xml:2: <robot> has unknown attribute 'colour'"));
  EXPECT_THAT(error_of("<stadium/>"), HasSubstr("scene.xml:2: unknown element <stadium>"));
  EXPECT_THAT(error_of("<physics control_steps=\"2.5\"/>"), HasSubstr("control_steps must be an integer"));
  // A second section would silently override the first.
  EXPECT_THAT(error_of("<ball radius=\"0.11\"/>\n<ball radius=\"0.2\"/>"), HasSubstr("scene.xml:3: <ball> given twice"));
}

}  // namespace
}  // namespace coulomb
