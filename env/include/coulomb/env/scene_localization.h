#pragma once
// What an absolute localizer knows of the simulated world: the scene's field and the noise of
// its camera and encoders. The scene is the one source; the agent's defaults only stand in on
// a robot without a scene.
#include "coulomb/env/scene_config.h"
#include "coulomb/world/self_localizer.h"

namespace coulomb {

inline LocalizationConfig scene_localization(const SceneConfig& scene, Localization method) {
  LocalizationConfig c;
  c.method = method;
  c.map.length = scene.field.length;
  c.map.width = scene.field.width;
  c.noise.distance = scene.vision.distance_noise;
  c.noise.distance_per_m = scene.vision.distance_noise_per_m;
  c.noise.angle_deg = scene.vision.angle_noise;
  c.noise.odometry_slip = scene.odometry_slip_noise;
  return c;
}

}  // namespace coulomb
