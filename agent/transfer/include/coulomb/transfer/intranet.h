#pragma once
// The team-intranet wire format (program 5.6's PlayerDatagram / CoachDatagram):
//   [0] 'C'  [1] protocol version  [2] sender AgentType  [3] data type  [4] player number
//   [5..n-3] payload, little-endian (u8, u16, f64)    [n-2..n-1] CRC-16/CCITT of bytes 0..n-3
// decode() checks magic, version, length, checksum, enum ranges and that every number is
// finite: a corrupt datagram is refused, never half-used.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

// The trailer's checksum: CRC-16/CCITT-FALSE (poly 0x1021, init 0xffff, no reflection).
std::uint16_t intranet_crc16(const std::uint8_t* data, std::size_t n);

RawDatagram encode_datagram(const PlayerDatagram& datagram, AgentType sender = AgentType::Player);
RawDatagram encode_datagram(const CoachDatagram& datagram);

struct DecodedDatagram {
  AgentType sender{AgentType::Player};
  std::variant<PlayerDatagram, CoachDatagram> value;
};

// nullopt on any defect; `error` (if given) says which.
std::optional<DecodedDatagram> decode_datagram(const RawDatagram& raw, const char** error = nullptr);

// The header's player byte without decoding the rest: a player's own number, or the player a
// coach datagram is for (0: every player). -1 for a datagram too short to have one.
inline int datagram_player(const RawDatagram& raw) { return raw.size > 4 ? raw.bytes[4] : -1; }

}  // namespace coulomb
