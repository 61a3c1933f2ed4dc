#include "coulomb/env/scene_config.h"

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "coulomb/core/xml_file.h"
#include "coulomb/stack/drive_spec_file.h"

namespace coulomb {
namespace {

using tinyxml2::XMLElement;

struct Field {
  const char* name;
  double* value;
  double min, max;  // inclusive
};

void read_fields(const XmlFile& f, const XMLElement& e, const std::vector<Field>& fields,
                 std::vector<const char*> names = {}) {
  for (const auto& x : fields) names.push_back(x.name);
  f.only_attrs(e, names);
  for (const auto& x : fields) {
    if (const auto v = f.optional_number(e, x.name)) *x.value = *v;
    if (*x.value < x.min || *x.value > x.max)
      f.fail(e, std::string(e.Name()) + " " + x.name + " = " + std::to_string(*x.value) + " is impossible (allowed " +
                    std::to_string(x.min) + " .. " + std::to_string(x.max) + ")");
  }
}

SceneConfig parse(const XmlFile& f) {
  const XMLElement& root = f.root("coulomb-scene", kSceneFormatVersion);
  f.only_attrs(root, {"format", "name"});
  SceneConfig s;
  s.file = f.name();
  s.name = f.attr(root, "name");
  double control_steps = s.physics.control_steps;
  const XMLElement* robot_element = nullptr;
  std::set<std::string> seen;
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    // Each section once: a second one would silently override the first.
    if (!seen.insert(tag).second) f.fail(*e, "<" + tag + "> given twice");
    if (tag == "field") {
      FieldSpec& x = s.field;
      read_fields(f, *e, {{"length", &x.length, 4, 60},
                          {"width", &x.width, 3, 40},
                          {"border", &x.border, 0.5, 5},
                          {"goal_width", &x.goal_width, 0.5, 10},
                          {"goal_height", &x.goal_height, 0.2, 3},
                          {"goal_depth", &x.goal_depth, 0.2, 3},
                          {"center_circle_radius", &x.center_circle_radius, 0.2, 10},
                          {"penalty_area_width", &x.penalty_area_width, 0.5, 30},
                          {"penalty_area_depth", &x.penalty_area_depth, 0.2, 10},
                          {"goal_area_width", &x.goal_area_width, 0.5, 30},
                          {"goal_area_depth", &x.goal_area_depth, 0.1, 10},
                          {"line_width", &x.line_width, 0.01, 0.5}});
      if (x.goal_width >= x.width) f.fail(*e, "goal_width must be smaller than the field width");
      if (x.penalty_area_width >= x.width || x.goal_area_width > x.penalty_area_width)
        f.fail(*e, "areas must fit: goal area <= penalty area < field width");
      if (2 * x.penalty_area_depth >= x.length || 2 * x.center_circle_radius >= x.width)
        f.fail(*e, "penalty areas and the centre circle must fit in the field");
    } else if (tag == "ball") {
      read_fields(f, *e, {{"radius", &s.ball.radius, 0.02, 0.5}, {"mass", &s.ball.mass, 0.01, 5},
                          {"rolling_friction", &s.ball.rolling_friction, 0, 0.1}});
    } else if (tag == "robot") {
      RobotSpec& r = s.robot;
      // The drive's attributes are read by the robot build's reader, the body's here.
      read_drive_attributes(f, *e, r.drive);
      read_fields(f, *e, {{"radius", &r.radius, 0.1, 0.5},
                          {"height", &r.height, 0.2, 1.5},
                          {"mass", &r.mass, 1, 100},
                          {"mouth_depth", &r.mouth_depth, 0.05, 1},
                          {"mouth_half_angle", &r.mouth_half_angle, 1, 90},
                          {"handler_max_turn_rate", &r.handler_max_turn_rate, 0.1, 50},
                          {"handler_steal_distance", &r.handler_steal_distance, 0.05, 2},
                          {"kick_direction_noise", &r.kick_direction_noise, 0, 20},
                          {"kick_speed_noise", &r.kick_speed_noise, 0, 0.5}},
                  drive_attribute_names());
      robot_element = e;
    } else if (tag == "physics") {
      read_fields(f, *e, {{"timestep", &s.physics.timestep, 1e-4, 0.02}, {"control_steps", &control_steps, 1, 200}});
      if (control_steps != static_cast<int>(control_steps)) f.fail(*e, "control_steps must be an integer");
      s.physics.control_steps = static_cast<int>(control_steps);
    } else if (tag == "vision") {
      VisionSpec& v = s.vision;
      v.occlusion = f.optional_boolean(*e, "occlusion").value_or(v.occlusion);
      read_fields(f, *e, {{"range", &v.range, 0.5, 30},
                          {"distance_noise", &v.distance_noise, 0, 2},
                          {"distance_noise_per_m", &v.distance_noise_per_m, 0, 1},
                          {"angle_noise", &v.angle_noise, 0, 45},
                          {"dropout", &v.dropout, 0, 1},
                          {"false_positive", &v.false_positive, 0, 1}},
                  {"occlusion"});
    } else if (tag == "odometry") {
      read_fields(f, *e, {{"slip_noise", &s.odometry_slip_noise, 0, 1}});
    } else if (tag == "intranet") {
      read_fields(f, *e, {{"latency", &s.intranet_latency, 0, 5}, {"loss", &s.intranet_loss, 0, 1}});
    } else if (tag == "referee") {
      read_fields(f, *e, {{"half_minutes", &s.half_minutes, 0.05, 60},
                          {"min_distance", &s.min_distance, 0.5, 5},
                          {"drop_ball_distance", &s.drop_ball_distance, 0.1, 5},
                          {"carry_limit", &s.carry_limit, 0.5, 60},
                          {"min_setup_seconds", &s.min_setup_seconds, 0.0, 60},
                          {"setup_seconds", &s.setup_seconds, 0.1, 60},
                          {"restart_seconds", &s.restart_seconds, 0.1, 60},
                          {"in_play_distance", &s.in_play_distance, 0.05, 5},
                          {"push_speed", &s.push_speed, 0.1, 20},
                          {"push_distance", &s.push_distance, 0.05, 10},
                          {"area_seconds", &s.area_seconds, 0.0, 60},
                          {"penalty_distance", &s.penalty_distance, 0.5, 10},
                          {"stalemate_seconds", &s.stalemate_seconds, 1, 600}});
      if (s.min_setup_seconds > s.setup_seconds) f.fail(*e, "min_setup_seconds must not exceed setup_seconds");
    } else {
      f.fail(*e, "unknown element <" + tag + "> in scene");
    }
  }
  // Checked once everything is read: the ball's radius may come after the robot.
  const RobotSpec& r = s.robot;
  if (r.mouth_depth <= r.radius + s.ball.radius || r.mouth_depth > r.radius + 2 * s.ball.radius + 0.2)
    f.fail(robot_element != nullptr ? *robot_element : root,
           "mouth_depth must exceed robot radius + ball radius (the ball cannot come nearer) by at most a ball");
  return s;
}

}  // namespace

SceneConfig load_scene_config(const std::string& path) { return parse_scene_config(XmlFile::read(path), path); }
SceneConfig parse_scene_config(const std::string& text, const std::string& name) {
  SceneConfig s = parse(XmlFile::parse(text, name));
  s.source = text;
  s.source_name = name;
  return s;
}

}  // namespace coulomb
