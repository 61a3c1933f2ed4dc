#pragma once
// The drive of a scene file's <robot> element (configs/README.md, "Scene file"): the one
// reader of those attributes. The simulator's scene parser calls it, and a robot reads its
// bundle's scene.xml with load_drive_spec, so the drive trained with is the drive run with.
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "coulomb/core/xml_file.h"
#include "coulomb/stack/drive_spec.h"

namespace coulomb {

// The scene file format this reader knows; the simulator's scene parser uses the same.
constexpr int kDriveSceneFormatVersion = 1;

// The <robot> attributes that are the drive's (the element holds the body's too).
const std::vector<const char*>& drive_attribute_names();

// Reads the drive attributes present on `robot` over `drive`, each checked against its range;
// ConfigError naming the file and line otherwise. Other attributes are the caller's.
void read_drive_attributes(const XmlFile& f, const tinyxml2::XMLElement& robot, DriveSpec& drive);

// The drive of the scene file at `path` (its <robot> element; the defaults without one).
// Only the drive is read: the rest of the scene is the simulator's.
DriveSpec load_drive_spec(const std::string& path);

}  // namespace coulomb
