#include "coulomb/env/robot_body.h"

#include <gtest/gtest.h>

#include <cmath>

#include "coulomb/env/field_frame.h"
#include "env_fixtures.h"

namespace coulomb {
namespace {

constexpr int kRobot = 2;

struct Rig {
  Rig() : sim(test::msl()), body(sim.scene(), kRobot) {
    sim.set_robot_pose(kRobot, {0.0, 0.0, 0.0});
    for (int r = 0; r < kRobots; ++r)
      if (r != kRobot) sim.set_robot_pose(r, {-8.0 + r, 5.5, 0.0});  // out of the way
    sim.set_ball(body.mouth_point(sim), {0.0, 0.0});
    mj_forward(&sim.model(), &sim.data());
  }
  Simulation sim;
  RobotBody body;
};

double kicked_speed(double power) {
  Rig rig;
  ActuatorCommand kick;
  kick.kick = true;
  kick.kick_power = power;
  EXPECT_TRUE(rig.body.ball_in_mouth(rig.sim));
  EXPECT_TRUE(rig.body.try_kick(kick, rig.sim));
  for (int i = 0; i < 5; ++i) rig.sim.step();
  return rig.sim.ball_velocity().norm();
}

TEST(RobotBody, KickSpeedFollowsKickPower) {
  const double max = test::msl().robot.kick_max_speed;
  const double half = kicked_speed(0.5), full = kicked_speed(1.0), soft = kicked_speed(0.2);
  EXPECT_NEAR(full, max, 0.1 * max);
  EXPECT_NEAR(half, 0.5 * max, 0.1 * max);
  EXPECT_NEAR(soft, 0.2 * max, 0.1 * max);
  EXPECT_GT(full, half);
  EXPECT_GT(half, soft);
}

TEST(RobotBody, TheKickerOnlyWorksWithTheBallInTheMouthAndRecharges) {
  Rig rig;
  ActuatorCommand kick;
  kick.kick = true;
  kick.kick_power = 1.0;
  rig.sim.set_ball({2.0, 0.0}, {0.0, 0.0});
  EXPECT_FALSE(rig.body.try_kick(kick, rig.sim));
  rig.sim.set_ball(rig.body.mouth_point(rig.sim), {0.0, 0.0});
  EXPECT_TRUE(rig.body.try_kick(kick, rig.sim));
  rig.sim.set_ball(rig.body.mouth_point(rig.sim), {0.0, 0.0});
  EXPECT_FALSE(rig.body.try_kick(kick, rig.sim));  // still recharging
  EXPECT_FALSE(rig.body.kicker_ready(rig.sim.time()));
}

TEST(RobotBody, ADribbledBallStaysWithTheHandler) {
  Rig rig;
  rig.body.grab();
  ActuatorCommand drive;
  drive.handler_on = true;
  // Wheel speeds for 1 m/s straight ahead while turning gently.
  const OmniKinematics k(OmniGeometry{test::msl().robot.wheel_distance});
  drive.wheel_speeds = k.inverse({1.0, 0.0, 0.5});
  for (int cycle = 0; cycle < 90; ++cycle) {  // three seconds
    rig.body.apply(drive, rig.sim, rig.sim.scene().control_period());
    for (int s = 0; s < rig.sim.scene().physics.control_steps; ++s) {
      rig.body.hold_ball(rig.sim);
      rig.sim.step();
    }
    ASSERT_TRUE(rig.body.ball_in_mouth(rig.sim)) << "lost the ball at cycle " << cycle;
  }
  const Pose2 p = rig.sim.robot_pose(kRobot);
  EXPECT_GT(std::hypot(p.x, p.y), 1.5);  // it really travelled
  drive.handler_on = false;
  rig.body.apply(drive, rig.sim, rig.sim.scene().control_period());
  EXPECT_FALSE(rig.body.holding());
}

}  // namespace
}  // namespace coulomb
