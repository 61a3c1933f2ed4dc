#include "coulomb/gate/fixed_point_motors.h"

#include <gtest/gtest.h>

#include <cmath>

namespace coulomb {
namespace {

ActuatorCommand a_command() {
  ActuatorCommand c;
  c.wheel_speeds = {1.2344, -3.5, 0.0004};
  c.kick = true;
  c.kick_power = 0.5;
  c.kick_elevation_deg = 30.0;
  c.handler_on = true;
  return c;
}

TEST(FixedPointMotors, AFrameCarriesTheCommandToTheMillimetrePerSecond) {
  const FixedMotorFrame f = encode_fixed_motor_frame(a_command(), 200);
  const std::optional<FixedMotorReading> r = decode_fixed_motor_frame(f.data(), f.size());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->sequence, 200);
  EXPECT_NEAR(r->wheel_speeds[0], 1.2344, 0.0005);
  EXPECT_EQ(r->wheel_speeds[1], -3.5);
  EXPECT_EQ(r->wheel_speeds[2], 0.0);
  EXPECT_NEAR(r->kick_power, 0.5, 0.5 / 255.0);
  EXPECT_EQ(r->kick_elevation_deg, 30.0);
  EXPECT_TRUE(r->kick);
  EXPECT_TRUE(r->handler_on);
  EXPECT_EQ(f[4], 0x04);  // big-endian: 1234 mm/s = 0x04D2
  EXPECT_EQ(f[5], 0xD2);
}

TEST(FixedPointMotors, ABoardIgnoresAFrameWithAnyByteChangedOrTheWrongSize) {
  const FixedMotorFrame f = encode_fixed_motor_frame(a_command(), 7);
  for (std::size_t i = 0; i < f.size(); ++i) {
    FixedMotorFrame bad = f;
    bad[i] ^= 0x10;
    EXPECT_FALSE(decode_fixed_motor_frame(bad.data(), bad.size())) << "byte " << i;
  }
  EXPECT_FALSE(decode_fixed_motor_frame(f.data(), f.size() - 1));
  std::array<std::uint8_t, kFixedMotorFrameBytes + 1> longer{};
  std::copy(f.begin(), f.end(), longer.begin());
  EXPECT_FALSE(decode_fixed_motor_frame(longer.data(), longer.size()));
}

TEST(FixedPointMotors, WhatAFrameCannotHoldIsClampedAndANonNumberIsStop) {
  ActuatorCommand c;
  c.wheel_speeds = {40.0, -40.0, std::nan("")};
  c.kick_power = 3.0;
  c.kick_elevation_deg = 120.0;
  const FixedMotorFrame f = encode_fixed_motor_frame(c, 0);
  const std::optional<FixedMotorReading> r = decode_fixed_motor_frame(f.data(), f.size());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->wheel_speeds[0], 32.767);
  EXPECT_EQ(r->wheel_speeds[1], -32.767);
  EXPECT_EQ(r->wheel_speeds[2], 0.0);
  EXPECT_EQ(r->kick_power, 1.0);
  EXPECT_EQ(r->kick_elevation_deg, 90.0);
}

}  // namespace
}  // namespace coulomb
