#include "coulomb/transfer/intranet.h"

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "coulomb/core/byte_codec.h"
#include "coulomb/protocol/version.h"

namespace coulomb {
namespace {

constexpr std::uint8_t kMagic = 'C';
constexpr std::size_t kHeader = 5;
constexpr double kMaxDistance = kMaxCoachDistance;
constexpr double kMaxBravity = kMaxBravityCoeff;

// CRC-16/CCITT-FALSE (poly 0x1021, init 0xffff), table-driven and eight bytes a step
// ("slicing-by-8"): every robot checks every datagram it hears each cycle, and the one-table
// loop, a byte at a time, was 5 % of a simulated match. kCrcTables[k][b] is the CRC of byte b
// followed by k zero bytes, so eight lookups that do not wait on each other replace eight that
// do. (Fletcher-16 was tried first: it cannot tell 0x00 from 0xff.)
constexpr std::array<std::array<std::uint16_t, 256>, 8> kCrcTables = [] {
  std::array<std::array<std::uint16_t, 256>, 8> t{};
  for (int byte = 0; byte < 256; ++byte) {
    auto crc = static_cast<std::uint16_t>(byte << 8);
    for (int bit = 0; bit < 8; ++bit) crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
    t[0][static_cast<std::size_t>(byte)] = crc;
  }
  for (std::size_t k = 1; k < 8; ++k)
    for (std::size_t b = 0; b < 256; ++b) {
      const std::uint16_t prev = t[k - 1][b];
      t[k][b] = static_cast<std::uint16_t>((prev << 8) ^ t[0][prev >> 8]);
    }
  return t;
}();

}  // namespace

std::uint16_t intranet_crc16(const std::uint8_t* data, std::size_t n) {
  std::uint16_t crc = 0xffff;
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const std::uint8_t* b = data + i;
    crc = static_cast<std::uint16_t>(kCrcTables[7][((crc >> 8) ^ b[0]) & 0xff] ^ kCrcTables[6][(crc ^ b[1]) & 0xff] ^
                                     kCrcTables[5][b[2]] ^ kCrcTables[4][b[3]] ^ kCrcTables[3][b[4]] ^
                                     kCrcTables[2][b[5]] ^ kCrcTables[1][b[6]] ^ kCrcTables[0][b[7]]);
  }
  for (; i < n; ++i) crc = static_cast<std::uint16_t>((crc << 8) ^ kCrcTables[0][((crc >> 8) ^ data[i]) & 0xff]);
  return crc;
}

namespace {

class Writer : public ByteWriter {
 public:
  explicit Writer(RawDatagram& d) : ByteWriter(d.bytes.data(), d.bytes.size()), d_(d) {}
  void polar(const Polar& p) {
    f64(p.distance);
    f64(p.angle);
  }
  // Every datagram is laid out to fit kMaxDatagramBytes: one that did not is this codec's bug,
  // and a truncated datagram must never go out as if whole.
  void finish() {
    u16(intranet_crc16(d_.bytes.data(), size()));
    if (!ok()) throw std::logic_error("intranet codec: a datagram overflowed its buffer");
    d_.size = static_cast<std::uint16_t>(size());
  }

 private:
  RawDatagram& d_;
};

class Reader : public ByteReader {
 public:
  Reader(const RawDatagram& d, std::size_t end) : ByteReader(d.bytes.data(), kHeader, end) {}
  // A position on an MSL field: 0..kMaxDistance m, |angle| <= 360°.
  Polar polar() {
    const double d = f64();
    const double a = f64();
    if (!(d >= 0.0 && d <= kMaxDistance && std::abs(a) <= 360.0)) fail();
    return {d, a};
  }
};

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void header(Writer& w, AgentType sender, std::uint8_t type, std::uint8_t player) {
  w.u8(kMagic);
  w.u8(static_cast<std::uint8_t>(kProtocolVersion));
  w.u8(static_cast<std::uint8_t>(sender));
  w.u8(type);
  w.u8(player);
}

}  // namespace

RawDatagram encode_datagram(const PlayerDatagram& d, AgentType sender) {
  RawDatagram raw;
  Writer w(raw);
  std::visit(Overloaded{
                 [&](const PlayerWorldData& p) {
                   header(w, sender, static_cast<std::uint8_t>(PlayerDataType::World), d.player_number);
                   w.u8(p.ball_seen ? 1 : 0);
                   w.polar(p.ball);
                   for (const LineSighting& line : p.lines) {
                     w.u8(static_cast<std::uint8_t>((line.seen ? 1 : 0) | (line.beyond ? 2 : 0)));
                     w.polar(line.nearest);
                   }
                   w.u8(static_cast<std::uint8_t>(p.owner));
                 },
                 [&](const BallOwningData& p) {
                   header(w, sender, static_cast<std::uint8_t>(PlayerDataType::BallOwning), d.player_number);
                   w.u8(p.owning ? 1 : 0);
                 },
                 [&](const DecisionVectorData& p) {
                   header(w, sender, static_cast<std::uint8_t>(PlayerDataType::DecisionVector), d.player_number);
                   w.u16(p.local);
                   w.polar(p.decision_vector);
                 },
                 [&](const ReportData& p) {
                   header(w, sender, static_cast<std::uint8_t>(PlayerDataType::Report), d.player_number);
                   w.u16(p.faults);
                   w.u16(p.restarts);
                 },
             },
             d.payload);
  w.finish();
  return raw;
}

