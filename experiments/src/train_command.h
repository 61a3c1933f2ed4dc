#pragma once
// `coulomb train EXPERIMENT.xml [--jobs N] [--resume DIR] [--budget NAME]`.
#include <string>

namespace coulomb {

struct TrainOptions {
  std::string experiment;
  std::string resume;  // a results folder of an interrupted run
  std::string budget{"short"};
  std::string results{"results"};
  int jobs{1};
  int stop_after{-1};  // stop after this many new evaluations (resumable); -1: run the budget
};

// Returns the results folder's summary; writes results/<name>-<stamp>/.
std::string train(const TrainOptions& options);

}  // namespace coulomb
