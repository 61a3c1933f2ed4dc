#pragma once
// The experiment file (configs/experiments/*.xml): which learner tunes which part of θ,
// against which opponents, on which seeds, with which budget. Format in configs/README.md.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace coulomb {

constexpr int kExperimentFormatVersion = 1;

struct ExperimentConfig {
  std::string file, name;
  std::string learner;                 // "cmaes"
  std::string team;                    // the starting θ and its tree
  std::vector<std::string> opponents;  // fitness: mean goal difference against each, averaged
  std::string scene;
  std::vector<std::string> include;    // θ names to tune: exact names or prefixes ending in '*'
  int population{8};
  double sigma{0.5};                   // initial step, in units of each parameter's scale
  std::uint64_t seed{1};               // the learner's own generator
  int matches{4};                      // per fitness evaluation and opponent (even: sides swapped)
  double minutes{1.0};
  std::uint64_t training_seed{1};      // match seeds training_seed .. + matches/2 - 1
  std::map<std::string, int> budgets;  // name -> generations; "short" is the default
};

// Paths in the file are resolved against its folder. Throws ConfigError (file:line).
ExperimentConfig load_experiment(const std::string& path);

// True when θ entry `name` is selected by `patterns`.
bool selected(const std::string& name, const std::vector<std::string>& patterns);

}  // namespace coulomb
