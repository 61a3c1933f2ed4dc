#include "coulomb/stack/robot_config.h"

#include <set>

#include "coulomb/core/xml_file.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

using tinyxml2::XMLElement;

RobotConfig parse(const XmlFile& f, const ChannelRegistry& registry) {
  const XMLElement& root = f.root("coulomb-robot", kRobotConfigFormatVersion);
  f.only_attrs(root, {"format"});
  RobotConfig c;
  c.file = f.name();
  std::set<std::string> seen;
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag != "input" && tag != "output" && !seen.insert(tag).second) f.fail(*e, "<" + tag + "> given twice");
    if (tag == "player") {
      f.only_attrs(*e, {"number", "color"});
      c.player_number = f.integer(*e, "number");
      if (c.player_number < 1 || c.player_number > 5) f.fail(*e, "player number must be 1..5 (1 keeps goal)");
      if (const auto color = f.optional_attr(*e, "color")) {
        c.color = from_string<TeamColor>(*color);
        if (!c.color) f.fail(*e, "unknown team color '" + *color + "' (Magenta or Cyan)");
      }
    } else if (tag == "cycle") {
      f.only_attrs(*e, {"period", "watchdog"});
      if (const auto p = f.optional_number(*e, "period")) c.period = *p;
      if (const auto w = f.optional_number(*e, "watchdog")) c.watchdog_timeout = *w;
      if (!(c.period >= 0.005 && c.period <= 1.0)) f.fail(*e, "cycle period must be 0.005 .. 1 s");
      if (!(c.watchdog_timeout > c.period && c.watchdog_timeout <= 10.0))
        f.fail(*e, "watchdog must be longer than the period and at most 10 s");
    } else if (tag == "checkpoint") {
      f.only_attrs(*e, {"file", "interval"});
      const std::string path = f.attr(*e, "file");
      if (path.empty() || path.back() == '/') f.fail(*e, "checkpoint file must name a file");
      c.checkpoint_path = path.front() == '/' ? path : folder_of(f.name()) + path;
      if (const auto i = f.optional_number(*e, "interval")) c.checkpoint_interval = *i;
      if (!(c.checkpoint_interval >= 0.1 && c.checkpoint_interval <= 3600.0))
        f.fail(*e, "checkpoint interval must be 0.1 .. 3600 s");
    } else if (tag == "telemetry") {
      f.only_attrs(*e, {"address"});
      try {
        c.telemetry = parse_endpoint(f.attr(*e, "address"));
      } catch (const std::invalid_argument& err) {
        f.fail(*e, std::string("telemetry address: ") + err.what());
      }
      if (c.telemetry->port == 0) f.fail(*e, "telemetry address needs a port");
    } else if (tag == "world-model") {
      f.only_attrs(*e, {"localization", "field_length", "field_width"});
      const std::string name = f.attr(*e, "localization");
      c.localization = from_string<Localization>(name);
      if (!c.localization) f.fail(*e, "localization '" + name + "' is none of arpl, two-flag, trilateration, particle-filter");
      if (const auto l = f.optional_number(*e, "field_length")) c.field_length = *l;
      if (const auto w = f.optional_number(*e, "field_width")) c.field_width = *w;
      if (!(c.field_length >= 4.0 && c.field_length <= 40.0) || !(c.field_width >= 3.0 && c.field_width <= 30.0))
        f.fail(*e, "field_length must be 4 .. 40 m and field_width 3 .. 30 m");
    } else if (tag == "input" || tag == "output") {
      (tag == "input" ? c.inputs : c.outputs).push_back(read_channel_spec(f, *e, registry));
    } else {
      f.fail(*e, "unknown element <" + tag + "> (allowed: player, cycle, checkpoint, telemetry, world-model, input, output)");
    }
  }
  if (c.inputs.empty() || c.outputs.empty()) f.fail(root, "a robot needs at least one <input> and one <output> channel");
  if (seen.count("player") == 0) f.fail(root, "<player number=\"N\"/> is required");
  bool lockstep = false;
  for (const ChannelSpec& in : c.inputs) {
    const auto clock = in.options.find("clock");
    lockstep = lockstep || (clock != in.options.end() && clock->second == "lockstep");
  }
  if (lockstep && !c.telemetry) f.fail(root, "a lockstep robot needs <telemetry address=\"HOST:PORT\"/>: where its simulator listens");
  return c;
}

}  // namespace

RobotConfig load_robot_config(const std::string& path, const ChannelRegistry& registry) {
  return parse(XmlFile::load(path), registry);
}

RobotConfig parse_robot_config(const std::string& text, const std::string& name, const ChannelRegistry& registry) {
  return parse(XmlFile::parse(text, name), registry);
}

std::unique_ptr<Gate> make_gate(const RobotConfig& config, const ChannelRegistry& registry) {
  return make_gate(config.inputs, config.outputs, config.file, registry);
}

}  // namespace coulomb
