#include "coulomb/stack/snapshot.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "coulomb/core/number_text.h"
#include "coulomb/core/xml_file.h"
#include "coulomb/protocol/names.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

using tinyxml2::XMLElement;
constexpr double kMaxSnapshotDistance = 25.0;

Snapshot parse(const XmlFile& f) {
  const XMLElement& root = f.root("coulomb-snapshot", kSnapshotFormatVersion);
  f.only_attrs(root, {"format", "name"});
  Snapshot s;
  s.file = f.name();
  s.name = f.attr(root, "name");
  bool has_vision = false, has_game = false, has_agent = false;
  std::vector<std::string> seen_tags;
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    for (const auto& t : seen_tags)
      if (t == tag) f.fail(*e, "<" + tag + "> given twice");
    seen_tags.push_back(tag);
    if (tag == "description") {
      s.description = e->GetText() != nullptr ? e->GetText() : "";
    } else if (tag == "agent") {
      has_agent = true;
      f.only_attrs(*e, {"number", "role"});
      const int number = f.integer(*e, "number");
      if (number < 1 || number > 9) f.fail(*e, "agent number must be 1..9");
      s.player_number = static_cast<std::uint8_t>(number);
      const std::string role = f.attr(*e, "role");
      const auto r = from_string<Role>(role);
      if (!r) f.fail(*e, "unknown role '" + role + "' (Player, Goalie)");
      s.role = *r;
    } else if (tag == "game") {
      has_game = true;
      f.only_attrs(*e, {"referee", "strategy"});
      std::istringstream commands(f.attr(*e, "referee"));
      std::string c;
      while (commands >> c) {
        const auto cmd = from_string<RefereeCommand>(c);
        if (!cmd) f.fail(*e, "unknown referee command '" + c + "'");
        s.referee.push_back(*cmd);
      }
      if (s.referee.size() > 4) f.fail(*e, "at most 4 referee commands fit in one cycle");
      s.strategy = f.attr(*e, "strategy");
      s.strategy_line = e->GetLineNum();
    } else if (tag == "robot") {
      f.only_attrs(*e, {"ball_in_handler", "kicker", "wheels"});
      s.ball_in_handler = f.optional_boolean(*e, "ball_in_handler").value_or(false);
      if (const auto k = f.optional_attr(*e, "kicker")) {
        if (*k == "Ready") s.kicker = KickerStatus::Ready;
        else if (*k == "Pending") s.kicker = KickerStatus::Pending;
        else f.fail(*e, "kicker must be Ready or Pending, got '" + *k + "'");
      }
      if (const auto w = f.optional_attr(*e, "wheels")) {
        std::istringstream in(*w);
        std::string token;
        int i = 0;
        while (in >> token) {
          if (i == kWheelCount) f.fail(*e, "wheels takes 3 speeds");
          s.wheel_speeds[static_cast<std::size_t>(i++)] = f.parse_number(*e, "wheels", token);
        }
        if (i != kWheelCount) f.fail(*e, "wheels takes 3 speeds");
      }
    } else if (tag == "coach") {
      f.only_attrs(*e, {"owner", "bravity_move", "bravity_kick", "virtual_distance", "virtual_angle"});
      if (const auto o = f.optional_attr(*e, "owner")) {
        const auto owner = from_string<BallOwner>(*o);
        if (!owner) f.fail(*e, "unknown ball owner '" + *o + "' (Me, Teammate, Opponent, Invisible, Free)");
        s.owner = owner;
      }
      const auto bm = f.optional_number(*e, "bravity_move");
      const auto bk = f.optional_number(*e, "bravity_kick");
      for (const auto& [name, value] : {std::pair{"bravity_move", bm}, std::pair{"bravity_kick", bk}})
        if (value && (*value < 0.0 || *value > kMaxBravityCoeff))
          f.fail(*e, std::string(name) + " must be in [0, " + exact_number_text(kMaxBravityCoeff) + "] (what a coach can send)");
      if (bm || bk) s.bravity = BravityCoeffData{bm.value_or(1.0), bk.value_or(1.0)};
      const auto vd = f.optional_number(*e, "virtual_distance");
      const auto va = f.optional_number(*e, "virtual_angle");
      if (vd.has_value() != va.has_value()) f.fail(*e, "a virtual point needs both virtual_distance and virtual_angle");
      if (vd) {
        if (*vd < 0.0 || *vd > kMaxCoachDistance)
          f.fail(*e, "virtual_distance must be in [0, " + exact_number_text(kMaxCoachDistance) + "] m");
        s.virtual_point = VirtualPointData{true, {*vd, *va}};
      }
    } else if (tag == "vision") {
      has_vision = true;
      f.only_attrs(*e, {});
      for (const XMLElement* o = e->FirstChildElement(); o != nullptr; o = o->NextSiblingElement()) {
        if (std::string(o->Name()) != "object") f.fail(*o, std::string("unknown element <") + o->Name() + "> in <vision>");
        f.only_attrs(*o, {"id", "distance", "angle"});
        const std::string id = f.attr(*o, "id");
        const auto vid = vision_id_from_text(id);
        if (!vid) f.fail(*o, "unknown vision object id '" + id + "'");
        const double d = f.number(*o, "distance");
        const double a = f.number(*o, "angle");
        if (d < 0.0) f.fail(*o, "distance must not be negative");
        if (d > kMaxSnapshotDistance) f.fail(*o, "distance beyond what a camera on an MSL field can see (25 m)");
        if (std::abs(a) > 360.0) f.fail(*o, "angle must lie within -360..360 degrees");
        if (s.vision.size() == kMaxVisionObjects) f.fail(*o, "more vision objects than one frame holds");
        s.vision.push_back({*vid, d, a});
      }
    } else {
      f.fail(*e, "unknown element <" + tag + "> in snapshot");
    }
  }
  if (!has_agent) f.fail(root, "snapshot has no <agent number=\"...\" role=\"...\"/>");
  if (!has_game) f.fail(root, "snapshot has no <game referee=\"...\" strategy=\"...\"/>");
  if (!has_vision) f.fail(root, "snapshot has no <vision> block");
  return s;
}

}  // namespace

