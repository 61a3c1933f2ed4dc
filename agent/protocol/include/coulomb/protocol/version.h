#pragma once
#include <cstdint>

namespace coulomb {
// Bumped whenever a struct that crosses a layer boundary changes shape; every message
// carries it so a layer built against another protocol can refuse it.
constexpr std::uint16_t kProtocolVersion = 3;  // 3: the coach relays the referee box's commands numbered, the newest four at once
}  // namespace coulomb
