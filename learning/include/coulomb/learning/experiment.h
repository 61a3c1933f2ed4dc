#pragma once
// The experiment file (configs/experiments/*.xml): which learner tunes which part of θ,
// against which opponents, on which seeds, with which budget. Format in configs/README.md.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace coulomb {

constexpr int kExperimentFormatVersion = 1;

// The learners an experiment can name (a registry keyed by name): CMA-ES counts its budget
// in generations, the online learners of chapter 4 in training matches.
enum class BudgetUnit : std::uint8_t { Generations, Matches };
struct LearnerOption {
  std::string name;
  double default_value, lower, upper;
  bool integer{false};
};
struct LearnerKind {
  std::string name;
  BudgetUnit unit;
  std::vector<LearnerOption> options;  // <learner> attributes besides name and seed
  std::vector<std::string> methods;    // allowed values of method="...", first is the default
};
const std::vector<LearnerKind>& learner_kinds();

// CMA-ES's fitness from training starts (<starts>, branched_starts.h) instead of whole matches:
// what each start's horizon is scored by. Goals: the goal difference; Primary: the primary
// reinforcement (goals, possession, ball progress; primary_reinforcement.h), denser than goals.
enum class StartReward : std::uint8_t { Goals, Primary };
struct StartsConfig {
  int count{0};               // starts per origin match; 0: whole matches, no starts
  double horizon{15.0};       // s played from each start
  StartReward reward{StartReward::Primary};
  bool enabled() const { return count > 0; }
};

struct ExperimentConfig {
  std::string file, name;
  std::string learner;                 // a learner_kinds() name
  std::string method;                  // the learner's variant, if it has several
  std::map<std::string, double> options;  // every option of the learner, defaults filled in
  BudgetUnit budget_unit{BudgetUnit::Generations};
  std::string team;                    // the starting θ and its tree
  std::vector<std::string> opponents;  // fitness: mean goal difference against each, averaged
  std::string scene;
  std::vector<std::string> include;    // θ names to tune: exact names or prefixes ending in '*'
  std::uint64_t seed{1};               // the learner's own generator
  int matches{4};                      // per fitness evaluation and opponent (even: sides swapped)
  double minutes{1.0};
  std::uint64_t training_seed{1};      // CMA-ES: seeds training_seed .. + matches/2 - 1;
                                       // online learners: training match k plays seed training_seed + k
  std::map<std::string, int> budgets;  // name -> generations or matches; "short" is the default
  // CMA-ES: with starts, <matches> describes the origin matches the starts are drawn from
  // (per_evaluation of them, half with the team at home) and a fitness is minus the mean
  // advantage over the starting θ on their starts (start_fitness.h).
  StartsConfig starts;
  double option(const std::string& key) const { return options.at(key); }
};

// Paths in the file are resolved against its folder. Throws ConfigError (file:line).
ExperimentConfig load_experiment(const std::string& path);
// The same from text read elsewhere; `path` names it in errors and anchors its relative paths.
ExperimentConfig parse_experiment(const std::string& text, const std::string& path);

// True when θ entry `name` is selected by `patterns`.
bool selected(const std::string& name, const std::vector<std::string>& patterns);

}  // namespace coulomb
