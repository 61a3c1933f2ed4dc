#pragma once
// Robots whose agent stacks run in other processes (coulomb serve): each cycle the match
// hands every robot the percepts its simulated devices and intranet deliver, and takes back
// the robot's actuator command, the datagrams it sent its team, and its decision trace for
// the replay log. In-process robots need none of this: the match steps their stacks itself.
#include <array>

#include "coulomb/env/field_frame.h"
#include "coulomb/stack/agent_stack.h"

namespace coulomb {

struct RemoteCycle {
  bool answered{false};  // false: no trace by the deadline; the command is lost, the body coasts
  bool commanded{false};  // a motor command for this cycle arrived (else the last one stands)
  ActuatorCommand command;  // with the team datagrams the robot sent in the cycle
  CycleTrace trace;
};

class RemoteRobots {
 public:
  virtual ~RemoteRobots() = default;
  // Robot r's cycle `now` on `percepts[r]`; `out[r]` what it answered.
  virtual void exchange(Stamp now, const std::array<const RawPercepts*, kRobots>& percepts,
                        std::array<RemoteCycle, kRobots>& out) = 0;
};

}  // namespace coulomb
