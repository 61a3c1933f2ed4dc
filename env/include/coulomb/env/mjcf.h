#pragma once
// Generates the MuJoCo model of the scene: the field with lines and markers, walls around
// the border, goals with nets, the ball and ten planar robots (slide x, slide y, hinge z,
// driven by velocity actuators through the wheel model). Contacts that do nothing are off:
// robots never touch the floor; only the ball rolls on it.
#include <string>

#include "coulomb/env/scene_config.h"

namespace coulomb {

constexpr int kPlayersPerTeam = 5;

// "m1".."m5" for Magenta, "c1".."c5" for Cyan.
std::string robot_name(int team, int player);

std::string build_mjcf(const SceneConfig& scene);

}  // namespace coulomb
