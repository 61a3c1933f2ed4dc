#pragma once
// The team file (configs/teams/*.xml): θ plus the decision tree it plays with. Format
// documented in configs/README.md.
#include <string>

#include "coulomb/params/theta.h"
#include "coulomb/protocol/localization.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

constexpr int kTeamFormatVersion = 1;

struct TeamFile {
  std::string name;
  TeamColor color{TeamColor::Magenta};
  std::string tree_path;  // resolved against the team file's folder
  Theta theta{{}, {}};
  // How its world model places the world (<world-model localization="...">; a robot's
  // config may override it).
  Localization localization{Localization::Arpl};
};

// Throws ConfigError (file:line) on any malformed, unknown, missing or out-of-bounds entry.
TeamFile load_team_file(const std::string& path);
TeamFile parse_team_file(const std::string& text, const std::string& name, const std::string& base_dir);

// Writes every value with full precision so load(write(t)) == t; the file appears whole or
// not at all (temp file + fsync + rename).
std::string team_file_to_xml(const TeamFile& team, const std::string& tree_reference);
void write_team_file(const std::string& path, const TeamFile& team, const std::string& tree_reference);

}  // namespace coulomb
