#pragma once
// `coulomb render LOG --out OUT.mp4 | --frames DIR`.
#include <string>

namespace coulomb {

struct RenderCommandOptions {
  std::string log, scene{"configs/scenes/msl.xml"}, out, frames_dir;
  int every{1};  // render every n-th cycle
  int width{1280}, height{720};
};

std::string render_command(const RenderCommandOptions& options);

}  // namespace coulomb
