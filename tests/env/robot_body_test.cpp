#include "coulomb/env/robot_body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "coulomb/env/field_frame.h"
#include "env_fixtures.h"

namespace coulomb {
namespace {

constexpr int kRobot = 2;

struct Rig {
  explicit Rig(const SceneConfig& scene = test::msl()) : sim(scene), body(sim.scene(), kRobot) {
    sim.set_robot_pose(kRobot, {0.0, 0.0, 0.0});
    for (int r = 0; r < kRobots; ++r)
      if (r != kRobot) sim.set_robot_pose(r, {-8.0 + r, 5.5, 0.0});  // out of the way
    sim.set_ball(body.mouth_point(sim), {0.0, 0.0});
    mj_forward(&sim.model(), &sim.data());
  }
  Simulation sim;
  RobotBody body;
  std::mt19937_64 kicker_rng{7};
};

// Without the kicker's spread: these tests check the commanded speed and lift.
SceneConfig exact_kicker() {
  SceneConfig scene = test::msl();
  scene.robot.kick_direction_noise = 0.0;
  scene.robot.kick_speed_noise = 0.0;
  return scene;
}

double kicked_speed(double power) {
  Rig rig(exact_kicker());
  ActuatorCommand kick;
  kick.kick = true;
  kick.kick_power = power;
  EXPECT_TRUE(rig.body.ball_in_mouth(rig.sim));
  EXPECT_TRUE(rig.body.try_kick(kick, rig.sim, rig.kicker_rng));
  for (int i = 0; i < 5; ++i) rig.sim.step();
  return rig.sim.ball_velocity().norm();
}

TEST(RobotBody, KickSpeedFollowsKickPower) {
  const double max = test::msl().robot.drive.kick_max_speed;
  const double half = kicked_speed(0.5), full = kicked_speed(1.0), soft = kicked_speed(0.2);
  EXPECT_NEAR(full, max, 0.1 * max);
  EXPECT_NEAR(half, 0.5 * max, 0.1 * max);
  EXPECT_NEAR(soft, 0.2 * max, 0.1 * max);
  EXPECT_GT(full, half);
  EXPECT_GT(half, soft);
}

TEST(RobotBody, ALobFliesOverARobotAndComesDownUnderGravity) {
  Rig rig(exact_kicker());
  ActuatorCommand lob;
  lob.kick = true;
  lob.kick_power = 0.9;
  lob.kick_elevation_deg = 45.0;
  ASSERT_TRUE(rig.body.try_kick(lob, rig.sim, rig.kicker_rng));
  double highest = 0.0;
  bool landed = false;
  for (int i = 0; i < 960 && !landed; ++i) {
    rig.sim.step();
    highest = std::max(highest, rig.sim.ball_height());
    landed = i > 20 && rig.sim.ball_height() < rig.sim.scene().ball.radius + 0.02;
  }
  // v = 7.2 m/s at 45°: apex v² sin²e / 2g = 1.32 m above the launch height.
  EXPECT_NEAR(highest, rig.sim.scene().ball.radius + 7.2 * 7.2 * 0.5 / (2 * 9.81), 0.1);
  EXPECT_GT(highest, test::msl().robot.height + rig.sim.scene().ball.radius);
  EXPECT_TRUE(landed);
  EXPECT_GT(rig.sim.ball_position().x(), 3.0);  // it went forward, not only up
}

// Kicks of the same command from a still robot: the ball's directions (degrees off the
// heading) and speeds.
struct KickSpread {
  std::vector<double> directions, speeds;
};

KickSpread kick_repeatedly(const SceneConfig& scene, int kicks) {
  Rig rig(scene);
  ActuatorCommand kick;
  kick.kick = true;
  kick.kick_power = 0.75;
  KickSpread spread;
  for (int k = 0; k < kicks; ++k) {
    while (!rig.body.kicker_ready(rig.sim.time())) rig.sim.step();
    rig.sim.set_ball(rig.body.mouth_point(rig.sim), {0.0, 0.0});
    mj_forward(&rig.sim.model(), &rig.sim.data());
    EXPECT_TRUE(rig.body.try_kick(kick, rig.sim, rig.kicker_rng));
    rig.sim.step();
    const Vec2 v = rig.sim.ball_velocity();
    spread.directions.push_back(rad_to_deg(std::atan2(v.y(), v.x())));
    spread.speeds.push_back(v.norm());
  }
  return spread;
}

double mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double sigma(const std::vector<double>& x) {
  const double m = mean(x);
  double sum = 0.0;
  for (double v : x) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

TEST(RobotBody, TheKickerSpreadsTheBallAsTheSceneSays) {
  const int kicks = 80;
  const KickSpread exact = kick_repeatedly(exact_kicker(), kicks);
  EXPECT_LT(sigma(exact.directions), 0.05);
  EXPECT_LT(sigma(exact.speeds), 0.01);

  SceneConfig wide = test::msl();
  wide.robot.kick_direction_noise = 4.0;
  wide.robot.kick_speed_noise = 0.1;
  const KickSpread spread = kick_repeatedly(wide, kicks);
  // 80 draws: the sample sigma lies within about 25 % of the true one.
  EXPECT_NEAR(sigma(spread.directions), 4.0, 1.0);
  EXPECT_NEAR(mean(spread.directions), 0.0, 1.5);
  EXPECT_NEAR(sigma(spread.speeds) / mean(exact.speeds), 0.1, 0.03);
  EXPECT_NEAR(mean(spread.speeds), mean(exact.speeds), 0.05 * mean(exact.speeds));
}

TEST(RobotBody, AHeldBallIsNeverPushedIntoAnotherRobot) {
  Rig rig;
  const int other = 7;
  rig.sim.set_robot_pose(other, {1.2, 0.0, 0.0});  // straight ahead, in the way
  mj_forward(&rig.sim.model(), &rig.sim.data());
  rig.body.grab();
  ActuatorCommand drive;
  drive.handler_on = true;
  drive.wheel_speeds = OmniKinematics(test::msl().robot.drive.geometry).inverse({1.5, 0.0, 0.0});
  const double apart = test::msl().robot.radius + test::msl().ball.radius;
  double nearest = 1e9;
  for (int cycle = 0; cycle < 45; ++cycle) {
    rig.body.apply(drive, rig.sim, rig.sim.scene().control_period());
    for (int s = 0; s < rig.sim.scene().physics.control_steps; ++s) {
      rig.body.hold_ball(rig.sim);
      rig.sim.step();
      const Pose2 o = rig.sim.robot_pose(other);
      nearest = std::min(nearest, (Vec2(o.x, o.y) - rig.sim.ball_position()).norm());
    }
  }
  EXPECT_GT(nearest, apart - 0.03) << "the ball went into the other robot";
  EXPECT_GT(rig.body.mouth_gap(rig.sim), 0.0);
}

TEST(RobotBody, TheKickerOnlyWorksWithTheBallInTheMouthAndRecharges) {
  Rig rig;
  ActuatorCommand kick;
  kick.kick = true;
  kick.kick_power = 1.0;
  rig.sim.set_ball({2.0, 0.0}, {0.0, 0.0});
  EXPECT_FALSE(rig.body.try_kick(kick, rig.sim, rig.kicker_rng));
  rig.sim.set_ball(rig.body.mouth_point(rig.sim), {0.0, 0.0});
  EXPECT_TRUE(rig.body.try_kick(kick, rig.sim, rig.kicker_rng));
  rig.sim.set_ball(rig.body.mouth_point(rig.sim), {0.0, 0.0});
  EXPECT_FALSE(rig.body.try_kick(kick, rig.sim, rig.kicker_rng));  // still recharging
  EXPECT_FALSE(rig.body.kicker_ready(rig.sim.time()));
}

TEST(RobotBody, ADribbledBallStaysWithTheHandler) {
  Rig rig;
  rig.body.grab();
  ActuatorCommand drive;
  drive.handler_on = true;
  // Wheel speeds for 1 m/s straight ahead while turning gently.
  const OmniKinematics k(test::msl().robot.drive.geometry);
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
