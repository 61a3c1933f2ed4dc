#pragma once
// Agent Relative Polar Localization (thesis ch. 3, program 5.14): the nine fuzzy distance
// classes. Class bounds grow exponentially from the robot's tangent point (its radius) to the
// farthest point: b_k = tangent * q^k, q = (farthest / tangent)^(1/8), k = 1..8.
//   Close    = [0, b_1)      TooNear = [b_1, b_2)  ...  TooFar = [b_7, b_8)
//   Infinite = [b_8, inf)    and every object the agent does not know
// C2Real gives each class's log-centre tangent * q^(k + 1/2), so C2Fuzzy(C2Real(c)) == c.
#include <array>

#include "coulomb/protocol/arpl_world.h"

namespace coulomb {

class ArplScale {
 public:
  ArplScale(double tangent, double farthest);

  FuzzyDistance to_fuzzy(double distance) const;  // C2Fuzzy
  double to_real(FuzzyDistance c) const;          // C2Real
  double lower_bound(FuzzyDistance c) const;
  double upper_bound(FuzzyDistance c) const;  // +inf for Infinite
  double tangent() const { return tangent_; }
  double farthest() const { return farthest_; }
  double ratio() const { return ratio_; }

 private:
  double tangent_, farthest_, ratio_;
  std::array<double, kFuzzyClassCount> upper_{};  // upper bound of each class
};

// Writes one object of the ARPL world: where it is now and n steps ahead, each with its class.
void set_arpl_object(ArplObject& o, const ArplScale& scale, Polar now, Polar ahead, bool visible, ObjectSource source);

// The comparisons the decision tree tests: `ball <= Near`.
inline bool operator<(const ArplObject& o, FuzzyDistance c) { return o.fuzzy < c; }
inline bool operator<=(const ArplObject& o, FuzzyDistance c) { return o.fuzzy <= c; }
inline bool operator>(const ArplObject& o, FuzzyDistance c) { return o.fuzzy > c; }
inline bool operator>=(const ArplObject& o, FuzzyDistance c) { return o.fuzzy >= c; }
inline bool operator==(const ArplObject& o, FuzzyDistance c) { return o.fuzzy == c; }
inline bool operator!=(const ArplObject& o, FuzzyDistance c) { return o.fuzzy != c; }

}  // namespace coulomb
