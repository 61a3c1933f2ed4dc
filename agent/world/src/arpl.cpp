#include "coulomb/world/arpl.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace coulomb {

ArplScale::ArplScale(double tangent, double farthest) : tangent_(tangent), farthest_(farthest) {
  if (!(tangent > 0.0) || !(farthest > tangent))
    throw std::invalid_argument("ARPL needs 0 < tangent < farthest");
  ratio_ = std::pow(farthest / tangent, 1.0 / 8.0);
  for (int k = 0; k < kFuzzyClassCount - 1; ++k) upper_[k] = tangent * std::pow(ratio_, k + 1);
  upper_[kFuzzyClassCount - 1] = std::numeric_limits<double>::infinity();
}

FuzzyDistance ArplScale::to_fuzzy(double distance) const {
  int k = 0;
  while (k < kFuzzyClassCount - 1 && !(distance < upper_[k])) ++k;
  return static_cast<FuzzyDistance>(k);
}

double ArplScale::to_real(FuzzyDistance c) const {
  return tangent_ * std::pow(ratio_, static_cast<int>(c) + 0.5);
}

double ArplScale::lower_bound(FuzzyDistance c) const {
  const int k = static_cast<int>(c);
  return k == 0 ? 0.0 : upper_[k - 1];
}

double ArplScale::upper_bound(FuzzyDistance c) const { return upper_[static_cast<int>(c)]; }

void set_arpl_object(ArplObject& o, const ArplScale& scale, Polar now, Polar ahead, bool visible, ObjectSource source) {
  o.distance = now.distance;
  o.angle = now.angle;
  o.fuzzy = scale.to_fuzzy(now.distance);
  o.visible = visible;
  o.source = source;
  o.ahead_distance = ahead.distance;
  o.ahead_angle = ahead.angle;
  o.ahead_fuzzy = scale.to_fuzzy(ahead.distance);
}

}  // namespace coulomb
