#pragma once
// Reading the replay log `coulomb match --log` writes (JSON lines: a header, then one record
// per agent cycle) into the compact form the viewer and the renderer use.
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

}  // namespace coulomb
