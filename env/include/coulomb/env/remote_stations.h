#pragma once
// Base stations that run in other processes (coulomb serve, coulomb-robot --coach): each
// cycle the match hands each team's station the reports its intranet delivered to it and the
// referee's new commands, and takes back the coach datagrams the station sent its players,
// which it carries over its seeded intranet as it does those of its own stations. The two
// halves are apart so the stations' cycles can run beside the robots': a datagram sent in a
// cycle reaches no robot before the next one unless the intranet has no latency.
#include <array>
#include <vector>

#include "coulomb/core/stamp.h"
#include "coulomb/env/referee.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

struct StationCycle {
  bool answered{false};  // false: no done by the deadline; `sent` is then empty (its datagrams are lost)
  std::vector<RawDatagram> sent;  // the coach datagrams of its cycle, in the order it sent them (bounded)
};

class RemoteStations {
 public:
  virtual ~RemoteStations() = default;
  // Starts team t's (0 Magenta, 1 Cyan) station cycle `now` on `reports[t]` and `issued`.
  virtual void begin(Stamp now, const std::array<std::vector<RawDatagram>, 2>& reports, const RefereeCommands& issued) = 0;
  // What each station answered in the cycle begun last.
  virtual void finish(std::array<StationCycle, 2>& out) = 0;
};

}  // namespace coulomb
