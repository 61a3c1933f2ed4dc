#pragma once
// The base station's TCP link to the MSL referee box (refbox_wire.h for the messages). It
// never blocks a cycle: poll() reads what has arrived and, while disconnected, tries to
// connect again after a back-off that doubles from `retry_min` to `retry_max` (a box that is
// restarted, or not up yet, is joined when it comes back). The clock is the caller's.
#include <cstdint>
#include <string>
#include <vector>

#include "coulomb/core/stamp.h"
#include "coulomb/gate/refbox_wire.h"
#include "coulomb/gate/udp_channels.h"

namespace coulomb {

struct RefboxClientStats {
  int connects{0};
  int disconnects{0};
  int messages{0};
  int not_json{0};
  int unknown_commands{0};
  int bad_fields{0};  // no command, or a field of the wrong type or range
  int oversize{0};
  int worldstates_sent{0};
  int worldstates_dropped{0};  // not connected, or the socket's buffer full
  int held_dropped{0};  // messages beyond what hold() keeps for the next poll (a flood)
};

class RefboxClient {
 public:
  struct Config {
    UdpEndpoint box{"127.0.0.1", kRefboxDefaultPort};  // IPv4 dotted quad, as the robots' channels
    Stamp retry_min{Stamp::from_seconds(0.5)};
    Stamp retry_max{Stamp::from_seconds(8.0)};
  };
  explicit RefboxClient(Config config);
  RefboxClient(const RefboxClient&) = delete;
  RefboxClient& operator=(const RefboxClient&) = delete;
  ~RefboxClient();

  // Connects if it is time to, reads every waiting byte, and appends the messages they
  // complete to `out`; a refused message is counted in stats(), never returned.
  void poll(Stamp now, std::vector<RefboxMessage>& out);
  // As poll(), but what arrives is held for the next poll() (a station waiting for its first
  // lockstep tick keeps its link and loses no command).
  void hold(Stamp now);
  // Lockstep (coulomb serve): reads, holding what arrives for the next poll(), until `count`
  // messages have been framed on this link since it was established, at most `seconds` of
  // wall time; false when they did not all come (or the link dropped).
  bool wait_for_messages(std::uint32_t count, Stamp now, double seconds);
  // Messages framed on this link since it was established (refused ones too): what the box
  // counts as sent on it.
  std::uint32_t framed() const { return framed_; }
  // The link's own TCP port (0: not connected): a lockstep box tells its stations apart by it.
  std::uint16_t local_port() const;
  // The caller's clock started again from an earlier stamp: a reconnect due later on the old
  // clock is due now.
  void restart_clock() { next_attempt_ = Stamp{}; }
  // One worldstate to the box; dropped (and counted) when not connected or when the socket
  // cannot take it whole right now (the next cycle sends a newer one).
  void send_worldstate(const RefboxWorldState& w);
  bool connected() const { return fd_ >= 0 && established_; }
  const RefboxClientStats& stats() const { return stats_; }

 private:
  void try_connect(Stamp now);
  void read(Stamp now, std::vector<RefboxMessage>& out);
  void drop(Stamp now);

  Config config_;
  int fd_{-1};
  bool established_{false};
  Stamp next_attempt_{};
  Stamp last_poll_{};
  Stamp backoff_{};
  std::string unsent_;  // the tail of a worldstate the socket took only part of
  RefboxFramer framer_;
  std::vector<RefboxMessage> held_;
  std::uint32_t framed_{0};
  RefboxClientStats stats_;
};

}  // namespace coulomb
