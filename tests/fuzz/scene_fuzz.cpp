#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/env/scene_config.h"

// The scene file: accepted or refused with ConfigError, nothing else.
extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::SceneConfig scene = coulomb::parse_scene_config(text, "fuzz.xml");
    if (!(scene.robot.drive.dribble_speed <= scene.robot.drive.top_speed)) __builtin_trap();
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
