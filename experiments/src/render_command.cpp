#include "render_command.h"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "coulomb/core/errors.h"
#include "coulomb/env/renderer.h"
#include "coulomb/env/replay_log.h"

namespace coulomb {

std::string render_command(const RenderCommandOptions& o) {
  const SceneConfig scene = load_scene_config(o.scene);
  if (!o.frames_dir.empty()) std::filesystem::create_directories(o.frames_dir);
  std::vector<RenderFrame> frames;
  const long every = std::max(1, o.every);
  long index = 0;
  double control_period = 0.0;
  read_replay_file(
      o.log,
      [&](const nlohmann::json& header) {
        if (replay_header_number(header, "field", "length", o.log) != scene.field.length ||
            replay_header_number(header, "field", "width", o.log) != scene.field.width)
          throw ConfigError(o.log, 1, "the log was recorded on another field than " + o.scene);
        control_period = replay_header_number(header, nullptr, "control_period", o.log);
      },
      [&](const PlayFrame& f, const nlohmann::json&) {
        if (index++ % every != 0) return;
        RenderFrame frame;
        for (const RobotFrame& r : f.robots) frame.robots.push_back({r.x, r.y, r.yaw});
        frame.ball_x = f.ball[0];
        frame.ball_y = f.ball[1];
        frame.ball_z = f.ball[2];
        frames.push_back(std::move(frame));
      });
  RenderOptions options;
  options.width = o.width;
  options.height = o.height;
  options.fps = 1.0 / (control_period * static_cast<double>(every));
  options.mp4 = o.out;
  options.frames_dir = o.frames_dir;
  render_frames(scene, frames, options);
  return "rendered " + std::to_string(frames.size()) + " frames to " + (o.out.empty() ? o.frames_dir : o.out) + "\n";
}

}  // namespace coulomb
