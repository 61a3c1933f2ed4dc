#pragma once
// The team's base station (thesis §4.1 and program 5.6): the coach agent on the team
// intranet, and the team's link to the MSL referee box. Each cycle it hears its players'
// reports, relays the box's commands to them (numbered, the newest few sent in every cycle
// for `relay_seconds`, then once a second, so a lost datagram, or a robot restarted in the
// meantime, loses no command), speaks the coach's datagrams, and
// reports the team's world to the box. Its world is what the players report, never a
// simulator's. The clock is the caller's; nothing here blocks.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "coulomb/coach/coach_agent.h"
#include "coulomb/coach/coach_config.h"
#include "coulomb/gate/gate.h"
#include "coulomb/gate/refbox_client.h"
#include "coulomb/params/team_file.h"

namespace coulomb {

struct BaseStationStats {
  std::uint64_t cycles{0};
  std::uint64_t reports{0};          // player datagrams the coach took
  std::uint64_t refused{0};          // datagrams the coach would not take (not a player's report)
  std::uint64_t faults{0};           // what the input channels refused (forged, replayed, malformed)
  std::uint64_t relayed{0};          // referee commands relayed to the players
  std::uint64_t not_relayed{0};      // box commands with no meaning to the players (cards, WELCOME, ...)
  std::uint64_t datagrams_sent{0};   // coach datagrams handed to the output channels
};

class BaseStation {
 public:
  // `team`: the team its players run (θ's strategies, and the colour the players take
  // themselves for, in which the box's commands are relayed); `gate`: the intranet channels
  // of `config` (make_gate), not yet opened; `session`: this start's number for its relay
  // (RefereeCommandData), different from the last start's.
  BaseStation(CoachConfig config, const TeamFile& team, FieldSize field, std::unique_ptr<Gate> gate,
              std::uint32_t session);
  BaseStation(const BaseStation&) = delete;
  BaseStation& operator=(const BaseStation&) = delete;

  void open();
  // A branched match: this station goes on from `other`'s coach, relay and clocks, on its own
  // gate. A station linked to a referee box is not branched (std::logic_error).
  void continue_from(const BaseStation& other);
  void cycle(Stamp now);
  // A command heard from a referee other than the box's TCP link (the simulated match's):
  // sent to the players by the station's next cycle, exactly as one from the box.
  void relay(RefereeCommand command, Stamp now);

  // Lockstep (coulomb serve): keeps the referee-box link up between ticks, holding what
  // arrives for the next cycle; and waits, at most `seconds`, for the `messages` the box says
  // it has written on the link (StationClock's tick). False when some did not come.
  void keep_referee_link(Stamp now);
  bool await_referee(std::uint32_t messages, Stamp now, double seconds);
  // The caller's clock started again (a lockstep station's first tick, after wall-clock stamps).
  void restart_referee_clock() {
    if (refbox_) refbox_->restart_clock();
  }

  // The port its input channel `channel` listens on once open (the kernel's pick for port 0).
  std::optional<std::uint16_t> listening_port(const std::string& channel) const { return gate_->listening_port(channel); }

  const CoachAgent& coach() const { return coach_; }
  const BaseStationStats& stats() const { return stats_; }
  const RefboxClient* refbox() const { return refbox_.get(); }
  std::uint16_t relay_serial() const { return serial_; }

 private:
  void send(const std::vector<CoachDatagram>& datagrams);
  RefboxWorldState worldstate() const;

  CoachConfig config_;
  TeamColor color_;
  CoachAgent coach_;
  std::vector<std::string> strategy_names_;
  std::unique_ptr<Gate> gate_;
  std::unique_ptr<RefboxClient> refbox_;
  RawPercepts heard_;
  FaultReports faults_;
  std::vector<RefboxMessage> messages_;
  std::vector<CoachDatagram> out_;
  RefereeCommandData recent_;  // the newest relayed commands, numbered
  std::uint16_t serial_{0};
  std::optional<Stamp> last_relayed_;
  std::optional<Stamp> last_repeat_;
  std::optional<Stamp> next_worldstate_;
  BaseStationStats stats_;
};

}  // namespace coulomb
