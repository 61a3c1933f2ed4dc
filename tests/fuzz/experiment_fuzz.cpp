#include <cmath>
#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/learning/experiment.h"

// The experiment file: accepted (with a plain name and finite, bounded match lengths) or
// refused with ConfigError.
extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::ExperimentConfig c = coulomb::parse_experiment(text, "fuzz/experiment.xml");
    if (c.name.empty() || c.name.find('/') != std::string::npos || c.name[0] == '.') __builtin_trap();
    if (!(c.minutes > 0.0) || !std::isfinite(c.minutes)) __builtin_trap();
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
