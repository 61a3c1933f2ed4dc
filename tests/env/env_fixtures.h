#pragma once
#include <string>

#include "coulomb/env/scene_config.h"

namespace coulomb::test {
inline const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";
inline SceneConfig msl() { return load_scene_config(kConfigs + "scenes/msl.xml"); }
}  // namespace coulomb::test
