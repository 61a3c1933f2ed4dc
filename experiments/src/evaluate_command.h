#pragma once
// `coulomb evaluate`: a candidate against a baseline over paired, side-swapped seeds, or a
// league of several teams with Bradley–Terry ratings.
#include <string>
#include <vector>

namespace coulomb {

struct EvaluateOptions {
  std::string candidate, baseline;
  std::vector<std::string> league;
  std::string scene{"configs/scenes/msl.xml"};
  int matches{20};  // per pairing; each seed is played twice, sides swapped
  int jobs{1};
  std::uint64_t seed{100000};  // seeds seed .. seed + matches/2 - 1; keep them apart from training seeds
  double minutes{2.0};
  std::string csv;  // one row per match
};

std::string evaluate(const EvaluateOptions& options);

}  // namespace coulomb
