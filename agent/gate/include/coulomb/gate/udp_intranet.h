#pragma once
// The team intranet over UDP, sealed with the team key (intranet_seal.h). The output sends
// every datagram the player's Transfer layer wrote for its team (ActuatorCommand::intranet)
// to each peer, a cycle's packed in one packet (more only when they fill it); the input opens
// every record of what arrives at its port and hands the Transfer layer only
// datagrams whose seal verifies and that it did not take before. Refused datagrams are
// FaultReports on the Intranet channel: malformed, forged or not from the sender the seal
// names -> CorruptDatagram; replayed or too old -> OutOfSequence. IPv4 dotted quads only.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "coulomb/gate/gate.h"
#include "coulomb/gate/intranet_seal.h"
#include "coulomb/gate/udp_channels.h"

namespace coulomb {

// The seal's sender of an intranet datagram: 0 for the coach, else the player's number
// (the codec's header, intranet.h: [2] sender AgentType, [4] player number); -1 if neither.
int intranet_sender(const RawDatagram& datagram);

// The system clock in µs: where a sender's sequence starts at each open, so a sender started
// again is newer than anything its receivers took before (UdpIntranetOutput, coulomb serve).
std::uint64_t intranet_sequence_clock();

class UdpIntranetInput : public InputChannel {
 public:
  struct Config {
    UdpEndpoint listen;
    IntranetKey key;
    int max_datagrams_per_read{128};  // records a cycle: a flood is drained over several cycles
  };
  explicit UdpIntranetInput(Config config);
  std::string name() const override { return "udp-intranet"; }
  // Rebinds the port. The replay windows stay: a restarted gate must not take old datagrams again.
  void open() override;
  // Of several datagrams of one kind from one sender (and, from the coach, for one player)
  // in a cycle, the last to arrive replaces the others: the Transfer layer wants the news.
  void read(Stamp now, RawPercepts& into, FaultReports& faults) override;
  std::uint16_t local_port() const;
  std::optional<std::uint16_t> listening_port() const override {
    return socket_ ? std::optional<std::uint16_t>(local_port()) : std::nullopt;
  }
  int count(SealVerdict v) const { return opener_.count(v); }

 private:
  void take(Stamp now, std::size_t i, int& left, RawPercepts& into, FaultReports& faults);
  void take_record(Stamp now, const std::uint8_t* record, std::size_t size, RawPercepts& into, FaultReports& faults);
  Config config_;
  std::optional<UdpSocket> socket_;
  IntranetOpener opener_;
  UdpReceiveBatch rx_;  // a cycle's datagrams in one read
};

class UdpIntranetOutput : public OutputChannel {
 public:
  struct Config {
    UdpEndpoint local{"0.0.0.0", 0};
    std::vector<UdpEndpoint> peers;  // the coach and the teammates, or a broadcast address; no repeats
    IntranetKey key;
    // At each open the sequence jumps to this clock (µs) and then counts one per datagram,
    // so a robot started again is newer than anything its peers took before, and the
    // receivers' 64-datagram window holds 64 datagrams. Empty: the system clock, which must
    // not run back across restarts (an RTC or NTP): one that does is refused as too old.
    std::function<std::uint64_t()> sequence_clock;
  };
  static constexpr std::size_t kMaxPeers = 8;
  explicit UdpIntranetOutput(Config config);
  std::string name() const override { return "udp-intranet"; }
  void open() override;
  // A peer the network cannot reach now (a dropped link) costs that packet, counted, and
  // never the cycle: the motors' channel writes after this one. Throws std::invalid_argument
  // only for a datagram that names no sender (the stack's own bug).
  void write(const ActuatorCommand& command) override;
  std::uint64_t send_failures() const { return send_failures_; }  // packets, each a cycle's datagrams to one peer

 private:
  Config config_;
  IntranetMac mac_;  // the key's, ready for every datagram
  std::optional<UdpSocket> socket_;
  std::uint64_t sequence_{0};
  std::uint64_t send_failures_{0};
  SealedPacket packet_;
  UdpSendBatch batch_;  // a cycle's packets to every peer, in one system call
};

}  // namespace coulomb
