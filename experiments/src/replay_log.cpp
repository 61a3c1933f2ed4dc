#include "replay_log.h"

#include <cmath>
#include <fstream>

#include "coulomb/core/errors.h"
#include "coulomb/env/play_frame.h"

namespace coulomb {

using nlohmann::json;

namespace {

// What the viewer and the renderer read from the header: the field and the cycle.
void check_header(const json& header, const std::string& log_path) {
  auto positive = [&](const json& parent, const char* key) {
    if (!parent.is_object() || !parent.contains(key) || !parent[key].is_number() || !(parent[key].get<double>() > 0.0) ||
        !std::isfinite(parent[key].get<double>()))
      throw ConfigError(log_path, 1, std::string("the header's ") + key + " must be a positive number");
  };
  if (!header.contains("field")) throw ConfigError(log_path, 1, "the header has no field");
  for (const char* key : {"length", "width"}) positive(header["field"], key);
  positive(header, "control_period");
}

}  // namespace

void for_each_replay_frame(const std::string& log_path, const std::function<void(const json&)>& on_header,
                           const std::function<void(const json&)>& on_frame) {
  std::ifstream in(log_path);
  if (!in) throw ConfigError(log_path, 0, "cannot open replay log");
  std::string text;
  int line_number = 0;
  while (std::getline(in, text)) {
    ++line_number;
    json record;
    try {
      record = json::parse(text);
    } catch (const json::exception& e) {
      throw ConfigError(log_path, line_number, std::string("not a JSON record: ") + e.what());
    }
    if (line_number == 1) {
      if (!record.is_object() || !record.contains("coulomb_replay") || record["coulomb_replay"] != 1)
        throw ConfigError(log_path, 1, "not a coulomb replay log (no coulomb_replay: 1 header)");
      check_header(record, log_path);
      on_header(record);
      continue;
    }
    json f;
    try {
      // The log's own reader checks the whole record (sizes, ranges, finite numbers) before
      // anything indexes into it.
      (void)parse_frame_json(record);
      f["t"] = record.at("t");
      f["b"] = record.at("ball");
      f["s"] = record.at("score");
      f["h"] = record.at("half");
      f["ref"] = record.at("ref");
      f["i"] = record.at("issued");
      f["c"] = record.contains("calls") ? record.at("calls") : json::array();
      json robots = json::array();
      for (const json& r : record.at("robots")) {
        json faults = r.contains("fault_list") ? r["fault_list"] : json::array();
        robots.push_back({r.at("x"), r.at("y"), r.at("yaw"), r.at("l"), r.at("a"), r.at("psi"), r.at("fm")[0],
                          r.at("fm")[1], r.at("fk")[0], r.at("fk")[1], r.at("ft")[0], r.at("ft")[1], r.at("kick"),
                          r.at("faults"), r.at("path"), faults});
      }
      f["r"] = robots;
    } catch (const std::exception& e) {  // json::exception, or the reader's invalid_argument
      throw ConfigError(log_path, line_number, std::string("malformed replay record: ") + e.what());
    }
    on_frame(f);
  }
  if (line_number == 0) throw ConfigError(log_path, 1, "empty replay log");
}

ReplayLog read_replay_log(const std::string& log_path) {
  ReplayLog log;
  log.frames = json::array();
  for_each_replay_frame(
      log_path, [&](const json& header) { log.header = header; }, [&](const json& frame) { log.frames.push_back(frame); });
  return log;
}

}  // namespace coulomb
