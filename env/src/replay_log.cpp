#include "coulomb/env/replay_log.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "coulomb/core/errors.h"
#include "coulomb/env/field_frame.h"
#include "coulomb/protocol/names.h"

namespace coulomb {

using nlohmann::json;

namespace {

void append(std::string& s, const char* format, ...) __attribute__((format(printf, 2, 3)));
void append(std::string& s, const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  char buf[256];
  const int n = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  if (n < 0) {
    va_end(again);
    throw std::runtime_error("replay log: a record could not be formatted");
  }
  if (static_cast<std::size_t>(n) < sizeof buf) {
    s.append(buf, static_cast<std::size_t>(n));
  } else {  // never cut: a record is written whole or not at all
    const std::size_t at = s.size();
    s.resize(at + static_cast<std::size_t>(n) + 1);
    std::vsnprintf(&s[at], static_cast<std::size_t>(n) + 1, format, again);
    s.resize(at + static_cast<std::size_t>(n));
  }
  va_end(again);
}

// printf writes a NaN as "nan", which is not JSON: every logged value is a JSON number.
double finite(double v) { return std::isfinite(v) ? v : 0.0; }

void append_robot_trace(const RobotFrame& robot, const CycleTrace& t, std::string& line) {
  const Vec2& fm = t.fields[static_cast<int>(VectorType::Move)].vector;
  const Vec2& fk = t.fields[static_cast<int>(VectorType::Kick)].vector;
  const Vec2 m = rotate(fm, robot.yaw), k = rotate(fk, robot.yaw), ft = rotate(t.motion.decision_vector, robot.yaw);
  append(line, ",\"s\":%d,\"l\":%d,\"a\":\"%s\",\"psi\":\"%s\",", t.decision.strategy, t.decision.local,
         to_string(t.decision.atomic), to_string(t.psi.reason));
  append(line, "\"fm\":[%.3f,%.3f],\"fk\":[%.3f,%.3f],\"ft\":[%.3f,%.3f],\"kick\":%d,\"faults\":%zu,\"path\":[",
         finite(m.x()), finite(m.y()), finite(k.x()), finite(k.y()), finite(ft.x()), finite(ft.y()),
         t.actuators.kick ? 1 : 0, t.faults.size());
  for (std::size_t i = 0; i < t.decision.path.size(); ++i) append(line, "%s%d", i ? "," : "", t.decision.path[i]);
  line += "]";
  if (!t.faults.empty()) {
    line += ",\"fault_list\":[";
    for (std::size_t i = 0; i < t.faults.size(); ++i)
      append(line, "%s\"%s/%s\"", i ? "," : "", to_string(t.faults[i].kind), to_string(t.faults[i].channel));
    line += "]";
  }
  bool any_down = false;
  for (bool ok : t.layer_ok) any_down = any_down || !ok;
  if (any_down) {
    line += ",\"down\":[";
    bool first = true;
    for (int l = 0; l < kLayerCount; ++l)
      if (!t.layer_ok[static_cast<std::size_t>(l)]) {
        append(line, "%s\"%s\"", first ? "" : ",", to_string(static_cast<LayerId>(l)));
        first = false;
      }
    line += "]";
  }
}

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

// A robot's decision trace as the writer writes it: checked before a viewer indexes into it.
void check_robot_trace(const json& r) {
  for (const char* key : {"s", "l", "kick", "faults"})
    if (!r.contains(key) || !r[key].is_number_integer()) bad(std::string("robot ") + key + " must be an integer");
  for (const char* key : {"a", "psi"})
    if (!r.contains(key) || !r[key].is_string()) bad(std::string("robot ") + key + " must be a string");
  for (const char* key : {"fm", "fk", "ft"}) {
    if (!r.contains(key) || !r[key].is_array() || r[key].size() != 2 || !r[key][0].is_number() || !r[key][1].is_number())
      bad(std::string("robot ") + key + " must be two numbers");
  }
  if (!r.contains("path") || !r["path"].is_array()) bad("robot path must be an array");
  for (const json& node : r["path"])
    if (!node.is_number_integer()) bad("robot path holds node numbers");
  for (const char* key : {"fault_list", "down"}) {
    if (!r.contains(key)) continue;
    if (!r[key].is_array()) bad(std::string("robot ") + key + " must be an array");
    for (const json& name : r[key])
      if (!name.is_string()) bad(std::string("robot ") + key + " holds names");
  }
}

}  // namespace

std::string replay_header_line(const ReplayHeader& h) {
  // ordered_json: the format version stays the first thing a reader (or a person) sees.
  nlohmann::ordered_json j;
  j["coulomb_replay"] = kReplayFormat;
  j["scene"] = h.scene;
  j["seed"] = h.seed;
  j["seconds"] = h.seconds;
  j["control_period"] = h.control_period;
  const FieldSpec& f = h.field;
  j["field"] = {{"length", f.length},
                {"width", f.width},
                {"border", f.border},
                {"goal_width", f.goal_width},
                {"goal_height", f.goal_height},
                {"goal_depth", f.goal_depth},
                {"center_circle_radius", f.center_circle_radius},
                {"penalty_area_width", f.penalty_area_width},
                {"penalty_area_depth", f.penalty_area_depth},
                {"goal_area_width", f.goal_area_width},
                {"goal_area_depth", f.goal_area_depth}};
  j["rules"] = {{"restart_distance", h.restart_distance}, {"carry_limit", h.carry_limit}};
  j["robot_radius"] = h.robot_radius;
  j["ball_radius"] = h.ball_radius;
  j["teams"] = nlohmann::ordered_json::array();
  for (const ReplayTeam& t : h.teams)
    j["teams"].push_back({{"name", t.name}, {"color", t.color}, {"tree", t.tree}, {"locals", t.locals}});
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void append_replay_record(const PlayFrame& frame, const std::array<const CycleTrace*, kFrameRobots>& traces,
                          std::string& line) {
  line += '{';
  append_frame_json(frame, line);
  line += ",\"robots\":[";
  for (int r = 0; r < kFrameRobots; ++r) {
    const RobotFrame& robot = frame.robots[static_cast<std::size_t>(r)];
    line += r ? ",{" : "{";
    append_robot_json(robot, line);
    append_robot_trace(robot, *traces[static_cast<std::size_t>(r)], line);
    line += "}";
  }
  line += "]}\n";
}

double replay_header_number(const json& header, const char* group, const char* key, const std::string& name) {
  const json* parent = &header;
  if (group != nullptr) {
    if (!header.contains(group) || !header[group].is_object())
      throw ConfigError(name, 1, std::string("the header has no ") + group);
    parent = &header[group];
  }
  if (!parent->contains(key) || !(*parent)[key].is_number())
    throw ConfigError(name, 1, std::string("the header's ") + key + " must be a positive number");
  const double v = (*parent)[key].get<double>();
  if (!(v > 0.0) || !std::isfinite(v)) throw ConfigError(name, 1, std::string("the header's ") + key + " must be a positive number");
  return v;
}

void read_replay(std::istream& in, const std::string& name, const ReplayHeaderSink& on_header,
                 const ReplayRecordSink& on_record) {
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    json record;
    try {
      record = json::parse(text);
    } catch (const json::exception& e) {
      throw ConfigError(name, line_number, std::string("not a JSON record: ") + e.what());
    }
    if (line_number == 1) {
      if (!record.is_object() || !record.contains("coulomb_replay") || record["coulomb_replay"] != kReplayFormat)
        throw ConfigError(name, 1, "not a coulomb replay log (no coulomb_replay: 1 header)");
      // What every reader draws or counts with: the field and the cycle.
      for (const char* key : {"length", "width"}) replay_header_number(record, "field", key, name);
      replay_header_number(record, nullptr, "control_period", name);
      if (!record.contains("teams") || !record["teams"].is_array() || record["teams"].size() != 2)
        throw ConfigError(name, 1, "the header needs two teams");
      for (const json& team : record["teams"]) {
        if (!team.is_object() || !team.contains("name") || !team["name"].is_string())
          throw ConfigError(name, 1, "each team in the header needs a name");
        // The viewer labels path nodes and decisions from these.
        for (const char* key : {"tree", "locals"}) {
          if (!team.contains(key) || !team[key].is_array())
            throw ConfigError(name, 1, std::string("each team in the header needs its ") + key + " names");
          for (const json& label : team[key])
            if (!label.is_string()) throw ConfigError(name, 1, std::string("a team's ") + key + " holds names");
        }
      }
      on_header(record);
      continue;
    }
    PlayFrame frame;
    try {
      frame = parse_frame_json(record);  // sizes, ranges and finite numbers of the frame
      for (const json& robot : record.at("robots")) check_robot_trace(robot);
    } catch (const json::exception& e) {
      throw ConfigError(name, line_number, std::string("malformed replay record: ") + e.what());
    } catch (const std::invalid_argument& e) {
      throw ConfigError(name, line_number, std::string("malformed replay record: ") + e.what());
    }
    on_record(frame, record);
  }
  if (line_number == 0) throw ConfigError(name, 1, "empty replay log");
}

void read_replay_file(const std::string& path, const ReplayHeaderSink& on_header, const ReplayRecordSink& on_record) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "cannot open replay log");
  read_replay(in, path, on_header, on_record);
}

}  // namespace coulomb
