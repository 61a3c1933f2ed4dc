#include "coulomb/learning/cmaes_learner.h"

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace coulomb {

namespace {

// pagmo's problem: each call plays matches, or takes the answer from the record of an
// interrupted run.
struct MatchProblem {
  const ThetaSearchSpace* space{nullptr};
  const FitnessFunction* evaluate{nullptr};
  const std::vector<EvaluationRecord>* replay{nullptr};
  const EvaluationObserver* observer{nullptr};
  int population{1};
  std::shared_ptr<int> count = std::make_shared<int>(0);
  std::shared_ptr<double> best = std::make_shared<double>(std::numeric_limits<double>::infinity());
  std::shared_ptr<std::vector<double>> best_z = std::make_shared<std::vector<double>>();

  pagmo::vector_double fitness(const pagmo::vector_double& z) const {
    const int index = (*count)++;
    EvaluationRecord r{index, index / population, z, 0.0};
    bool replayed = false;
    if (index < static_cast<int>(replay->size())) {
      const EvaluationRecord& old = (*replay)[static_cast<std::size_t>(index)];
      if (old.z != z) throw std::runtime_error("resume: evaluation " + std::to_string(index) + " differs from the record");
      r.fitness = old.fitness;
      replayed = true;
    } else {
      r.fitness = (*evaluate)(space->to_theta(z), r.generation);
    }
    if (!std::isfinite(r.fitness))
      throw std::runtime_error("fitness of evaluation " + std::to_string(index) + " is not finite; run stopped");
    if (r.fitness < *best) {
      *best = r.fitness;
      *best_z = z;
    }
    if (*observer) (*observer)(r, replayed);
    return {r.fitness};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return space->bounds(); }
};

}  // namespace

std::vector<std::size_t> leading_candidates(const std::vector<EvaluationRecord>& records, int n) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < records.size(); ++i) {
    bool repeat = false;
    for (std::size_t j : order) repeat = repeat || records[j].z == records[i].z;
    if (!repeat) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return records[a].fitness < records[b].fitness; });
  if (n >= 0 && order.size() > static_cast<std::size_t>(n)) order.resize(static_cast<std::size_t>(n));
  return order;
}

CmaesResult run_cmaes(const ExperimentConfig& e, const Theta& start, int generations, const FitnessFunction& fitness,
                      const std::vector<EvaluationRecord>& replay, const EvaluationObserver& observer) {
  const ThetaSearchSpace space(start, e.include);
  MatchProblem udp;
  udp.space = &space;
  udp.evaluate = &fitness;
  udp.replay = &replay;
  udp.observer = &observer;
  const int population = static_cast<int>(e.option("population"));
  const double sigma = e.option("sigma");  // initial step, in units of each parameter's scale
  udp.population = population;
  auto count = udp.count;
  auto best = udp.best;
  auto best_z = udp.best_z;
  pagmo::problem problem(udp);
  // The first population: the starting θ itself, and the rest drawn around it.
  pagmo::population pop(problem, 0u, static_cast<unsigned>(e.seed));
  std::mt19937_64 rng(e.seed);
  std::normal_distribution<double> gauss(0.0, sigma);
  const auto [lo, hi] = space.bounds();
  for (int i = 0; i < population; ++i) {
    std::vector<double> z(space.size(), 0.0);
    if (i > 0)
      for (std::size_t k = 0; k < z.size(); ++k) z[k] = std::clamp(gauss(rng), lo[k], hi[k]);
    pop.push_back(z);
  }
  // memory=true: each evolve() call continues the adaptation; one generation per call.
  // ftol = xtol = 0: noisy match fitness is often flat; the budget, not a tolerance, ends the run.
  pagmo::cmaes algorithm(1u, -1, -1, -1, -1, sigma, 0.0, 0.0, true, true, static_cast<unsigned>(e.seed));
  for (int g = 0; g < generations; ++g) pop = algorithm.evolve(pop);
  CmaesResult r;
  r.best = space.to_theta(*best_z);
  r.best_fitness = *best;
  r.evaluations = *count;
  return r;
}

}  // namespace coulomb
