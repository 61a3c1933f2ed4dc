#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/env/replay_log.h"

// The replay log: every record is read or refused with ConfigError, nothing else, and a frame
// that reads holds only finite numbers and robot indices in range.
extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    coulomb::read_replay(
        in, "fuzz.jsonl", [](const nlohmann::json&) {},
        [](const coulomb::PlayFrame& f, const nlohmann::json& record) {
          if (!std::isfinite(f.t) || record["robots"].size() != coulomb::kFrameRobots) __builtin_trap();
          for (double b : f.ball)
            if (!std::isfinite(b)) __builtin_trap();
          if (f.holder < -1 || f.holder >= coulomb::kFrameRobots) __builtin_trap();
        });
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
