#pragma once
// `coulomb sweep EXPERIMENT.xml`: the experiment trained with K training seeds and, optionally,
// over a grid of learner options; every learned team evaluated against the experiment's
// opponents on the same held-out seeds; per setting, the mean over training seeds with a 95 %
// interval across them, the share of seeds whose team wins, and the learning curves of all
// seeds as a band. Resumable: finished trainings and evaluations are not redone.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace coulomb {

struct SweepOptions {
  std::string experiment;
  int training_seeds{8};
  std::vector<std::string> sets;  // "learner.OPTION=v1,v2,..."
  std::string budget{"short"};
  std::string out;                // the sweep folder; default results/sweep-<experiment name>
  int matches{40};                // held-out evaluation matches per opponent (even)
  double minutes{5.0};            // as evaluate's default, for the same reason
  std::uint64_t seed{100000};     // held-out evaluation seeds seed .. seed + matches/2 - 1
  int jobs{1};
  std::function<void(const std::string&)> on_folder;  // told the sweep folder (the registry)
};

// One grid axis from "learner.OPTION=v1,v2": throws std::invalid_argument naming the problem.
struct SweepAxis {
  std::string option;
  std::vector<double> values;
};
SweepAxis parse_sweep_axis(const std::string& text);

// Student's t quantile for a two-sided 95 % interval with `df` degrees of freedom.
double student_t_95(int df);

// Throws for any input the sweep would refuse, before it writes anything.
void check_sweep_inputs(const SweepOptions& options);
// The report; writes the sweep folder. `headline` gets its figures for the run registry.
std::string sweep(const SweepOptions& options, nlohmann::json* headline = nullptr);

}  // namespace coulomb
