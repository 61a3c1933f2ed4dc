#pragma once
// The simulated gate: the agent's gate interfaces over MuJoCo. Each cycle the match renders
// what robot i's omni-vision, encoders, refbox link and intranet deliver (sense_vision and
// friends below) into the robot's SimInput; the agent reads it through its Gate like any
// device, and its commands land in SimOutput for the robot's body to execute.
#include <random>
#include <vector>

#include "coulomb/env/field_frame.h"
#include "coulomb/env/robot_body.h"
#include "coulomb/gate/gate.h"

namespace coulomb {

class SimInput : public InputChannel {
 public:
  std::string name() const override { return "sim-omnivision"; }
  void open() override { ++opens_; }
  void read(Stamp now, RawPercepts& into, FaultReports&) override {
    into = next_;
    into.stamp = now;
  }
  RawPercepts& next() { return next_; }
  int opens() const { return opens_; }

 private:
  RawPercepts next_;
  int opens_{0};
};

class SimOutput : public OutputChannel {
 public:
  std::string name() const override { return "sim-motors"; }
  void write(const ActuatorCommand& command) override { last_ = command; }
  const ActuatorCommand& last() const { return last_; }
  void clear() { last_ = ActuatorCommand{}; }
  // The intranet datagrams written since the last call: a robot whose stack did not write this
  // cycle sends nothing, rather than its last reports again.
  decltype(ActuatorCommand::intranet) take_intranet() {
    auto sent = last_.intranet;
    last_.intranet.clear();
    return sent;
  }

 private:
  ActuatorCommand last_;
};

// A base station's intranet in the simulated match: the players' reports the match delivered
// in, the coach's datagrams out for the match to carry over its lossy, late intranet.
class SimIntranetInput : public InputChannel {
 public:
  std::string name() const override { return "sim-intranet"; }
  void read(Stamp, RawPercepts& into, FaultReports&) override;
  void deliver(const RawDatagram& datagram) { waiting_.push_back(datagram); }

 private:
  std::vector<RawDatagram> waiting_;  // what a full frame could not take waits for the next
};

class SimIntranetOutput : public OutputChannel {
 public:
  std::string name() const override { return "sim-intranet"; }
  void write(const ActuatorCommand& command) override;
  std::vector<RawDatagram>& sent() { return sent_; }

 private:
  std::vector<RawDatagram> sent_;
};

// The VisionTunnel object list robot `self` sees: ball, teammates, opponents, goal posts,
// the nearest points of the five lines, corners and the centre mark, with distance-dependent
// noise, limited range, dropouts, occlusion by robots and ghost obstacles, every draw from
// `rng`. `team_of` gives each robot's team (0 or 1).
void sense_vision(const Simulation& sim, const SceneConfig& scene, const TeamFrame& frame, int self,
                  std::mt19937_64& rng, RawPercepts& out);

}  // namespace coulomb
