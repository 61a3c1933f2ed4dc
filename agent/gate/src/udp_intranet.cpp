#include "coulomb/gate/udp_intranet.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "coulomb/protocol/datagrams.h"

namespace coulomb {
namespace {

constexpr std::size_t kSenderByte = 2, kTypeByte = 3, kPlayerByte = 4, kHeaderBytes = 5;

FaultReport intranet_fault(Stamp now, FaultKind kind, double value) {
  FaultReport f;
  f.stamp = now;
  f.reporter = LayerId::Gate;
  f.channel = Channel::Intranet;
  f.kind = kind;
  f.value = value;
  return f;
}

// Datagrams that carry the same news: one sender, one data type, one addressed player.
bool same_news(const RawDatagram& a, const RawDatagram& b) {
  return a.size >= kHeaderBytes && b.size >= kHeaderBytes && a.bytes[kSenderByte] == b.bytes[kSenderByte] &&
         a.bytes[kTypeByte] == b.bytes[kTypeByte] && a.bytes[kPlayerByte] == b.bytes[kPlayerByte];
}

}  // namespace

std::uint64_t intranet_sequence_clock() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

int intranet_sender(const RawDatagram& d) {
  if (d.size < kHeaderBytes) return -1;
  const std::uint8_t type = d.bytes[kSenderByte], player = d.bytes[kPlayerByte];
  if (type == static_cast<std::uint8_t>(AgentType::Coach)) return 0;
  if (type != static_cast<std::uint8_t>(AgentType::Player) && type != static_cast<std::uint8_t>(AgentType::Goalie)) return -1;
  return player >= 1 && player < kIntranetSenders ? player : -1;
}

UdpIntranetInput::UdpIntranetInput(Config config) : config_(std::move(config)), opener_(config_.key) {
  parse_endpoint(config_.listen.address + ":" + std::to_string(config_.listen.port));  // a bad address fails now
}

void UdpIntranetInput::open() { socket_.emplace(rebind(config_.listen, socket_)); }

std::uint16_t UdpIntranetInput::local_port() const {
  if (!socket_) throw std::logic_error("udp-intranet: not open");
  return socket_->local_port();
}

// The budget counts records, not packets: a packet of forgeries costs a seal check each.
void UdpIntranetInput::read(Stamp now, RawPercepts& into, FaultReports& faults) {
  if (!socket_) open();
  int left = config_.max_datagrams_per_read;
  while (left > 0) {
    const std::size_t asked = std::min(static_cast<std::size_t>(left), UdpReceiveBatch::kMaxDatagrams);
    const std::size_t read = rx_.receive(*socket_, asked);
    for (std::size_t i = 0; i < read; ++i) take(now, i, left, into, faults);
    if (read < asked) break;  // the socket was emptied: asking again would find nothing
  }
}

// Packet i of the last read: each of its records opened, checked, and kept unless a newer one
// of its kind is, while the cycle's budget lasts (a record, or an empty or cut packet, costs
// one); what of it is over budget is one Overflow.
void UdpIntranetInput::take(Stamp now, std::size_t i, int& left, RawPercepts& into, FaultReports& faults) {
  const double size = static_cast<double>(rx_.length(i));
  if (left <= 0) {
    faults.push_back(intranet_fault(now, FaultKind::Overflow, size));
    return;
  }
  if (rx_.truncated(i) || rx_.length(i) == 0) {
    --left;
    faults.push_back(intranet_fault(now, FaultKind::CorruptDatagram, size));
    return;
  }
  auto records = sealed_records(rx_.data(i), rx_.length(i));
  const std::uint8_t* record = nullptr;
  std::size_t n = 0;
  while (records.next(record, n)) {
    if (left <= 0) {
      faults.push_back(intranet_fault(now, FaultKind::Overflow, static_cast<double>(n)));
      return;
    }
    --left;
    take_record(now, record, n, into, faults);
  }
}

void UdpIntranetInput::take_record(Stamp now, const std::uint8_t* record, std::size_t n, RawPercepts& into,
                                   FaultReports& faults) {
  RawDatagram datagram;
  int sender = -1;
  const SealVerdict v = opener_.open(record, n, datagram, sender);
  if (v != SealVerdict::Accepted) {
    const bool stale = v == SealVerdict::Replayed || v == SealVerdict::TooOld;
    faults.push_back(intranet_fault(now, stale ? FaultKind::OutOfSequence : FaultKind::CorruptDatagram, static_cast<double>(n)));
    return;
  }
  // A teammate holds the team key too; it still may not speak for another player.
  if (intranet_sender(datagram) != sender) {
    faults.push_back(intranet_fault(now, FaultKind::CorruptDatagram, static_cast<double>(sender)));
    return;
  }
  RawDatagram* older = std::find_if(into.datagrams.begin(), into.datagrams.end(),
                                    [&](const RawDatagram& d) { return same_news(d, datagram); });
  if (older != into.datagrams.end()) *older = datagram;
  else if (!into.datagrams.push_back(datagram))
    faults.push_back(intranet_fault(now, FaultKind::Overflow, static_cast<double>(into.datagrams.size())));
}

UdpIntranetOutput::UdpIntranetOutput(Config config) : config_(std::move(config)), mac_(config_.key) {
  if (config_.peers.empty() || config_.peers.size() > kMaxPeers)
    throw std::invalid_argument("udp-intranet: 1 to " + std::to_string(kMaxPeers) + " peers");
  for (std::size_t i = 0; i < config_.peers.size(); ++i) {
    const UdpEndpoint& p = config_.peers[i];
    if (p.port == 0) throw std::invalid_argument("udp-intranet: a peer needs a port (not 0)");
    // A peer named twice would take every datagram twice, the second each time a replay.
    for (std::size_t j = 0; j < i; ++j)
      if (config_.peers[j].address == p.address && config_.peers[j].port == p.port)
        throw std::invalid_argument("udp-intranet: peer " + endpoint_text(p) + " named twice");
  }
  if (!config_.sequence_clock) config_.sequence_clock = intranet_sequence_clock;
  batch_.reserve(kMaxTeamDatagrams * config_.peers.size(), kMaxTeamDatagrams * config_.peers.size() * kMaxSealedBytes);
}

void UdpIntranetOutput::open() {
  socket_.reset();
  socket_.emplace(UdpSocket::bound(config_.local));
  socket_->allow_broadcast();
  sequence_ = std::max(sequence_, config_.sequence_clock());
}

void UdpIntranetOutput::write(const ActuatorCommand& command) {
  if (command.intranet.empty()) return;
  if (!socket_) open();
  // The cycle's datagrams packed (one packet a cycle as a player writes them), each packet to
  // every peer.
  auto queue = [&](const std::uint8_t* data, std::size_t size) {
    for (const UdpEndpoint& peer : config_.peers) batch_.add(peer, data, size);
  };
  packet_.clear();
  for (const RawDatagram& d : command.intranet) {
    const int sender = intranet_sender(d);
    if (sender < 0) throw std::invalid_argument("udp-intranet: a datagram names no sender");
    packet_.add(mac_, sender, ++sequence_, d, queue);
  }
  if (!packet_.empty()) queue(packet_.data(), packet_.size());
  send_failures_ += batch_.flush_now(*socket_);
}

}  // namespace coulomb
