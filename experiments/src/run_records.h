#pragma once
// The records of a run folder: CMA-ES's checkpoint.csv (index,generation,fitness,z0;z1;...)
// and metrics.csv (index,generation,fitness,mean_goal_difference,best_goal_difference; from
// starts mean_start_advantage,best_start_advantage), written
// and read here only. Live rows and rows rewritten on resume come from one writer, so a
// repaired record is byte for byte what an uninterrupted run writes; every number at full
// precision (exact_number_text) and read back strictly.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "coulomb/learning/cmaes_learner.h"

namespace coulomb {

constexpr const char* kCheckpointHeader = "index,generation,fitness,z\n";

std::string checkpoint_row(const EvaluationRecord& r);
std::string metrics_row(const EvaluationRecord& r, double best_fitness_so_far);

// checkpoint.csv's text (`path` names it in errors). A run killed mid-write leaves at most a
// torn last line (no newline): it is dropped, `torn` says so, and that evaluation is played
// again. Throws ConfigError(path, line) for anything else that is not a checkpoint.
std::vector<EvaluationRecord> parse_checkpoint(const std::string& text, const std::string& path, bool& torn);
std::vector<EvaluationRecord> read_checkpoint(const std::string& path, bool& torn);

// CMA-ES's reevaluation.csv and confirmation.csv (evaluation,fitness): its leading candidates
// played again, and in whole matches beside the starting θ (the row "start", kStartingTheta).
constexpr const char* kReevaluationHeader = "evaluation,fitness\n";
constexpr int kStartingTheta = -1;
std::string reevaluation_row(int evaluation, double fitness);
// Evaluation index -> fitness of the rows a stopped run finished; a torn last line (no newline)
// is not one. Throws ConfigError(path, line) for a row that is not a re-evaluation record.
std::map<int, double> read_reevaluations(const std::string& path);
// One such file of a run: opened (created with its header, a torn last row cut), it gives an
// evaluation's recorded fitness, or plays it and appends the row before giving it.
class ReplayRecord {
 public:
  explicit ReplayRecord(std::string path);
  double fitness(int evaluation, const std::function<double()>& play);

 private:
  std::string path_;
  std::map<int, double> done_;
};

// A field of a hostile file as an error can show it: control bytes escaped, at most 40 chars.
std::string printable(const std::string& text);
// A finite decimal number, the whole field; throws ConfigError(path, line) otherwise.
double parse_exact(const std::string& text, const std::string& path, int line);
// A count (a row index, a generation, matches played): digits only.
int parse_count(const std::string& text, const std::string& path, int line);

}  // namespace coulomb
