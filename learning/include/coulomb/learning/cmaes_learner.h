#pragma once
// CMA-ES over θ (pagmo2): the standard black-box baseline of RoboCup parameter learning.
// Fitness = minus the mean goal difference against the experiment's opponents over fixed,
// side-swapped training seeds, so a parameter vector always gets the same fitness and a run
// can be resumed by replaying its recorded evaluations.
#include <functional>
#include <map>
#include <vector>

#include "coulomb/learning/experiment.h"
#include "coulomb/learning/theta_search_space.h"
#include "coulomb/params/theta.h"

namespace coulomb {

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
