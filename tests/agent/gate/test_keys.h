#pragma once
// Team keys for the intranet tests: 32 bytes of one value (tests need keys that differ, not secrets).
#include "coulomb/gate/intranet_seal.h"

namespace coulomb {

inline IntranetKey key_of(std::uint8_t fill) {
  IntranetKey k;
  k.bytes.fill(fill);
  return k;
}

}  // namespace coulomb
