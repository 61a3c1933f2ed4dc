#pragma once
// The MSL referee box's side of its base-station protocol (refbox_wire.h), for coulomb serve:
// a TCP port the two base stations connect to, every command written to every link (the box
// names the team a command is for in it, as mslrb2015 does), and the stations' worldstates
// read back and counted. Nothing here blocks but a write that waits for room, within a bound.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/gate/refbox_wire.h"
#include "coulomb/gate/udp_channels.h"

namespace coulomb {

struct RefboxServerStats {
  int links{0};          // connections taken
  int dropped{0};        // links closed: by the station, broken, or too slow to take a command
  int turned_away{0};    // connections beyond kMaxLinks
  int worldstates{0};    // well-formed worldstate messages read
  int refused{0};        // anything else a station sent (not JSON, not a worldstate, oversize)
};

class RefboxServer {
 public:
  static constexpr std::size_t kMaxLinks = 4;  // two stations, and room for each to reconnect
  // Listens on `listen` (port 0: the kernel picks; port()). Throws std::runtime_error when it cannot.
  explicit RefboxServer(const UdpEndpoint& listen);
  RefboxServer(const RefboxServer&) = delete;
  RefboxServer& operator=(const RefboxServer&) = delete;
  ~RefboxServer();

  std::uint16_t port() const { return port_; }
  // Takes the connections waiting, and reads what the links sent (closing the ones that ended).
  void service();
  // The message, whole, to every link; a link with no room for it within `seconds` is closed
  // (a box cannot hold the game for one station).
  void broadcast(const RefboxMessage& m, double seconds);
  // The messages written on the link whose far end is TCP port `peer_port`; nullopt: no such link.
  std::optional<std::uint32_t> written_to(std::uint16_t peer_port) const;
  const RefboxServerStats& stats() const { return stats_; }

 private:
  struct Link {
    int fd{-1};
    std::uint16_t peer_port{0};
    std::uint32_t written{0};
    RefboxFramer framer;
  };
  void close_link(std::size_t i);
  bool write_all(Link& link, const std::string& text, double seconds);

  int listener_{-1};
  std::uint16_t port_{0};
  std::vector<Link> links_;
  RefboxServerStats stats_;
};

}  // namespace coulomb
