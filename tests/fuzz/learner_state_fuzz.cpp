#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/learning/learner_state.h"

// A learner's checkpoint text: refused with ConfigError, or accepted and written back to the
// same text it reads as (the state round-trips exactly).
extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::LearnerState s = coulomb::LearnerState::parse(text, "fuzz-state.txt");
    const std::string written = s.text();
    if (coulomb::LearnerState::parse(written, "rewritten").text() != written) __builtin_trap();
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
