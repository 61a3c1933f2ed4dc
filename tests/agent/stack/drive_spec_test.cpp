#include "coulomb/stack/drive_spec.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/stack/drive_spec_file.h"

namespace coulomb {
namespace {

TEST(DriveSpec, TheLowLevelCommandsTheDriveTheSpecDescribes) {
  DriveSpec d;
  d.top_speed = 3.7;
  d.dribble_speed = 2.1;
  d.max_omega = 5.0;
  d.dribble_omega = 2.5;
  d.kick_max_speed = 7.5;
  d.max_lob_deg = 40.0;
  d.motors.acceleration = 3.1;
  LowLevelModel own;
  own.heading_gain = 4.0;
  const LowLevelModel m = low_level_for(d, own);
  EXPECT_EQ(m.max_speed, 3.7);
  EXPECT_EQ(m.dribble_speed, 2.1);
  EXPECT_EQ(m.max_omega, 5.0);
  EXPECT_EQ(m.dribble_omega, 2.5);
  EXPECT_EQ(m.kick_max_speed, 7.5);
  EXPECT_EQ(m.max_lob_deg, 40.0);
  EXPECT_EQ(m.turn_acceleration, 3.1);  // a turn may take what the wheels' ramp gives
  EXPECT_EQ(m.heading_gain, 4.0);       // the controller's own
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

std::string write_scene(const std::string& robot_attributes) {
  const std::string path = ::testing::TempDir() + "/drive_scene.xml";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<coulomb-scene format=\"1\" name=\"t\">\n  <robot radius=\"0.25\" "
                      << robot_attributes << "/>\n</coulomb-scene>\n";
  return path;
}

TEST(DriveSpecFile, TheRobotReadsTheDriveOfItsScene) {
  const DriveSpec msl = load_drive_spec(COULOMB_SOURCE_DIR "/configs/scenes/msl.xml");
  EXPECT_EQ(msl.motors.max_wheel_speed, 3.6);
  EXPECT_EQ(msl.motors.acceleration, 3.5);
  EXPECT_EQ(msl.top_speed, 4.0);
  EXPECT_EQ(msl.kick_max_speed, 8.0);
  EXPECT_EQ(msl.geometry.wheel_distance, 0.2);
  // A changed scene is a changed drive.
  const DriveSpec slow = load_drive_spec(write_scene("top_speed=\"3.2\" dribble_speed=\"2\" max_wheel_speed=\"3\""));
  EXPECT_EQ(slow.top_speed, 3.2);
  EXPECT_EQ(slow.dribble_speed, 2.0);
  EXPECT_EQ(slow.motors.max_wheel_speed, 3.0);
  EXPECT_EQ(slow.max_omega, DriveSpec{}.max_omega);  // not given: the default
}

TEST(DriveSpecFile, AnImpossibleDriveNamesTheFileAndLine) {
  for (const char* bad : {"top_speed=\"40\"", "dribble_speed=\"5\"", "max_wheel_speed=\"fast\""}) {
    const std::string path = write_scene(bad);
    try {
      load_drive_spec(path);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), 3) << e.what();
    }
  }
}

}  // namespace
}  // namespace coulomb
