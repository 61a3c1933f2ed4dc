#pragma once
// The coordinates learners move in: a selection of θ, each entry scaled to its size.
#include <string>
#include <utility>
#include <vector>

#include "coulomb/params/theta.h"

namespace coulomb {

// The tuned coordinates: θ_i = θ0_i + scale_i * z_i, with scale_i half the starting value's
// size (at least 2 % of the bounds), so sigma means "about this fraction of each parameter".
// Selected charges that start at 0 are left out: the object does not act on that vector.
class ThetaSearchSpace {
 public:
  ThetaSearchSpace(const Theta& start, const std::vector<std::string>& patterns);
  std::size_t size() const { return indices_.size(); }
  Theta to_theta(const std::vector<double>& z) const;  // clamps into the bounds
  std::pair<std::vector<double>, std::vector<double>> bounds() const;
  const std::vector<std::size_t>& indices() const { return indices_; }
  const std::vector<double>& scale() const { return scale_; }  // d θ_indices[k] / d z_k
  const Theta& start() const { return start_; }

 private:
  Theta start_;
  std::vector<std::size_t> indices_;
  std::vector<double> scale_;
};

}  // namespace coulomb
