#include "coulomb/coach/station_clock.h"

#include <chrono>
#include <cstring>

#include "coulomb/core/byte_codec.h"

namespace coulomb {
namespace {

constexpr std::uint8_t kMagic[4] = {'C', 'L', 'S', 'C'};
constexpr std::size_t kHeaderBytes = 16;

std::size_t size_of(StationClockKind kind) {
  switch (kind) {
    case StationClockKind::Hello: return kHeaderBytes + 6;
    case StationClockKind::Tick: return kHeaderBytes + 4;
    case StationClockKind::Done: return kHeaderBytes + 2;
  }
  return 0;
}

}  // namespace

StationClockDatagram encode_station_clock(const StationClockMessage& m) {
  StationClockDatagram d;
  ByteWriter w(d.bytes.data(), d.bytes.size());
  for (std::uint8_t b : kMagic) w.u8(b);
  w.u16(kStationClockWireVersion);
  w.u8(static_cast<std::uint8_t>(m.kind));
  w.u8(0);
  w.i64(m.stamp.micros);
  switch (m.kind) {
    case StationClockKind::Hello:
      w.u16(m.clock_port);
      w.u16(m.intranet_port);
      w.u16(m.refbox_port);
      break;
    case StationClockKind::Tick: w.u32(m.box_messages); break;
    case StationClockKind::Done: w.u16(m.datagrams); break;
  }
  d.size = static_cast<std::uint16_t>(w.size());
  return d;
}

std::optional<StationClockMessage> decode_station_clock(const std::uint8_t* data, std::size_t size, const char** error) {
  auto refuse = [&](const char* why) -> std::optional<StationClockMessage> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (size < kHeaderBytes || size > kStationClockBytes) return refuse("wrong length");
  if (std::memcmp(data, kMagic, sizeof kMagic) != 0) return refuse("not a station clock datagram");
  ByteReader r(data, 4, size);
  if (r.u16() != kStationClockWireVersion) return refuse("unknown version");
  const std::uint8_t kind = r.u8();
  if (kind < 1 || kind > 3) return refuse("unknown kind");
  if (r.u8() != 0) return refuse("reserved byte not 0");
  StationClockMessage m;
  m.kind = static_cast<StationClockKind>(kind);
  if (size != size_of(m.kind)) return refuse("wrong length");
  m.stamp = Stamp{r.i64()};
  if (m.stamp.micros < 0) return refuse("negative stamp");
  switch (m.kind) {
    case StationClockKind::Hello:
      m.clock_port = r.u16();
      m.intranet_port = r.u16();
      m.refbox_port = r.u16();
      if (m.clock_port == 0 || m.intranet_port == 0) return refuse("no clock or intranet port");
      break;
    case StationClockKind::Tick: m.box_messages = r.u32(); break;
    case StationClockKind::Done: m.datagrams = r.u16(); break;
  }
  if (!r.ok() || !r.at_end()) return refuse("wrong length");
  return m;
}

StationClock::StationClock(Config config) : config_(std::move(config)), socket_(UdpSocket::bound(config_.listen)) {}

void StationClock::send(const StationClockMessage& m) {
  const StationClockDatagram d = encode_station_clock(m);
  socket_.send_to(config_.serve, d.bytes.data(), d.size);
}

void StationClock::hello(std::uint16_t intranet_port, std::uint16_t refbox_port) {
  StationClockMessage m;
  m.kind = StationClockKind::Hello;
  m.clock_port = socket_.local_port();
  m.intranet_port = intranet_port;
  m.refbox_port = refbox_port;
  send(m);
}

void StationClock::done(Stamp stamp, std::uint16_t datagrams) {
  StationClockMessage m;
  m.kind = StationClockKind::Done;
  m.stamp = stamp;
  m.datagrams = datagrams;
  send(m);
}

std::optional<StationClockMessage> StationClock::wait_for_tick(double seconds) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    bool truncated = false;
    // A bounded number a pass: a flood on the clock port ends the wait on time, as silence does.
    for (int budget = 64; budget > 0; --budget) {
      const auto n = socket_.receive(buffer_.data(), buffer_.size(), truncated);
      if (!n) break;
      const auto m = truncated ? std::nullopt : decode_station_clock(buffer_.data(), *n);
      if (m && m->kind == StationClockKind::Tick) return m;
      ++refused_;
    }
    const double left = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (left <= 0.0 || !socket_.wait_readable(left)) return std::nullopt;
  }
}

}  // namespace coulomb
