#pragma once
// One simulated robot's hardware: motor drivers with the profile of program 5.4, wheel
// encoders with slip noise, a kicker whose ball speed follows kick power and that only works
// with the ball in the mouth, and a ball handler that keeps a caught ball unless an opponent
// takes it or the robot turns too fast.
#include <random>

#include "coulomb/env/simulation.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/transfer/omni_wheel.h"

namespace coulomb {

// A held ball this far from the mouth is blocked by another body: the handler has lost it.
constexpr double kBlockedBallGap = 0.12;

class RobotBody {
 public:
  RobotBody(const SceneConfig& scene, int index);
  // A branched match's body: `other`'s drivers, handler and kicker, in `scene`.
  RobotBody(const RobotBody& other, const SceneConfig& scene) : RobotBody(other) { scene_ = &scene; }

  int index() const { return index_; }
  // Drives the velocity servos from the commanded wheel speeds; call once per agent cycle.
  void apply(const ActuatorCommand& command, Simulation& sim, double dt);
  // Encoder readings of the wheels' actual speeds, with slip noise from `rng`.
  WheelSpeeds encoders(const Simulation& sim, std::mt19937_64& rng) const;

  bool ball_in_mouth(const Simulation& sim) const;
  bool holding() const { return holding_; }
  void release() { holding_ = false; }
  void grab() { holding_ = true; }
  bool handler_on() const { return handler_on_; }
  bool kicker_ready(double time) const { return time >= kicker_ready_at_; }
  // Kicks if the command asks, the kicker is charged and the ball is in the mouth; the
  // kicker's spread (RobotSpec) is drawn from `rng`.
  bool try_kick(const ActuatorCommand& command, Simulation& sim, std::mt19937_64& rng);
  // Keeps a held ball in the mouth; called every physics step.
  void hold_ball(Simulation& sim) const;
  Vec2 mouth_point(const Simulation& sim) const;
  // How far the ball is from where the handler holds it (a blocked ball falls behind).
  double mouth_gap(const Simulation& sim) const;

 private:
  const SceneConfig* scene_;
  int index_;
  OmniKinematics kinematics_;
  WheelProfiler drivers_;
  bool handler_on_{false};
  bool holding_{false};
  double kicker_ready_at_{0.0};
};

}  // namespace coulomb
