#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/stack/snapshot.h"
#include "fuzz_theta.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::Snapshot s = coulomb::parse_snapshot(text, "fuzz.xml");
    coulomb::snapshot_percepts(s, coulomb::fuzz::theta(), coulomb::Stamp{0});
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
