#include "coulomb/stack/drive_spec_file.h"

#include <array>

namespace coulomb {
namespace {

struct DriveField {
  const char* name;
  double DriveSpec::*scalar;  // a DriveSpec member, or
  double MotorProfile::*motor;  // a motor profile member, or
  double OmniGeometry::*geometry;  // a geometry member
  double min, max;  // inclusive
};

// One table: the names the scene parser allows and the ranges both readers check.
const std::array<DriveField, 11> kDriveFields{{
    {"wheel_distance", nullptr, nullptr, &OmniGeometry::wheel_distance, 0.05, 0.5},
    {"max_wheel_speed", nullptr, &MotorProfile::max_wheel_speed, nullptr, 0.1, 10},
    {"acceleration", nullptr, &MotorProfile::acceleration, nullptr, 0.1, 50},
    {"deceleration", nullptr, &MotorProfile::deceleration, nullptr, 0.1, 50},
    {"emergency_deceleration", nullptr, &MotorProfile::emergency_deceleration, nullptr, 0.1, 100},
    {"top_speed", &DriveSpec::top_speed, nullptr, nullptr, 0.1, 10},
    {"dribble_speed", &DriveSpec::dribble_speed, nullptr, nullptr, 0.1, 10},
    {"max_omega", &DriveSpec::max_omega, nullptr, nullptr, 0.1, 50},
    {"dribble_omega", &DriveSpec::dribble_omega, nullptr, nullptr, 0.1, 50},
    {"kick_max_speed", &DriveSpec::kick_max_speed, nullptr, nullptr, 0.1, 30},
    {"max_lob", &DriveSpec::max_lob_deg, nullptr, nullptr, 0, 80},
}};

double& member(DriveSpec& d, const DriveField& x) {
  if (x.scalar != nullptr) return d.*(x.scalar);
  if (x.motor != nullptr) return d.motors.*(x.motor);
  return d.geometry.*(x.geometry);
}

}  // namespace

const std::vector<const char*>& drive_attribute_names() {
  static const std::vector<const char*> names = [] {
    std::vector<const char*> n;
    for (const DriveField& x : kDriveFields) n.push_back(x.name);
    return n;
  }();
  return names;
}

void read_drive_attributes(const XmlFile& f, const tinyxml2::XMLElement& robot, DriveSpec& drive) {
  for (const DriveField& x : kDriveFields) {
    double& value = member(drive, x);
    if (const auto v = f.optional_number(robot, x.name)) value = *v;
    if (value < x.min || value > x.max)
      f.fail(robot, std::string(robot.Name()) + " " + x.name + " = " + std::to_string(value) + " is impossible (allowed " +
                        std::to_string(x.min) + " .. " + std::to_string(x.max) + ")");
  }
  if (drive.dribble_speed > drive.top_speed) f.fail(robot, "dribble_speed must not exceed top_speed");
}

DriveSpec load_drive_spec(const std::string& path) {
  const XmlFile f = XmlFile::load(path);
  const tinyxml2::XMLElement& root = f.root("coulomb-scene", kDriveSceneFormatVersion);
  DriveSpec drive;
  const tinyxml2::XMLElement* robot = root.FirstChildElement("robot");
  if (robot != nullptr) {
    if (robot->NextSiblingElement("robot") != nullptr) f.fail(*robot->NextSiblingElement("robot"), "<robot> given twice");
    read_drive_attributes(f, *robot, drive);
  }
  return drive;
}

}  // namespace coulomb
