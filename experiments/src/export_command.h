#pragma once
// `coulomb export RUN_DIR|TEAM.xml --out DIR`: a self-contained, verifiable bundle of a team
// for the robots. DIR holds the team file with its tree beside it (no path leaves the bundle),
// the scene the team was trained in (the one source of the robot's kinematics, motor profile
// and speed limits), provenance.json, and MANIFEST.sha256 over every file. DIR appears whole
// or not at all.
#include <string>

namespace coulomb {

struct ExportOptions {
  std::string source;  // a run folder (its params.xml) or a team file
  std::string out;
  std::string scene;   // default: the run's experiment's scene, else the shipped MSL scene
};

// Returns the report line; throws ConfigError / std::runtime_error naming the file.
std::string export_bundle(const ExportOptions& options);

}  // namespace coulomb
