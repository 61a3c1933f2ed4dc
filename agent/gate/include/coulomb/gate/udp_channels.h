#pragma once
// The robot's devices over UDP (device_wire.h): the camera and the wheel encoders send to
// one port of the robot, the motor and kicker driver listens on another. On a robot these
// are the gate's channels; a simulator can play the devices of a simulated body.
// IPv4 addresses only, as dotted quads: a robot's LAN has no name service to trust.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/gate/device_wire.h"
#include "coulomb/gate/gate.h"

namespace coulomb {

struct UdpEndpoint {
  std::string address{"127.0.0.1"};
  std::uint16_t port{0};
};

// "127.0.0.1:5000" -> endpoint; throws std::invalid_argument naming the text when it is not
// a dotted quad and a port in 0..65535.
UdpEndpoint parse_endpoint(const std::string& text);
// "127.0.0.1:5000": the text parse_endpoint reads back.
std::string endpoint_text(const UdpEndpoint& endpoint);

// A non-blocking UDP socket, closed with its owner.
class UdpSocket {
 public:
  // Bound to `local` (port 0: any free port); throws std::runtime_error when it cannot be.
  static UdpSocket bound(const UdpEndpoint& local);
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  std::uint16_t local_port() const { return port_; }  // read once at bind: a cycle asks for it
  int native_handle() const { return fd_; }  // for poll() over several sockets
  // Lets it send to a broadcast address (SO_BROADCAST); throws std::runtime_error if refused.
  void allow_broadcast();
  // One waiting datagram into `buffer`, nullopt when none waits. A datagram longer than
  // `capacity` is consumed whole and reported with `truncated`.
  std::optional<std::size_t> receive(std::uint8_t* buffer, std::size_t capacity, bool& truncated);
  // Waits up to `seconds` for a datagram to arrive; false when none did.
  bool wait_readable(double seconds);
  // Throws std::runtime_error when the datagram cannot be handed to the network. A datagram
  // the kernel has no room for now is dropped, as the network would: a robot's cycle never
  // waits for its socket.
  void send_to(const UdpEndpoint& to, const std::uint8_t* data, std::size_t size);

 private:
  explicit UdpSocket(int fd) : fd_(fd) {}
  int fd_{-1};
  std::uint16_t port_{0};
};

// Datagrams queued, then handed to the kernel together (sendmmsg): a simulator that sends a
// cycle's many datagrams at once (coulomb serve) pays a few system calls, not one a datagram.
// Sent in the order added. The queue's memory is kept from one cycle to the next.
class UdpSendBatch {
 public:
  static constexpr std::size_t kMaxDatagramBytes = 2048;
  // Throws std::invalid_argument for a bad address or a datagram over kMaxDatagramBytes.
  void add(const UdpEndpoint& to, const std::uint8_t* data, std::size_t size);
  // Sends every queued datagram through `socket`, waiting up to `seconds` for room rather than
  // drop one (a simulator that must deliver every datagram, coulomb serve), and empties the
  // queue; how many could not be sent in time.
  // Throws std::runtime_error when the network refuses a datagram outright.
  std::size_t flush(UdpSocket& socket, double seconds);
  // As a robot's cycle sends: what the kernel takes now, never waiting, never throwing; a
  // datagram it has no room for or refuses is dropped, and the rest are still tried. Empties
  // the queue; how many were dropped.
  std::size_t flush_now(UdpSocket& socket);
  // Room for `datagrams` of `bytes` in all, so that a cycle's sends allocate nothing.
  void reserve(std::size_t datagrams, std::size_t bytes);
  std::size_t size() const { return targets_.size(); }

 private:
  struct Target {
    std::uint32_t address{0};  // network order
    std::uint16_t port{0};     // network order
    std::size_t offset{0}, size{0};
  };
  // Sends targets_[from, from + n) in one sendmmsg; the count sent, or -1 with errno.
  int send_some(UdpSocket& socket, std::size_t from, std::size_t n);
  std::vector<std::uint8_t> bytes_;
  std::vector<Target> targets_;
};

// The datagrams waiting in a socket, read in one call (recvmmsg): a simulator that hears many
// datagrams a cycle (coulomb serve) pays a system call a socket, not one a datagram. The
// buffers are the batch's own, kept from one call to the next.
class UdpReceiveBatch {
 public:
  static constexpr std::size_t kMaxDatagrams = 64;
  static constexpr std::size_t kMaxDatagramBytes = 2048;
  UdpReceiveBatch();
  // Up to `max` (at most kMaxDatagrams) of the datagrams waiting in `socket`; how many (0:
  // none waited). What an earlier read held is gone. Throws std::runtime_error when the
  // socket has failed.
  std::size_t receive(UdpSocket& socket, std::size_t max = kMaxDatagrams);
  std::size_t size() const { return count_; }
  const std::uint8_t* data(std::size_t i) const { return bytes_.data() + i * kMaxDatagramBytes; }
  std::size_t length(std::size_t i) const { return lengths_[i]; }  // at most kMaxDatagramBytes
  // Longer than kMaxDatagramBytes: what data() holds is its start only.
  bool truncated(std::size_t i) const { return truncated_[i]; }

