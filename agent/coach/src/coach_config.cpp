#include "coulomb/coach/coach_config.h"

#include <set>
#include <stdexcept>

#include "coulomb/core/xml_file.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

using tinyxml2::XMLElement;

// The scene file format the simulator reads (env/scene.h); only <field>'s size is read here.
constexpr int kSceneFileFormat = 1;  // kDriveSceneFormatVersion (stack/drive_spec_file.h), kSceneFormatVersion (env)

CoachConfig parse(const XmlFile& f, const ChannelRegistry& registry) {
  const XMLElement& root = f.root("coulomb-coach", kCoachConfigFormatVersion);
  f.only_attrs(root, {"format"});
  CoachConfig c;
  c.file = f.name();
  std::set<std::string> seen;
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag != "input" && tag != "output" && !seen.insert(tag).second) f.fail(*e, "<" + tag + "> given twice");
    if (tag == "team") {
      f.only_attrs(*e, {"name", "address", "color"});
      if (const auto color = f.optional_attr(*e, "color")) {
        c.color = from_string<TeamColor>(*color);
        if (!c.color) f.fail(*e, "unknown team color '" + *color + "' (Magenta or Cyan)");
      }
      c.team_name = f.attr(*e, "name");
      if (c.team_name.empty() || c.team_name.size() > 64) f.fail(*e, "team name must be 1..64 characters");
      c.team_address = f.optional_attr(*e, "address").value_or("");
      if (c.team_address.size() > 64) f.fail(*e, "team address must be at most 64 characters");
    } else if (tag == "cycle") {
      f.only_attrs(*e, {"period"});
      c.period = f.number(*e, "period");
      if (!(c.period >= 0.005 && c.period <= 1.0)) f.fail(*e, "cycle period must be 0.005 .. 1 s");
    } else if (tag == "refbox") {
      f.only_attrs(*e, {"address", "retry_max", "worldstate_period"});
      try {
        c.refbox = parse_endpoint(f.attr(*e, "address"));
      } catch (const std::invalid_argument& err) {
        f.fail(*e, std::string("refbox address: ") + err.what());
      }
      if (c.refbox->port == 0) f.fail(*e, "refbox address needs a port (the box listens on 28098)");
      if (const auto r = f.optional_number(*e, "retry_max")) c.refbox_retry_max = *r;
      if (const auto w = f.optional_number(*e, "worldstate_period")) c.worldstate_period = *w;
      if (!(c.refbox_retry_max >= 0.5 && c.refbox_retry_max <= 60.0)) f.fail(*e, "retry_max must be 0.5 .. 60 s");
      if (!(c.worldstate_period >= 0.02 && c.worldstate_period <= 5.0))
        f.fail(*e, "worldstate_period must be 0.02 .. 5 s");
    } else if (tag == "relay") {
      f.only_attrs(*e, {"seconds"});
      c.relay_seconds = f.number(*e, "seconds");
      if (!(c.relay_seconds >= 0.0 && c.relay_seconds <= 10.0)) f.fail(*e, "relay seconds must be 0 .. 10");
    } else if (tag == "simulator") {
      f.only_attrs(*e, {"address", "listen", "clock", "referee_wait"});
      CoachConfig::Simulator sim;
      try {
        sim.address = parse_endpoint(f.attr(*e, "address"));
        if (const auto listen = f.optional_attr(*e, "listen")) sim.listen = parse_endpoint(*listen);
      } catch (const std::invalid_argument& err) {
        f.fail(*e, std::string("simulator: ") + err.what());
      }
      if (sim.address.port == 0) f.fail(*e, "the simulator's address needs a port");
      const std::string clock = f.optional_attr(*e, "clock").value_or("lockstep");
      if (clock != "lockstep" && clock != "wall") f.fail(*e, "clock must be lockstep or wall, not '" + clock + "'");
      sim.lockstep = clock == "lockstep";
      if (const auto w = f.optional_number(*e, "referee_wait")) sim.referee_wait = *w;
      if (!(sim.referee_wait >= 0.001 && sim.referee_wait <= 60.0)) f.fail(*e, "referee_wait must be 0.001 .. 60 s");
      c.simulator = sim;
    } else if (tag == "input" || tag == "output") {
      (tag == "input" ? c.inputs : c.outputs).push_back(read_channel_spec(f, *e, registry));
    } else {
      f.fail(*e, "unknown element <" + tag + "> (allowed: team, cycle, refbox, relay, simulator, input, output)");
    }
  }
  if (c.inputs.empty() || c.outputs.empty())
    f.fail(root, "a base station needs an <input> to hear its players and an <output> to speak to them");
  if (seen.count("team") == 0) f.fail(root, "<team name=\"...\" address=\"...\"/> is required");
  if (c.refbox && c.team_address.empty()) f.fail(root, "with a <refbox>, <team> needs the address the box names the team by");
  return c;
}

}  // namespace

CoachConfig load_coach_config(const std::string& path, const ChannelRegistry& registry) {
  return parse(XmlFile::load(path), registry);
}

CoachConfig parse_coach_config(const std::string& text, const std::string& name, const ChannelRegistry& registry) {
  return parse(XmlFile::parse(text, name), registry);
}

FieldSize load_field_size(const std::string& scene_path) {
  const XmlFile f = XmlFile::load(scene_path);
  const XMLElement& root = f.root("coulomb-scene", kSceneFileFormat);
  double length = 18.0, width = 12.0;  // the scene's defaults (env/scene.h)
  if (const XMLElement* field = root.FirstChildElement("field")) {
    // The same bounds as the simulator's scene parser.
    if (const auto l = f.optional_number(*field, "length")) length = *l;
    if (const auto w = f.optional_number(*field, "width")) width = *w;
    if (!(length >= 4 && length <= 60 && width >= 3 && width <= 40)) f.fail(*field, "field length 4..60 m, width 3..40 m");
  }
  return FieldSize{length / 2, width / 2};
}

}  // namespace coulomb
