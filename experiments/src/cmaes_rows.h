#pragma once
// The rows of a CMA-ES run folder, one writer for each: checkpoint.csv
// (index,generation,fitness,z0;z1;...) and metrics.csv (index,generation,fitness,
// goal_difference,best_goal_difference). Live rows and rows rewritten on resume come from
// here, so a repaired record is byte for byte what an uninterrupted run writes. Every number
// at full precision (exact_number_text).
#include <string>

#include "coulomb/learning/cmaes_learner.h"

namespace coulomb {

std::string checkpoint_row(const EvaluationRecord& r);
std::string metrics_row(const EvaluationRecord& r, double best_fitness_so_far);

}  // namespace coulomb
