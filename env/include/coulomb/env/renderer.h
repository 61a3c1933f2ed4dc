#pragma once
// Offscreen video of a replay with MuJoCo's own renderer on an OSMesa context: no display,
// no GPU. Frames go to ffmpeg, which writes an MP4 or a PNG sequence.
#include <string>
#include <vector>

#include "coulomb/env/simulation.h"

namespace coulomb {

struct RenderFrame {
  std::vector<Pose2> robots;  // field frame, kRobots of them
  double ball_x{0.0}, ball_y{0.0}, ball_z{0.0};
};

struct RenderOptions {
  int width{1280}, height{720};
  double fps{30.0};
  std::string mp4;         // write this video, or ...
  std::string frames_dir;  // ... a PNG per frame here
};

// Renders every frame; throws SimError when OSMesa, MuJoCo's renderer or ffmpeg fails.
void render_frames(const SceneConfig& scene, const std::vector<RenderFrame>& frames, const RenderOptions& options);

}  // namespace coulomb
