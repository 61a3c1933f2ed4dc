#include <string>

#include "coulomb/core/errors.h"
#include "run_records.h"

// CMA-ES's checkpoint.csv: refused with ConfigError, or accepted, and then the records written
// back by the run's own row writer read as the same records.
extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    bool torn = false;
    const auto records = coulomb::parse_checkpoint(text, "checkpoint.csv", torn);
    std::string again = coulomb::kCheckpointHeader;
    for (const auto& r : records) again += coulomb::checkpoint_row(r);
    bool torn_again = true;
    const auto back = coulomb::parse_checkpoint(again, "rewritten.csv", torn_again);
    if (torn_again || back.size() != records.size()) __builtin_trap();
    for (std::size_t i = 0; i < back.size(); ++i)
      if (back[i].index != records[i].index || back[i].generation != records[i].generation ||
          back[i].fitness != records[i].fitness || back[i].z != records[i].z)
        __builtin_trap();
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
