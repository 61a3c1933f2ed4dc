#include "start_fitness.h"

#include <stdexcept>
#include <utility>

#include "run_records.h"
#include "worker_processes.h"

#include "coulomb/core/number_text.h"
#include "coulomb/core/splitmix.h"

namespace coulomb {

StartFitness::StartFitness(const ExperimentConfig& experiment, const TeamFile& start, const std::vector<TeamFile>& opponents,
                           const SceneConfig& scene, int jobs, std::string work_dir)
    : experiment_(experiment), start_(start), opponents_(opponents), scene_(scene), jobs_(jobs), work_dir_(std::move(work_dir)) {}

std::vector<double> StartFitness::play(const std::vector<StartPool>& pools, const Theta& theta) const {
  const int per_pool = experiment_.starts.count;
  const std::vector<std::string> texts =
      run_in_worker_processes(static_cast<int>(pools.size()) * per_pool, jobs_, work_dir_, [&](int task) {
        return exact_number_text(pools[static_cast<std::size_t>(task / per_pool)].play(task % per_pool, theta, experiment_.starts.reward));
      });
  std::vector<double> values;
  for (const std::string& v : texts) values.push_back(parse_exact(v, work_dir_, 1));
  return values;
}

const StartFitness::Starts& StartFitness::starts_from(std::uint64_t first, int pairs) {
  const auto found = built_.find(first);
  if (found != built_.end()) return found->second;
  built_.clear();  // a generation's starts are not needed once the next one's are
  Starts built;
  for (std::size_t j = 0; j < opponents_.size(); ++j)
    for (int k = 0; k < pairs; ++k)
      for (int side = 0; side < 2; ++side) {
        MatchConfig origin;
        origin.scene = scene_;
        origin.home = side == 0 ? start_ : opponents_[j];
        origin.away = side == 0 ? opponents_[j] : start_;
        origin.seed = first + static_cast<std::uint64_t>(k);
        origin.minutes = experiment_.minutes;
        // One step per number, so no two (seed, opponent, side) share a draw.
        std::uint64_t draw = splitmix64(experiment_.seed ^ 0x5747ULL);
        draw = splitmix64(draw ^ origin.seed);
        draw = splitmix64(draw ^ (2 * static_cast<std::uint64_t>(j) + static_cast<std::uint64_t>(side)));
        try {
          built.pools.emplace_back(origin, side, experiment_.starts.count, experiment_.starts.horizon, draw);
        } catch (const std::runtime_error& e) {
          throw std::runtime_error(experiment_.file + ": <starts count=\"" + std::to_string(experiment_.starts.count) +
                                   "\">: " + e.what());
        }
      }
  built.start_values = play(built.pools, start_.theta);
  return built_.emplace(first, std::move(built)).first->second;
}

double StartFitness::advantage(const Theta& theta, std::uint64_t first, int pairs) {
  const Starts& from = starts_from(first, pairs);
  const std::vector<double> values = play(from.pools, theta);
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) sum += values[i] - from.start_values[i];
  return sum / static_cast<double>(values.size());
}

}  // namespace coulomb
