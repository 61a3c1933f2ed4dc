#pragma once
// coulomb serve's side of the two base stations as coulomb-robot --coach processes on loopback:
// serve is their referee box (refbox_server.h: the match referee's commands as the box's JSON
// over TCP) and their team intranet. Each cycle a station gets, sealed with its team's key
// and each under its sender's name, the player reports the match's intranet delivers to it,
// and the cycle's box commands on its link; in lockstep then its tick (station_clock.h), and
// the cycle ends when its done has come with the coach datagrams it counts, or at the deadline.
// What a station sends its players is opened with the team key and handed to the match, which
// carries it over its seeded intranet as it does its own stations'.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/coach/station_clock.h"
#include "coulomb/env/remote_stations.h"
#include "coulomb/gate/intranet_seal.h"
#include "coulomb/gate/udp_channels.h"
#include "refbox_server.h"

namespace coulomb {

struct ServedStationsConfig {
  std::string address{"127.0.0.1"};
  double deadline{2.0};  // s a cycle waits for a station's done
  std::array<IntranetKey, 2> keys;  // Magenta's, Cyan's
  // The teams as the box names them in targetTeam (mslrb2015 uses each team's multicast group).
  std::array<std::string, 2> team_addresses{"224.16.32.74", "224.16.32.75"};
  // Real time: the stations keep their own wall clocks; no tick, the coach datagrams a station
  // sent since the cycle before are the cycle's.
  bool realtime{false};
};

class ServedStations : public RemoteStations {
 public:
  explicit ServedStations(ServedStationsConfig config);

  // The base-station file of team t (0 Magenta, 1 Cyan) for this server: its team name and
  // colour, the box's port, serve's clock port (lockstep only) and the intranet through serve.
  std::string station_file(int team, const std::string& team_name, double period, const std::string& key_file) const;
  // Waits until each station has said where it listens and has its link to the box, at most
  // `seconds`; the teams not up (0 Magenta, 1 Cyan).
  std::vector<int> wait_for_stations(double seconds);

  void begin(Stamp now, const std::array<std::vector<RawDatagram>, 2>& reports, const RefereeCommands& issued) override;
  void finish(std::array<StationCycle, 2>& out) override;

  std::uint64_t lost() const { return lost_; }        // station-cycles without a done by the deadline
  std::uint64_t refused() const { return refused_; }  // datagrams that were not what they should be
  std::uint64_t unsent() const { return unsent_; }    // datagrams the kernel had no room for within the deadline
  std::uint64_t late() const { return late_; }        // coach datagrams of a lost cycle, dropped
  std::uint64_t box_commands() const { return box_commands_; }
  const RefboxServerStats& box() const { return box_.stats(); }

 private:
  struct Station {
    std::optional<UdpSocket> clock, datagrams;  // serve's, for this station alone
    std::uint16_t clock_port{0}, intranet_port{0}, refbox_port{0};  // the station's, from its hello
    bool heard{false};
    bool absent{false};  // lost a cycle without a word: not waited for until it speaks again
    bool spoke{false};
    std::uint32_t tick_expected{0};  // datagrams its done of this cycle counts (lockstep)
    bool behind{false};  // its last cycle was lost: what it sent since is discarded before the next tick
  };
  void take_clock(int team, bool& done, Stamp now);
  void drain_datagrams(int team, StationCycle& out);
  void discard_late(int team);
  void send(std::uint16_t port, const std::uint8_t* data, std::size_t size);

  ServedStationsConfig config_;
  RefboxServer box_;
  std::array<Station, 2> stations_;
  std::array<std::optional<IntranetOpener>, 2> openers_;
  std::optional<UdpSocket> sender_;
  UdpSendBatch batch_;  // a cycle's datagrams, sent together
  // Per team and sender (1..5): the sequence serve seals the players' reports with.
  std::array<std::array<std::uint64_t, 6>, 2> report_sequence_{};
  SealedPacket packet_;
  UdpReceiveBatch rx_;  // what one socket held, read at once
  Stamp cycle_{};  // the cycle begun last
  std::uint64_t lost_{0}, refused_{0}, unsent_{0}, late_{0}, box_commands_{0};
};

}  // namespace coulomb
