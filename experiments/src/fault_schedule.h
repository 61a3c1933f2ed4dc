#pragma once
// A competition-like fault schedule for one match (thesis fig. 6.1): what a robot team meets
// in a tournament's ten minutes, drawn from a seed. Per team: two camera disconnects (1-5 s),
// two bursts of corrupt frames (0.5-2 s), a motor-driver fault (1-3 s), an intranet loss
// (2-10 s) and an exception thrown inside each of the five layers, each on a robot and at a
// time drawn uniformly, no two windows of one robot within a second of each other.
#include <cstdint>
#include <vector>

#include "coulomb/env/match.h"

namespace coulomb {

std::vector<FaultWindow> competition_faults(std::uint64_t seed, double match_seconds);

}  // namespace coulomb
