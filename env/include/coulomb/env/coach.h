#pragma once
// The coach (thesis §4.1, CoachDataType): an off-field agent on the team intranet. In
// simulation it sees the truth, fuses it into each player's frame (the ball and who owns it),
// and sets the team's strategy from possession and field half. It talks only datagrams.
#include <array>
#include <vector>

#include "coulomb/env/field_frame.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

struct CoachMessage {
  int robot{0};  // addressee's robot index
  RawDatagram datagram;
};

class Coach {
 public:
  Coach(int team, const Theta& theta);

  // `holder` is the robot whose handler holds the ball, `possessor` the robot nearest a free
  // ball within reach (or -1); both index all ten robots.
  void update(const Simulation& sim, const TeamFrame& frame, int holder, int possessor, std::vector<CoachMessage>& out);
  std::uint8_t strategy() const { return strategy_; }

 private:
  int team_;
  int attack_{0}, defend_{0}, counter_{0};
  std::uint8_t strategy_{0};
};

}  // namespace coulomb