RawDatagram encode_datagram(const CoachDatagram& d) {
  RawDatagram raw;
  Writer w(raw);
  const auto head = [&](CoachDataType t) { header(w, AgentType::Coach, static_cast<std::uint8_t>(t), d.target_player); };
  std::visit(Overloaded{
                 [&](const CoachWorldData& p) {
                   head(CoachDataType::World);
                   w.u8(p.ball_seen ? 1 : 0);
                   w.polar(p.ball);
                   w.u8(static_cast<std::uint8_t>(p.owner));
                 },
                 [&](const BravityCoeffData& p) {
                   head(CoachDataType::BravityCoeff);
                   w.f64(p.move);
                   w.f64(p.kick);
                 },
                 [&](const VirtualPointData& p) {
                   head(CoachDataType::VirtualPoint);
                   w.u8(p.active ? 1 : 0);
                   w.polar(p.point);
                 },
                 [&](const StrategyData& p) {
                   head(CoachDataType::Strategy);
                   w.u8(p.strategy);
                 },
                 [&](const RefereeCommandData& p) {
                   head(CoachDataType::RefereeCommand);
                   w.u32(p.session);
                   w.u16(p.serial);
                   w.u8(static_cast<std::uint8_t>(p.recent.size()));
                   for (RefereeCommand c : p.recent) w.u8(static_cast<std::uint8_t>(c));
                 },
             },
             d.payload);
  w.finish();
  return raw;
}

std::optional<DecodedDatagram> decode_datagram(const RawDatagram& raw, const char** error) {
  auto refuse = [&](const char* why) -> std::optional<DecodedDatagram> {
    if (error != nullptr) *error = why;
    return std::nullopt;
  };
  if (raw.size < kHeader + 2 || raw.size > raw.bytes.size()) return refuse("datagram length out of range");
  if (raw.bytes[0] != kMagic) return refuse("bad magic byte");
  if (raw.bytes[1] != kProtocolVersion) return refuse("protocol version mismatch");
  const std::size_t body_end = raw.size - 2u;
  const std::uint16_t sum = static_cast<std::uint16_t>(raw.bytes[body_end] | (raw.bytes[body_end + 1] << 8));
  if (sum != intranet_crc16(raw.bytes.data(), body_end)) return refuse("checksum mismatch");
  if (raw.bytes[2] > static_cast<std::uint8_t>(AgentType::Goalie)) return refuse("unknown sender type");
  const auto sender = static_cast<AgentType>(raw.bytes[2]);
  const std::uint8_t type = raw.bytes[3];
  const std::uint8_t player = raw.bytes[4];
  Reader r(raw, body_end);
  DecodedDatagram out{sender, PlayerDatagram{}};
  if (sender == AgentType::Coach) {
    CoachDatagram d;
    d.target_player = player;
    switch (static_cast<CoachDataType>(type)) {
      case CoachDataType::World: {
        CoachWorldData p;
        p.ball_seen = r.boolean();
        p.ball = r.polar();
        const std::uint8_t owner = r.u8();
        if (owner >= kBallOwnerCount) return refuse("unknown ball owner");
        p.owner = static_cast<BallOwner>(owner);
        d.payload = p;
        break;
      }
      case CoachDataType::BravityCoeff: {
        BravityCoeffData p;
        p.move = r.in_range(0.0, kMaxBravity);
        p.kick = r.in_range(0.0, kMaxBravity);
        d.payload = p;
        break;
      }
      case CoachDataType::VirtualPoint: {
        VirtualPointData p;
        p.active = r.boolean();
        p.point = r.polar();
        d.payload = p;
        break;
      }
      case CoachDataType::Strategy:
        d.payload = StrategyData{r.u8()};
        break;
      case CoachDataType::RefereeCommand: {
        RefereeCommandData p;
        p.session = r.u32();
        p.serial = r.u16();
        const std::uint8_t n = r.u8();
        if (n == 0 || n > kRelayedRefereeCommands) return refuse("relayed referee commands out of range");
        for (std::uint8_t i = 0; i < n && r.ok(); ++i) {
          const std::uint8_t c = r.u8();
          if (c >= static_cast<std::uint8_t>(RefereeCommand::Count)) return refuse("unknown referee command");
          p.recent.push_back(static_cast<RefereeCommand>(c));
        }
        d.payload = p;
        break;
      }
      default:
        return refuse("unsupported coach data type");
    }
    out.value = d;
  } else {
    PlayerDatagram d;
    d.player_number = player;
    switch (static_cast<PlayerDataType>(type)) {
      case PlayerDataType::World: {
        PlayerWorldData p;
        p.ball_seen = r.boolean();
        p.ball = r.polar();
        for (LineSighting& line : p.lines) {
          const std::uint8_t flags = r.u8();
          if (flags > 3) return refuse("unknown line flags");
          line.seen = (flags & 1) != 0;
          line.beyond = (flags & 2) != 0;
          line.nearest = r.polar();
        }
        const std::uint8_t owner = r.u8();
        if (owner >= kBallOwnerCount) return refuse("unknown ball owner");
        p.owner = static_cast<BallOwner>(owner);
        d.payload = p;
        break;
      }
      case PlayerDataType::BallOwning:
        d.payload = BallOwningData{r.boolean()};
        break;
      case PlayerDataType::DecisionVector: {
        DecisionVectorData p;
        p.local = r.u16();
        p.decision_vector = r.polar();
        d.payload = p;
        break;
      }
      case PlayerDataType::Report: {
        ReportData p;
        p.faults = r.u16();
        p.restarts = r.u16();
        d.payload = p;
        break;
      }
      default:
        return refuse("unsupported player data type");
    }
    out.value = d;
  }
  if (!r.ok()) return refuse("truncated payload or a number out of range");
  if (!r.at_end()) return refuse("trailing bytes after payload");
  return out;
}

}  // namespace coulomb
