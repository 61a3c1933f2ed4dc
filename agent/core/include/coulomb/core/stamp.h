#pragma once
// The explicit game clock: every layer is handed the time; nothing reads a wall clock.
#include <cstdint>

namespace coulomb {

struct Stamp {
  std::int64_t micros{0};

  static constexpr Stamp from_seconds(double s) { return Stamp{static_cast<std::int64_t>(s * 1e6)}; }
  constexpr double seconds() const { return static_cast<double>(micros) * 1e-6; }
  constexpr Stamp operator+(Stamp d) const { return Stamp{micros + d.micros}; }
  constexpr Stamp operator-(Stamp d) const { return Stamp{micros - d.micros}; }
  constexpr bool operator==(Stamp o) const { return micros == o.micros; }
  constexpr bool operator!=(Stamp o) const { return micros != o.micros; }
  constexpr bool operator<(Stamp o) const { return micros < o.micros; }
  constexpr bool operator<=(Stamp o) const { return micros <= o.micros; }
  constexpr bool operator>(Stamp o) const { return micros > o.micros; }
  constexpr bool operator>=(Stamp o) const { return micros >= o.micros; }
};

}  // namespace coulomb
