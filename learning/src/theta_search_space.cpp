#include "coulomb/learning/theta_search_space.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coulomb/learning/experiment.h"

namespace coulomb {

ThetaSearchSpace::ThetaSearchSpace(const Theta& start, const std::vector<std::string>& patterns) : start_(start) {
  // A pattern that names nothing is a typo: the learner would silently tune less than asked.
  for (const std::string& pattern : patterns) {
    bool names_something = false;
    for (std::size_t i = 0; i < start.size() && !names_something; ++i)
      names_something = start.info(i).learnable && selected(start.info(i).name, {pattern});
    if (!names_something)
      throw std::invalid_argument("the <tune> pattern '" + pattern + "' matches no learnable θ entry of the team");
  }
  for (std::size_t i = 0; i < start.size(); ++i) {
    const ParameterInfo& p = start.info(i);
    if (!p.learnable || !selected(p.name, patterns)) continue;
    // A charge that starts at 0 means "this object does not act on this vector": keep it so.
    if (p.family == ParamFamily::Charge && start.value(i) == 0.0) continue;
    indices_.push_back(i);
    const double range = p.bounds.upper - p.bounds.lower;
    scale_.push_back(std::max(0.5 * std::abs(start.value(i)), 0.02 * range));
  }
  if (indices_.empty()) throw std::invalid_argument("the experiment's <tune> patterns select no learnable θ entry");
}

Theta ThetaSearchSpace::to_theta(const std::vector<double>& z) const {
  Theta t = start_;
  for (std::size_t k = 0; k < indices_.size(); ++k) {
    const ParameterInfo& p = t.info(indices_[k]);
    t.set(indices_[k], std::clamp(start_.value(indices_[k]) + scale_[k] * z[k], p.bounds.lower, p.bounds.upper));
  }
  return t;
}

std::pair<std::vector<double>, std::vector<double>> ThetaSearchSpace::bounds() const {
  std::vector<double> lo, hi;
  for (std::size_t k = 0; k < indices_.size(); ++k) {
    const ParameterInfo& p = start_.info(indices_[k]);
    lo.push_back((p.bounds.lower - start_.value(indices_[k])) / scale_[k]);
    hi.push_back((p.bounds.upper - start_.value(indices_[k])) / scale_[k]);
  }
  return {lo, hi};
}

}  // namespace coulomb
