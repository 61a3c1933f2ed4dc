#pragma once
// SplitMix64's finalizer: turns a seed and the numbers that name a stream (a robot, a match, a
// decision) into well-spread seeds for the generators that stream owns.
#include <cstdint>

namespace coulomb {

constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace coulomb
