#pragma once
// `coulomb audit`: the thesis's fig. 6.2 judged by the simulation (decision_audit.h). Samples
// decisions of a team's field players from seeded matches, plays every alternative Local
// decision from a branch of the match state, and writes to --out:
//   decisions.csv     one row per decision: taken, best, regret, verdict
//   alternatives.csv  every alternative's value per noise seed
//   summary.json      the settings and the verdict counts, overall, by strategy, by local
//   audit.gp/.svg/.png  the verdict distribution by strategy and by local decision (gnuplot)
//   index.html        one self-contained page: the figure, the tables, the poor decisions with
//                     replays of what the robot did and of the best alternative (replays/)
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace coulomb {

struct AuditOptions {
  std::string team, opponent;
  std::string scene{"configs/scenes/msl.xml"};
  int matches{11};
  int decisions{55};
  std::uint64_t seed{1};  // matches seed .. seed + matches - 1; the draw of decisions and noise
  double minutes{10.0};
  double horizon{3.0};
  int noise_seeds{3};
  double margin{0.01};
  int jobs{1};
  bool replays{true};  // replays of each poor decision and its best alternative
  std::string out;
};

// Throws (ConfigError naming the file and line, or std::invalid_argument) before playing.
void check_audit_inputs(const AuditOptions& options);
std::string audit_command(const AuditOptions& options, nlohmann::json* headline = nullptr);

}  // namespace coulomb
