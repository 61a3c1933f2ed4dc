#pragma once
// The online learners of thesis chapter 4 learn inside matches: the training loop steps a
// match, and after every cycle the learner reads its team's agents and the ground truth and
// adjusts their θ (or, for the soccer MDP, their Local decisions). A registry keyed by name.
#include <memory>
#include <string>
#include <vector>

#include "coulomb/env/match.h"
#include "coulomb/learning/experiment.h"
#include "coulomb/params/team_file.h"

namespace coulomb {

// Rows of metrics.csv, the columns of metric_names(): one per update (the soccer MDP, which
// updates every decision, writes one per 20 decision periods and one per match).
using MetricRows = std::vector<std::vector<double>>;

class OnlineLearner {
 public:
  virtual ~OnlineLearner() = default;
  virtual std::vector<std::string> metric_names() const = 0;
  // The column of metric_names() that shows learning: shown while it runs, plotted at the end.
  virtual std::size_t signal_metric() const = 0;
  // Before the first cycle of a training match in which the learner plays `team` (0 Magenta).
  virtual void begin_match(Match& match, int team) = 0;
  // After each cycle; appends a row per update it made.
  virtual void after_cycle(Match& match, MetricRows& rows) = 0;
  virtual void end_match(Match& match, MetricRows& rows) = 0;

  // The θ learned so far (for the actor-critic: the mean, without exploration noise).
  virtual Theta theta() const = 0;
  // The whole learner state as exact text (θ, networks, traces, generator): a checkpoint.
  // Throws ConfigError (naming `source`) for text that does not fit this learner.
  virtual std::string save() const = 0;
  virtual void load(const std::string& text, const std::string& source) = 0;
  // Writes the learner's other products into `dir`; returns the tree file the exported team
  // should use ("" for the starting tree).
  virtual std::string export_files(const std::string& dir) const {
    (void)dir;
    return "";
  }
};

// Puts θ on every robot of `team` (robots team*5 .. team*5+4).
void set_team_theta(Match& match, int team, const Theta& theta);

// Throws std::invalid_argument for a learner that is not online (cmaes).
std::unique_ptr<OnlineLearner> make_online_learner(const ExperimentConfig& experiment, const TeamFile& start);

// Thrown when an update produces NaN or Inf; the message names the update.
class LearningDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace coulomb