 private:
  std::vector<std::uint8_t> bytes_;
  std::array<std::size_t, kMaxDatagrams> lengths_{};
  std::array<bool, kMaxDatagrams> truncated_{};
  std::size_t count_{0};
};

// A socket bound to `configured` in place of `socket` (closed first); a port the kernel picked
// for `socket` is bound again when `configured` leaves the port to it (port 0).
UdpSocket rebind(const UdpEndpoint& configured, std::optional<UdpSocket>& socket);

// Vision frames and encoder readings, as the devices send them to `listen`. Each cycle takes
// the newest frame of each kind that arrived in sequence and on time; every other datagram is
// a FaultReport (CorruptDatagram, OutOfSequence), never used. A device's clock is not the
// robot's: "on time" is measured against the stream's fastest delivery so far, the smallest
// (cycle time - stamp) seen since the channel opened; a datagram whose (cycle time - stamp)
// exceeds it by more than `max_age` waited too long somewhere, and is late.
// Datagrams are not authenticated: the device port must be reachable from the robot's own
// devices only.
// With `lockstep` a simulator steps the robot (coulomb serve): the channel is the robot's
// clock, a cycle starting at each CycleTick with the tick's stamp; the datagrams before the
// tick are that cycle's. A packet may hold several datagrams (device_wire.h): a simulator
// sends a robot's cycle, its encoders, vision and tick, as one; a tick ends its packet, and
// what is packed after it is refused.
class UdpDeviceInput : public InputChannel {
 public:
  struct Config {
    UdpEndpoint listen;
    Stamp max_age{Stamp::from_seconds(0.1)};
    int max_datagrams_per_read{256};  // a flood is drained over several cycles, never all at once
    bool lockstep{false};
  };
  explicit UdpDeviceInput(Config config);
  std::string name() const override { return "udp-devices"; }
  void open() override;
  void read(Stamp now, RawPercepts& into, FaultReports& faults) override;
  bool is_cycle_clock() const override { return config_.lockstep; }
  std::optional<Stamp> wait_for_cycle(double seconds) override;
  std::uint16_t local_port() const;
  std::optional<std::uint16_t> listening_port() const override {
    return socket_ ? std::optional<std::uint16_t>(local_port()) : std::nullopt;
  }

 private:
  void take_or_refuse(Stamp now, const std::uint8_t* data, std::size_t size, bool truncated, int& left,
                      RawPercepts& into, FaultReports& faults);
  void hold(const std::uint8_t* data, std::size_t size, bool truncated);
  void take(Stamp now, const std::uint8_t* data, std::size_t size, RawPercepts& into, FaultReports& faults);
  Config config_;
  std::optional<UdpSocket> socket_;
  struct Stream {
    SequenceGuard sequence;
    std::optional<std::int64_t> fastest;  // smallest (cycle time - stamp) seen, µs
  };
  Stream vision_, encoders_;
  std::array<std::uint8_t, kMaxPacketBytes + 1> buffer_{};
  struct Held {
    DeviceDatagram datagram;
    bool truncated{false};
  };
  std::vector<Held> held_;  // lockstep: what came before the tick, at most max_datagrams_per_read
  std::size_t held_dropped_{0};
  std::size_t after_tick_{0};  // lockstep: records packed after their packet's tick, refused
};

// Actuator commands to the motor and kicker driver at `motors`, numbered in sequence.
class UdpActuatorOutput : public OutputChannel {
 public:
  struct Config {
    UdpEndpoint local;  // the port it sends from (0: any)
    UdpEndpoint motors;
  };
  explicit UdpActuatorOutput(Config config);
  std::string name() const override { return "udp-motors"; }
  void open() override;
  void write(const ActuatorCommand& command) override;

 private:
  Config config_;
  std::optional<UdpSocket> socket_;
  std::uint32_t sequence_{0};
};

}  // namespace coulomb
