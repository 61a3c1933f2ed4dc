// Any bytes: refused or decoded; a decoded trace or hello encodes back to the same bytes.
#include <cstring>

#include "coulomb/stack/trace_wire.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const auto decoded = coulomb::decode_trace(data, size);
  if (!decoded) return 0;
  const coulomb::TraceDatagram again = decoded->kind == coulomb::TraceKind::Hello
                                           ? coulomb::encode_hello(decoded->player, decoded->stamp, decoded->ports)
                                           : coulomb::encode_trace(decoded->trace, decoded->player);
  if (again.size != size || std::memcmp(again.bytes.data(), data, size) != 0) __builtin_trap();
  return 0;
}
