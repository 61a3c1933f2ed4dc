#include "cmaes_rows.h"

#include "coulomb/core/number_text.h"

namespace coulomb {

std::string checkpoint_row(const EvaluationRecord& r) {
  std::string row = std::to_string(r.index) + "," + std::to_string(r.generation) + "," + exact_number_text(r.fitness) + ",";
  for (std::size_t k = 0; k < r.z.size(); ++k) row += (k ? ";" : "") + exact_number_text(r.z[k]);
  return row + "\n";
}

std::string metrics_row(const EvaluationRecord& r, double best_fitness_so_far) {
  return std::to_string(r.index) + "," + std::to_string(r.generation) + "," + exact_number_text(r.fitness) + "," +
         exact_number_text(-r.fitness) + "," + exact_number_text(-best_fitness_so_far) + "\n";
}

}  // namespace coulomb
