// Any bytes: refused or decoded; a decoded datagram encodes back to the same bytes.
#include <algorithm>
#include <cstring>

#include "coulomb/transfer/intranet.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  coulomb::RawDatagram raw;
  raw.size = static_cast<std::uint16_t>(std::min(size, raw.bytes.size()));
  std::memcpy(raw.bytes.data(), data, raw.size);
  const auto decoded = coulomb::decode_datagram(raw);
  if (!decoded) return 0;
  const coulomb::RawDatagram again =
      std::holds_alternative<coulomb::CoachDatagram>(decoded->value)
          ? coulomb::encode_datagram(std::get<coulomb::CoachDatagram>(decoded->value))
          : coulomb::encode_datagram(std::get<coulomb::PlayerDatagram>(decoded->value), decoded->sender);
  if (again.size != raw.size || std::memcmp(again.bytes.data(), raw.bytes.data(), raw.size) != 0) __builtin_trap();
  return 0;
}
