#include "coulomb/learning/online_learner.h"

#include <functional>
#include <map>
#include <stdexcept>

#include "coulomb/learning/actor_critic_learner.h"
#include "coulomb/learning/error_correction_learner.h"
#include "coulomb/learning/psi_mdp_learner.h"
#include "coulomb/learning/soccer_mdp_learner.h"

namespace coulomb {

void set_team_theta(Match& match, int team, const Theta& theta) {
  for (int r = team * kPlayersPerTeam; r < (team + 1) * kPlayersPerTeam; ++r) match.agent(r).theta().set_values(theta.values());
}

std::unique_ptr<OnlineLearner> make_online_learner(const ExperimentConfig& experiment, const TeamFile& start) {
  using Factory = std::function<std::unique_ptr<OnlineLearner>(const ExperimentConfig&, const TeamFile&)>;
  static const std::map<std::string, Factory> registry = {
      {"error-correction", make_error_correction_learner},
      {"actor-critic", make_actor_critic_learner},
      {"soccer-mdp", make_soccer_mdp_learner},
      {"psi-mdp", make_psi_mdp_learner},
  };
  const auto it = registry.find(experiment.learner);
  if (it == registry.end()) throw std::invalid_argument("'" + experiment.learner + "' is not an online learner");
  return it->second(experiment, start);
}

}  // namespace coulomb
