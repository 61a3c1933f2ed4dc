// Any input: a TeamFile or a ConfigError, never a crash or another exception.
#include <string>

#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coulomb::TeamFile team = coulomb::parse_team_file(text, "fuzz.xml", "/tmp");
    // What was read must write and read back to the same θ.
    const auto back = coulomb::parse_team_file(coulomb::team_file_to_xml(team, "tree.xml"), "back.xml", "/tmp");
    if (!(back.theta == team.theta)) __builtin_trap();
  } catch (const coulomb::ConfigError&) {
  }
  return 0;
}
