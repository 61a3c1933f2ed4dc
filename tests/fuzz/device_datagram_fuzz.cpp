// Any bytes: refused or decoded; a decoded device datagram encodes back to the same bytes.
#include <cstring>
#include <variant>

#include "coulomb/gate/device_wire.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const auto decoded = coulomb::decode_device(data, size);
  if (!decoded) return 0;
  const coulomb::DeviceDatagram again = std::visit(
      [&](const auto& payload) { return coulomb::encode_device(payload, decoded->sequence, decoded->stamp); },
      decoded->payload);
  if (again.size != size || std::memcmp(again.bytes.data(), data, size) != 0) __builtin_trap();
  return 0;
}
