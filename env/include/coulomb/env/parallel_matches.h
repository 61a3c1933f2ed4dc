#pragma once
// Independent matches in worker processes: a match owns a whole core, and nothing is shared.
#include <array>
#include <cstdint>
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

// The soccer measures of `coulomb stats` an outcome carries beside the score, per team, so
// `evaluate` can show a gain as a skill: possession in tenths of a second, fouls of every kind.
enum class OutcomeMeasure : std::uint8_t { Shots, ShotsOnTarget, PassesAttempted, PassesCompleted, PossessionTenths, Fouls, Count };
constexpr std::size_t kOutcomeMeasureCount = static_cast<std::size_t>(OutcomeMeasure::Count);
using TeamMeasures = std::array<int, kOutcomeMeasureCount>;

// What the team's supervisors saw, per kind of fault and per layer (the breakdown `coulomb
// match` prints), carried for `evaluate`.
struct TeamFaultCounts {
  std::array<int, kFaultKindCount> by_kind{};
  std::array<int, kLayerCount> exceptions{}, restarts{};
  int stack_restarts{0};
};

struct MatchOutcome {
  int home_goals{0}, away_goals{0};
  std::array<TeamMeasures, 2> measures{};  // home, away
  std::array<TeamFaultCounts, 2> faults{};
  int measure(int team, OutcomeMeasure m) const {
    return measures[static_cast<std::size_t>(team)][static_cast<std::size_t>(m)];
  }
};
MatchOutcome outcome_of(const MatchResult& result);

// An outcome as fixed-size numbers, for a pipe or an MPI message.
constexpr std::size_t kTeamFaultNumbers = kFaultKindCount + 2 * kLayerCount + 1;
constexpr std::size_t kOutcomeNumbers = 2 + 2 * (kOutcomeMeasureCount + kTeamFaultNumbers);
std::array<std::int64_t, kOutcomeNumbers> outcome_numbers(const MatchOutcome& outcome);
MatchOutcome outcome_from_numbers(const std::array<std::int64_t, kOutcomeNumbers>& numbers);

// One match: its teams from memory, or from files loaded once into `teams`.
MatchOutcome play_match(const MatchSpec& spec, const SceneConfig& scene, double minutes,
                        std::map<std::string, TeamFile>& teams);

// Plays every spec with `jobs` processes; outcomes come back in the order of `specs`.
// Throws std::runtime_error if a worker fails.
std::vector<MatchOutcome> play_matches(const std::vector<MatchSpec>& specs, const SceneConfig& scene, double minutes,
                                       int jobs);

}  // namespace coulomb
