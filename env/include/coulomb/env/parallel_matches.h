#pragma once
// Independent matches in worker processes: a match owns a whole core, and nothing is shared.
#include <map>
#include <string>
#include <vector>

#include "coulomb/env/match.h"

namespace coulomb {

struct MatchSpec {
  std::string home, away;  // team files ...
  std::uint64_t seed{1};
  const TeamFile* home_team{nullptr};  // ... or teams in memory (a learner's candidate θ)
  const TeamFile* away_team{nullptr};
};

struct MatchOutcome {
  int home_goals{0}, away_goals{0};
};

// One match: its teams from memory, or from files loaded once into `teams`.
MatchOutcome play_match(const MatchSpec& spec, const SceneConfig& scene, double minutes,
                        std::map<std::string, TeamFile>& teams);

// Plays every spec with `jobs` processes; outcomes come back in the order of `specs`.
// Throws std::runtime_error if a worker fails.
std::vector<MatchOutcome> play_matches(const std::vector<MatchSpec>& specs, const SceneConfig& scene, double minutes,
                                       int jobs);

}  // namespace coulomb
