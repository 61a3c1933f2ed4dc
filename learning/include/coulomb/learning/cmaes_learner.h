#pragma once
// CMA-ES over θ (pagmo2): the standard black-box baseline of RoboCup parameter learning.
// Fitness = minus the mean goal difference against the experiment's opponents over
// side-swapped training seeds: the same seeds in every generation, or (fresh_seeds) a new block
// per generation, so a search cannot fit itself to a few matches. A run is resumed by
// replaying its recorded evaluations. With `reevaluate` N the N best distinct candidates are
// played again on seeds of their own and the best of that is the team written: the best of many
// noisy fitness values is mostly luck (the winner's curse).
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

// fitness(θ, generation) -> minus the mean goal difference; called once per new parameter
// vector, with the generation it belongs to (0: the first population).
using FitnessFunction = std::function<double(const Theta&, int generation)>;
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
// Indices into `records` of the `n` best distinct parameter vectors (lowest fitness; a vector
// evaluated twice counts once, by its first record), best first; ties go to the earlier record.
std::vector<std::size_t> leading_candidates(const std::vector<EvaluationRecord>& records, int n);

CmaesResult run_cmaes(const ExperimentConfig& experiment, const Theta& start, int generations, const FitnessFunction& fitness,
                      const std::vector<EvaluationRecord>& replay, const EvaluationObserver& observer);

}  // namespace coulomb
