#include "coulomb/transfer/omni_wheel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coulomb/core/angle.h"

namespace coulomb {
namespace {

TEST(OmniKinematics, ForwardOfInverseIsTheIdentity) {
  const OmniKinematics k(OmniGeometry{});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const BodyTwist t{u(rng), u(rng), u(rng) * 3.0};
    const BodyTwist back = k.forward(k.inverse(t));
    EXPECT_NEAR(back.vx, t.vx, 1e-12);
    EXPECT_NEAR(back.vy, t.vy, 1e-12);
    EXPECT_NEAR(back.omega, t.omega, 1e-12);
  }
}

TEST(OmniKinematics, PureRotationTurnsEveryWheelAlike) {
  const OmniGeometry g;
  const OmniKinematics k(g);
  const WheelSpeeds w = k.inverse({0.0, 0.0, 2.0});
  for (double v : w) EXPECT_NEAR(v, 2.0 * g.wheel_distance, 1e-12);
}

TEST(OmniKinematics, DrivingStraightAheadLeavesTheRearWheelIdle) {
  // Wheels at 60°, 180°, 300°: the 180° wheel's axis is the x axis, so it does not turn.
  const OmniKinematics k(OmniGeometry{});
  const WheelSpeeds w = k.inverse({1.0, 0.0, 0.0});
  EXPECT_NEAR(w[1], 0.0, 1e-12);
  EXPECT_NEAR(w[0], -std::sin(deg_to_rad(60.0)), 1e-12);
  EXPECT_NEAR(w[2], -std::sin(deg_to_rad(300.0)), 1e-12);
}

TEST(OmniWheelLimits, SpeedLimitScalesAllWheelsAndKeepsTheDirection) {
  const OmniKinematics k(OmniGeometry{});
  const BodyTwist fast{6.0, 3.0, 1.0};
  const WheelSpeeds limited = limit_speed(k.inverse(fast), 3.0);
  double fastest = 0.0;
  for (double v : limited) fastest = std::max(fastest, std::abs(v));
  EXPECT_NEAR(fastest, 3.0, 1e-12);
  const BodyTwist t = k.forward(limited);
  EXPECT_NEAR(t.vy / t.vx, 0.5, 1e-12);
  EXPECT_NEAR(t.omega / t.vx, 1.0 / 6.0, 1e-12);
}

TEST(OmniWheelLimits, ProfilerRespectsAccelerationAndReachesTheTarget) {
  MotorProfile p;
  p.acceleration = 6.0;
  WheelProfiler profiler(p);
  const WheelSpeeds target{1.5, -1.5, 0.0};
  const double dt = 1.0 / 30.0;
  WheelSpeeds previous{};
  int cycles = 0;
  while (profiler.last() != target && cycles < 100) {
    const WheelSpeeds now = profiler.step(target, dt, false);
    for (int i = 0; i < kWheelCount; ++i) EXPECT_LE(std::abs(now[i] - previous[i]), p.acceleration * dt + 1e-12);
    previous = now;
    ++cycles;
  }
  EXPECT_EQ(profiler.last(), target);
  EXPECT_EQ(cycles, 8);  // 1.5 m/s at 0.2 m/s per cycle
}

TEST(OmniWheelLimits, DecelerationAndEmergencyProfilesApplyWhenSlowing) {
  MotorProfile p;
  p.deceleration = 9.0;
  p.emergency_deceleration = 30.0;
  WheelProfiler profiler(p);
  const double dt = 0.1;
  for (int i = 0; i < 20; ++i) profiler.step({2.0, 2.0, 2.0}, dt, false);
  ASSERT_NEAR(profiler.last()[0], 2.0, 1e-12);
  EXPECT_NEAR(profiler.step({0.0, 0.0, 0.0}, dt, false)[0], 2.0 - 0.9, 1e-12);
  EXPECT_NEAR(profiler.step({0.0, 0.0, 0.0}, dt, true)[0], 0.0, 1e-12);  // 3 m/s per 0.1 s available
}

TEST(OmniWheelLimits, ProfilerNeverExceedsTheMaximumWheelSpeed) {
  MotorProfile p;
  p.max_wheel_speed = 2.0;
  WheelProfiler profiler(p);
  for (int i = 0; i < 100; ++i) profiler.step({5.0, -7.0, 1.0}, 0.05, false);
  for (double v : profiler.last()) EXPECT_LE(std::abs(v), 2.0 + 1e-12);
}

}  // namespace
}  // namespace coulomb