Snapshot load_snapshot(const std::string& path) { return parse(XmlFile::load(path)); }
Snapshot parse_snapshot(const std::string& text, const std::string& name) { return parse(XmlFile::parse(text, name)); }

RawPercepts snapshot_percepts(const Snapshot& s, const Theta& theta, Stamp stamp) {
  RawPercepts p;
  p.stamp = stamp;
  p.vision_fresh = true;
  for (const VisionObject& v : s.vision) p.vision.push_back(v);
  for (RefereeCommand c : s.referee) p.referee.push_back(c);
  p.ball_in_handler = s.ball_in_handler;
  p.kicker = s.kicker;
  p.encoders.fresh = true;
  p.encoders.speeds = s.wheel_speeds;
  const int strategy = theta.strategy_index(s.strategy);
  if (strategy < 0) {
    std::string known;
    for (const auto& n : theta.strategies()) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(s.file, s.strategy_line, "strategy '" + s.strategy + "' is not in the team file (" + known + ")");
  }
  p.datagrams.push_back(encode_datagram(CoachDatagram{s.player_number, StrategyData{static_cast<std::uint8_t>(strategy)}}));
  if (s.owner) {
    CoachWorldData world;
    for (const VisionObject& v : s.vision)
      if (v.id == VisionId::Ball) {
        world.ball_seen = true;
        world.ball = {v.distance, v.angle};
      }
    // With no ball in the snapshot the coach has no position to report: the owner then only
    // matters once someone sees the ball.
    world.owner = *s.owner;
    p.datagrams.push_back(encode_datagram(CoachDatagram{s.player_number, world}));
  }
  if (s.bravity) p.datagrams.push_back(encode_datagram(CoachDatagram{s.player_number, *s.bravity}));
  if (s.virtual_point) p.datagrams.push_back(encode_datagram(CoachDatagram{s.player_number, *s.virtual_point}));
  return p;
}

}  // namespace coulomb
