#pragma once
// `coulomb match` and `coulomb scene`.
#include <string>
#include <vector>

#include "coulomb/env/match.h"

namespace coulomb {

struct MatchOptions {
  std::string home, away;
  std::string scene{"configs/scenes/msl.xml"};
  std::uint64_t seed{1};
  double minutes{0.0};
  std::string log;
  bool quiet{false};
  std::vector<std::string> faults;
};

MatchConfig match_config(const MatchOptions& options);
// The score line and the per-team statistics table.
std::string format_result(const MatchResult& result);

}  // namespace coulomb
