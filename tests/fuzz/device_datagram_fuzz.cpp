// Any bytes, as a packet: split into records that cover it exactly, each refused or decoded;
// a decoded device datagram encodes back to the same bytes.
#include <cstring>
#include <variant>

#include "coulomb/gate/device_wire.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  auto records = coulomb::device_records(data, size);
  const std::uint8_t* record = nullptr;
  std::size_t n = 0;
  const std::uint8_t* end = data;
  while (records.next(record, n)) {
    if (record != end || n == 0 || record + n > data + size) __builtin_trap();
    end = record + n;
    const auto decoded = coulomb::decode_device(record, n);
    if (!decoded) continue;
    const coulomb::DeviceDatagram again = std::visit(
        [&](const auto& payload) { return coulomb::encode_device(payload, decoded->sequence, decoded->stamp); },
        decoded->payload);
    if (again.size != n || std::memcmp(again.bytes.data(), record, n) != 0) __builtin_trap();
  }
  if (end != data + size) __builtin_trap();  // every byte in some record
  return 0;
}
