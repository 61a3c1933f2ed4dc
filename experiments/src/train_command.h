#pragma once
// `coulomb train EXPERIMENT.xml [--jobs N] [--resume DIR] [--budget NAME]`.
#include <cstdint>
#include <string>

#include <functional>
#include <nlohmann/json.hpp>

#include "coulomb/learning/experiment.h"

namespace coulomb {

// CMA-ES's re-evaluation of its leading candidates plays kValidationFactor times an
// evaluation's seeds, from training_seed + kValidationSeedOffset: clear of the training seeds
// (a run of 40 generations of fresh seeds uses a few hundred) and of evaluate's (100000 on).
constexpr std::uint64_t kValidationSeedOffset = 500000;
constexpr int kValidationFactor = 4;
// Its `confirm` whole matches of the leaders start at training_seed + kConfirmationSeedOffset.
constexpr std::uint64_t kConfirmationSeedOffset = 600000;

struct TrainOptions {
  std::string experiment;
  std::string resume;  // a results folder of an interrupted run
  std::string budget{"short"};
  std::string results{"results"};
  int jobs{1};
  int stop_after{-1};  // stop after this many new evaluations (resumable); -1: run the budget
  // Told a new run's folder as soon as it exists (the run registry records it).
  std::function<void(const std::string&)> on_folder;
};

// Returns the results folder's summary; writes results/<name>-<stamp>/.
// Throws for any input train would refuse (the experiment, its budget, teams and scene),
// before it writes anything.
// The experiment, checked.
ExperimentConfig check_training_inputs(const TrainOptions& options);
// `count` match seeds from `first` (none when count is 0).
struct SeedBlock {
  std::uint64_t first{0}, count{0};
  std::uint64_t last() const { return count > 0 ? first + count - 1 : first; }
};
// The match seeds one training plays: its training matches from <matches seed>, and CMA-ES's
// re-evaluation and confirmation matches kValidationSeedOffset and kConfirmationSeedOffset
// above it. One place for the summary, the run registry's line and a sweep's stride.
struct TrainingSeeds {
  SeedBlock training, reevaluation, confirmation;
};
TrainingSeeds training_seed_blocks(const ExperimentConfig& experiment, int budget);
// The longest of those blocks: a sweep moves each training's seed by this much, so no two of
// its trainings share a match.
std::uint64_t training_seed_span(const ExperimentConfig& experiment, int budget);
// `headline` (if given) gets the run's folder and figures for the run registry.
std::string train(const TrainOptions& options, nlohmann::json* headline = nullptr);

}  // namespace coulomb
