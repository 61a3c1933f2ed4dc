#pragma once
#include "coulomb/params/theta.h"

namespace coulomb::fuzz {
// The θ structure the fuzzed trees and snapshots are checked against.
inline const Theta& theta() {
  static const Theta t({"GotoBall", "Shoot", "KeepGoal"}, {"Attack", "Defend"});
  return t;
}
}  // namespace coulomb::fuzz
