#pragma once
// `coulomb evaluate`: a candidate against a baseline over paired, side-swapped seeds, or a
// league of several teams with Bradley–Terry ratings.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coulomb {

struct EvaluateOptions {
  std::string candidate, baseline;
  std::vector<std::string> league;
  std::string scene{"configs/scenes/msl.xml"};
  int matches{20};  // per pairing; each seed is played twice, sides swapped
  int jobs{1};
  std::uint64_t seed{100000};  // seeds seed .. seed + matches/2 - 1; keep them apart from training seeds
  // Two halves of 2.5 minutes: the game holds about one goal per 10 minutes, so shorter
  // matches end 0-0 mostly and measure the kick-off line-up more than the team (README).
  double minutes{5.0};
  std::string csv;  // one row per match
};

// Throws (ConfigError naming the file and line, or std::invalid_argument) for any input
// evaluate would refuse, before it plays a match.
void check_evaluation_inputs(const EvaluateOptions& options);
// The report; `headline` (if given) gets its figures for the run registry.
std::string evaluate(const EvaluateOptions& options, nlohmann::json* headline = nullptr);

}  // namespace coulomb
