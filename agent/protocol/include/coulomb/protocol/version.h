#pragma once
#include <cstdint>

namespace coulomb {
// Bumped whenever a struct that crosses a layer boundary changes shape; every message
// carries it so a layer built against another protocol can refuse it.
constexpr std::uint16_t kProtocolVersion = 2;  // 2: a player's World report carries the field lines and its own-eyes owner
}  // namespace coulomb
