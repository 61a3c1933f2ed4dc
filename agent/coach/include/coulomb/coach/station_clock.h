#pragma once
// A base station stepped in lockstep by a simulator (coulomb serve), as a lockstep robot is
// by its device port's ticks. Datagrams on the station's clock port, format version
// kStationClockWireVersion, little-endian, documented in configs/README.md ("Station clock
// datagrams"):
//   [0..3] "CLSC"  [4..5] version  [6] kind  [7] 0  [8..15] stamp (µs)
//   hello (station -> serve, until its first tick and whenever its box link's port changed; on
//         the wall clock once a second): its clock port u16, intranet port u16, its
//         referee-box link's own TCP port u16 (0: no link yet)
//   tick  (serve -> station): referee-box messages serve has written on the station's link u32
//   done  (station -> serve, after the cycle): coach datagrams sent in the cycle u16
// A cycle starts at each tick, with the tick's stamp, once the box's messages it counts have
// arrived on the TCP link (the two sockets race on the way); the station's intranet datagrams
// of that cycle go out before its done. decode_station_clock refuses anything else whole.
#include <array>
#include <cstdint>
#include <optional>

#include "coulomb/core/stamp.h"
#include "coulomb/gate/udp_channels.h"

namespace coulomb {

constexpr std::uint16_t kStationClockWireVersion = 1;
constexpr std::size_t kStationClockBytes = 22;  // the longest (hello)

enum class StationClockKind : std::uint8_t { Hello = 1, Tick = 2, Done = 3 };

struct StationClockMessage {
  StationClockKind kind{StationClockKind::Tick};
  Stamp stamp{};
  std::uint16_t clock_port{0};     // hello
  std::uint16_t intranet_port{0};  // hello
  std::uint16_t refbox_port{0};    // hello: 0 while the station has no link to the box
  std::uint32_t box_messages{0};   // tick
  std::uint16_t datagrams{0};      // done
};

struct StationClockDatagram {
  std::array<std::uint8_t, kStationClockBytes> bytes{};
  std::uint16_t size{0};
};

StationClockDatagram encode_station_clock(const StationClockMessage& m);
// nullopt on any defect (length, magic, version, kind, a negative stamp, a hello without a
// clock or intranet port); `error` (if given) says which.
std::optional<StationClockMessage> decode_station_clock(const std::uint8_t* data, std::size_t size,
                                                        const char** error = nullptr);

// The station's end of the clock: its own socket (`listen`), serve's at `serve`.
class StationClock {
 public:
  struct Config {
    UdpEndpoint serve;
    UdpEndpoint listen{"127.0.0.1", 0};
  };
  explicit StationClock(Config config);
  void hello(std::uint16_t intranet_port, std::uint16_t refbox_port);
  // The next tick within `seconds`; anything else that comes is refused (counted).
  std::optional<StationClockMessage> wait_for_tick(double seconds);
  void done(Stamp stamp, std::uint16_t datagrams);
  std::uint64_t refused() const { return refused_; }

 private:
  void send(const StationClockMessage& m);
  Config config_;
  UdpSocket socket_;
  std::array<std::uint8_t, kStationClockBytes + 1> buffer_{};
  std::uint64_t refused_{0};
};

}  // namespace coulomb
