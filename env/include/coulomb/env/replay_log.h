#pragma once
// The replay log: what `coulomb match --log` writes and `stats`, `replay` and `render` read.
// JSON lines: a header, then one record per agent cycle (the frame of play_frame.h and each
// robot's decision trace). This module owns both directions, so whatever the writer writes the
// reader takes back (tests/env/replay_log_test.cpp), and every reader checks a record the same
// way before anything indexes into it.
#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "coulomb/env/play_frame.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/stack/agent_stack.h"

namespace coulomb {

constexpr int kReplayFormat = 1;  // the header's "coulomb_replay"

struct ReplayTeam {
  std::string name;
  std::string color;
  std::vector<std::string> tree;    // node labels, by node index
  std::vector<std::string> locals;  // Local decision names, by index
};

struct ReplayHeader {
  std::string scene;
  std::uint64_t seed{0};
  double seconds{0.0};
  double control_period{0.0};
  FieldSpec field;
  double restart_distance{0.0}, carry_limit{0.0};
  double robot_radius{0.0}, ball_radius{0.0};
  std::array<ReplayTeam, 2> teams;
};

// The header line, '\n' included. Names come from user files: the JSON library escapes them
// and replaces invalid UTF-8, so the reader gets back what the team file said.
std::string replay_header_line(const ReplayHeader& header);

// One cycle's record, '\n' included, appended to `line`. `traces[r]` is robot r's last cycle;
// field vectors are logged in the field frame of the frame's pose, to be drawn as they are.
void append_replay_record(const PlayFrame& frame, const std::array<const CycleTrace*, kFrameRobots>& traces,
                          std::string& line);

// Reads a log: `on_header` with the checked header, then `on_record` with each cycle's frame and
// its whole record, one at a time, so a long match is never held in memory. `name` is what
// errors call the log. Throws ConfigError naming the line of the first record that is not a
// replay record, after passing on the records before it.
using ReplayHeaderSink = std::function<void(const nlohmann::json& header)>;
using ReplayRecordSink = std::function<void(const PlayFrame& frame, const nlohmann::json& record)>;
void read_replay(std::istream& in, const std::string& name, const ReplayHeaderSink& on_header,
                 const ReplayRecordSink& on_record);
void read_replay_file(const std::string& path, const ReplayHeaderSink& on_header, const ReplayRecordSink& on_record);

// A header value the reader needs to be a positive finite number (field sizes, the cycle).
double replay_header_number(const nlohmann::json& header, const char* group, const char* key, const std::string& name);

}  // namespace coulomb
