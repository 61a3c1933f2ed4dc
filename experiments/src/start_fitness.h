#pragma once
// CMA-ES's fitness from training starts (<starts>, configs/README.md): origin matches of the
// starting team against each opponent, with the team at home and away, branched at in-play
// cycles (branched_starts.h). A candidate's score is its reward less the starting θ's on the
// very same branch and noise, start by start: the states of one generation may favour either
// side, and the difference is what the candidate changed, so scores of generations compare.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coulomb/env/scene_config.h"
#include "coulomb/learning/branched_starts.h"
#include "coulomb/learning/experiment.h"
#include "coulomb/params/team_file.h"

namespace coulomb {

class StartFitness {
 public:
  // The starts run in `jobs` worker processes, their results passing through `work_dir`.
  StartFitness(const ExperimentConfig& experiment, const TeamFile& start, const std::vector<TeamFile>& opponents,
               const SceneConfig& scene, int jobs, std::string work_dir);

  // The mean advantage of θ over the starting θ on the starts of the origins played on seeds
  // `first` .. `first + pairs - 1`. The starts (and the starting θ's rewards on them) are built
  // on first use and kept until another block of seeds is asked for.
  double advantage(const Theta& theta, std::uint64_t first, int pairs);

 private:
  struct Starts {
    std::vector<StartPool> pools;
    std::vector<double> start_values;  // the starting θ's reward, start by start
  };
  const Starts& starts_from(std::uint64_t first, int pairs);
  std::vector<double> play(const std::vector<StartPool>& pools, const Theta& theta) const;

  const ExperimentConfig& experiment_;
  const TeamFile& start_;
  const std::vector<TeamFile>& opponents_;
  const SceneConfig& scene_;
  int jobs_;
  std::string work_dir_;
  std::map<std::uint64_t, Starts> built_;  // by first seed: the newest block only
};

}  // namespace coulomb
