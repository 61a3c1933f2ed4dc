#include "render_command.h"

#include <filesystem>

#include "coulomb/core/errors.h"
#include "coulomb/env/renderer.h"
#include "replay_log.h"

namespace coulomb {

std::string render_command(const RenderCommandOptions& o) {
  const ReplayLog log = read_replay_log(o.log);
  const SceneConfig scene = load_scene_config(o.scene);
  const auto& f = log.header.at("field");
  if (f.at("length").get<double>() != scene.field.length || f.at("width").get<double>() != scene.field.width)
    throw ConfigError(o.log, 1, "the log was recorded on another field than " + o.scene);
  if (!o.frames_dir.empty()) std::filesystem::create_directories(o.frames_dir);
  std::vector<RenderFrame> frames;
  const int every = std::max(1, o.every);
  for (std::size_t i = 0; i < log.frames.size(); i += static_cast<std::size_t>(every)) {
    const auto& record = log.frames[i];
    RenderFrame frame;
    for (const auto& r : record.at("r")) frame.robots.push_back({r[0].get<double>(), r[1].get<double>(), r[2].get<double>()});
    frame.ball_x = record.at("b")[0].get<double>();
    frame.ball_y = record.at("b")[1].get<double>();
    frame.ball_z = record.at("b")[2].get<double>();
    frames.push_back(std::move(frame));
  }
  RenderOptions options;
  options.width = o.width;
  options.height = o.height;
  options.fps = 1.0 / (log.header.at("control_period").get<double>() * every);
  options.mp4 = o.out;
  options.frames_dir = o.frames_dir;
  render_frames(scene, frames, options);
  return "rendered " + std::to_string(frames.size()) + " frames to " + (o.out.empty() ? o.frames_dir : o.out) + "\n";
}

}  // namespace coulomb
