#pragma once
// Reading the replay log `coulomb match --log` writes (JSON lines: a header, then one record
// per agent cycle) into the compact form the viewer and the renderer use.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace coulomb {

struct ReplayLog {
  nlohmann::json header;
  // Per cycle: {t, b: ball [x, y, z, vx, vy], s: score, h: half, ref, i: issued, r: robots},
  // each robot [x, y, yaw, local, atomic, psi, fm.x, fm.y, fk.x, fk.y, ft.x, ft.y, kick,
  // faults, path, fault names].
  nlohmann::json frames;
};

// Throws ConfigError naming the log and the line of any record that is not a replay record.
ReplayLog read_replay_log(const std::string& path);

// The same, a record at a time: `on_header` once, then `on_frame` with each cycle's compact
// frame, so a long match is never held in memory whole. Throws as read_replay_log does, at the
// first bad record (after the frames before it were passed on).
void for_each_replay_frame(const std::string& path, const std::function<void(const nlohmann::json&)>& on_header,
                           const std::function<void(const nlohmann::json&)>& on_frame);

}  // namespace coulomb
