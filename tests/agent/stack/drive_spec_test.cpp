#include "coulomb/stack/drive_spec.h"

#include <gtest/gtest.h>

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
