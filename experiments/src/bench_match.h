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
  // Each timing is repeated and its fastest kept: on a shared machine a single run picks up
  // whatever else ran (one-run ratios spread 0.81-0.86 here), and the fastest run is the one
  // least disturbed. Match and bare physics alternate so both see the same machine.
  int repeats{3};
  std::uint64_t seed{1};
};

// Runs the benchmark and returns its report; the figures are measured, never assumed.
std::string bench_match(const BenchMatchOptions& options);

}  // namespace coulomb
