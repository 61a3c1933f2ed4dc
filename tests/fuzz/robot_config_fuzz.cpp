// Any text: a robot file that loads, or one ConfigError; a loaded one builds its gate.
#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/stack/robot_config.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  static const coulomb::ChannelRegistry registry = coulomb::ChannelRegistry::with_builtin_channels();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::RobotConfig config = coulomb::parse_robot_config(text, "fuzz.xml", registry);
    (void)coulomb::make_gate(config, registry);  // channels are built, never opened: no socket is bound
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
