#pragma once
// `coulomb bench match`: the simulation speed budget of DESIGN §6, measured in one run.
#include <string>

namespace coulomb {

struct BenchMatchOptions {
  std::string home{"configs/teams/baseline.xml"};
  std::string away{"configs/teams/baseline.xml"};
  std::string scene{"configs/scenes/msl.xml"};
  double minutes{2.0};
  int jobs{1};
  std::uint64_t seed{1};
};

// Runs the benchmark and returns its report; the figures are measured, never assumed.
std::string bench_match(const BenchMatchOptions& options);

}  // namespace coulomb
