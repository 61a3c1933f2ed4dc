#pragma once
// CMA-ES over θ (pagmo2): the standard black-box baseline of RoboCup parameter learning.
// Fitness = minus the mean goal difference against the experiment's opponents over fixed,
// side-swapped training seeds, so a parameter vector always gets the same fitness and a run
// can be resumed by replaying its recorded evaluations.
#include <functional>
#include <map>
#include <vector>

#include "coulomb/learning/experiment.h"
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

 private:
  Theta start_;
  std::vector<std::size_t> indices_;
  std::vector<double> scale_;
};

struct EvaluationRecord {
  int index{0};
  int generation{0};
  std::vector<double> z;
  double fitness{0.0};
};

// fitness(θ) -> minus the mean goal difference; called once per new parameter vector.
using FitnessFunction = std::function<double(const Theta&)>;
// Called after every evaluation (new or replayed), in order.
using EvaluationObserver = std::function<void(const EvaluationRecord&, bool replayed)>;

struct CmaesResult {
  Theta best{{}, {}};
  double best_fitness{0.0};
  int evaluations{0};
};

// Evaluates the first population (generation 0), then runs `generations` generations of
// CMA-ES: (generations + 1) * population evaluations. `replay` holds evaluations of an interrupted run with the
// same experiment: they are returned from the record instead of re-played, bit for bit.
// Throws std::runtime_error naming the evaluation when a fitness is NaN or infinite.
CmaesResult run_cmaes(const ExperimentConfig& experiment, const Theta& start, int generations, const FitnessFunction& fitness,
                      const std::vector<EvaluationRecord>& replay, const EvaluationObserver& observer);

}  // namespace coulomb
