#include "train_command.h"

#include "mpi_matches.h"

#include "run_records.h"
#include "run_lock.h"
#include "run_program.h"
#include "start_fitness.h"

#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <cerrno>
#include <cmath>
#include <iterator>
#include <limits>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/core/number_text.h"
#include "coulomb/env/parallel_matches.h"
#include "coulomb/learning/cmaes_learner.h"
#include "coulomb/learning/theta_search_space.h"
#include "coulomb/learning/online_learner.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;

struct StopRequested {};

std::string stamp() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}






std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Writes dir/learning-curve.gp and, with gnuplot run in `dir` (no shell; every path in the
// script is relative, so no folder name reaches gnuplot), dir/learning-curve.svg. Returns what
// to list in the summary: gnuplot is a plotting tool, not a dependency of the result.
std::string plot_learning_curve(const std::string& dir, int height, const std::string& commands) {
  write_file_atomically(dir + "/learning-curve.gp", "set terminal svg size 800," + std::to_string(height) +
                                                        " noenhanced\nset output 'learning-curve.svg'\n"
                                                        "set datafile separator ','\n" + commands + "\n");
  return run_program({"gnuplot", "learning-curve.gp"}, dir) == 0 ? ", learning-curve.svg" : "; gnuplot missing: no plot";
}

std::string new_results_dir(const TrainOptions& o, const ExperimentConfig& e) {
  std::string dir = o.results + "/" + e.name + "-" + stamp();
  for (int n = 2; fs::exists(dir); ++n) dir = o.results + "/" + e.name + "-" + stamp() + "-" + std::to_string(n);
  fs::create_directories(dir);
  fs::copy_file(o.experiment, dir + "/experiment.xml");
  return dir;
}

// The folder `--resume` names, once it is one: a run folder this program wrote.
const std::string& resumable_folder(const std::string& dir) {
  if (!fs::is_directory(dir) || !fs::is_regular_file(dir + "/experiment.xml"))
    throw std::invalid_argument(dir + ": not a run folder to resume (no experiment.xml in it)");
  return dir;
}

void check_resumable(const TrainOptions& o, const std::string& dir) {
  // The record is only valid for the very experiment that produced it.
  if (read_text(o.experiment) != read_text(dir + "/experiment.xml"))
    throw std::invalid_argument(o.experiment + " differs from " + dir +
                                "/experiment.xml: resume the run with the experiment it was started with");
}

std::string train_online(const TrainOptions& o, const ExperimentConfig& e, int budget, const TeamFile& start,
                         const std::vector<TeamFile>& opponents, const SceneConfig& scene, nlohmann::json* headline);
std::string train_cmaes(const TrainOptions& o, const ExperimentConfig& e, int budget, const TeamFile& start,
                        const std::vector<TeamFile>& opponents, const SceneConfig& scene, nlohmann::json* headline);

}  // namespace

TrainingSeeds training_seed_blocks(const ExperimentConfig& e, int budget) {
  TrainingSeeds s;
  s.training.first = e.training_seed;
  if (e.budget_unit == BudgetUnit::Matches) {
    s.training.count = static_cast<std::uint64_t>(budget);
    return s;
  }
  const std::uint64_t pairs = static_cast<std::uint64_t>(e.matches / 2);
  // A block of seeds for the first population and, with fresh_seeds, one for each generation.
  const std::uint64_t blocks = e.option("fresh_seeds") != 0.0 ? static_cast<std::uint64_t>(budget) + 1 : 1;
  s.training.count = blocks * pairs;
  s.reevaluation = {e.training_seed + kValidationSeedOffset, e.option("reevaluate") > 0.0 ? kValidationFactor * pairs : 0};
  s.confirmation = {e.training_seed + kConfirmationSeedOffset, static_cast<std::uint64_t>(e.option("confirm"))};
  return s;
}

std::uint64_t training_seed_span(const ExperimentConfig& e, int budget) {
  const TrainingSeeds s = training_seed_blocks(e, budget);
  return std::max({s.training.count, s.reevaluation.count, s.confirmation.count});
}

namespace {

// A mean of exactly zero negated prints as "-0": the console says 0.
double unsigned_zero(double v) { return v + 0.0; }


// Training starts that cannot run here, refused before anything is written.
void check_starts(const TrainOptions& o, const ExperimentConfig& e, const SceneConfig& scene) {
  if (!e.starts.enabled()) return;
  // A start pool lives in the memory of the process that built it (forked workers share it);
  // handing starts to other ranks would mean sending whole match states.
  if (running_on_mpi_ranks())
    throw std::invalid_argument(o.experiment + ": training from <starts> runs on one machine (--jobs), not over MPI ranks");
  // Each half must hold the starts even if the whole match were in play.
  const double cycles = (30.0 * e.minutes - e.starts.horizon) / scene.control_period();
  if (2.0 * cycles < e.starts.count)
    throw std::invalid_argument(o.experiment + ": <starts count=\"" + std::to_string(e.starts.count) + "\"> is more than the " +
                                std::to_string(static_cast<long>(std::max(0.0, 2.0 * cycles))) +
                                " cycles of a " + exact_number_text(e.minutes) + "-minute match that leave a whole horizon");
}

}  // namespace

ExperimentConfig check_training_inputs(const TrainOptions& o) {
  ExperimentConfig e = load_experiment(o.experiment);
  if (e.budgets.find(o.budget) == e.budgets.end()) throw std::invalid_argument("experiment has no budget named '" + o.budget + "'");
  (void)load_team_file(e.team);
  for (const std::string& path : e.opponents) (void)load_team_file(path);
  check_starts(o, e, load_scene_config(e.scene));
  return e;
}

std::string train(const TrainOptions& o, nlohmann::json* headline) {
  const ExperimentConfig e = load_experiment(o.experiment);
  const auto budget = e.budgets.find(o.budget);
  if (budget == e.budgets.end()) throw std::invalid_argument("experiment has no budget named '" + o.budget + "'");
  const TeamFile start = load_team_file(e.team);
  std::vector<TeamFile> opponents;
  for (const std::string& path : e.opponents) opponents.push_back(load_team_file(path));
  const SceneConfig scene = load_scene_config(e.scene);
  if (e.budget_unit == BudgetUnit::Matches) return train_online(o, e, budget->second, start, opponents, scene, headline);
  check_starts(o, e, scene);
  return train_cmaes(o, e, budget->second, start, opponents, scene, headline);
}

namespace {

std::string train_cmaes(const TrainOptions& o, const ExperimentConfig& e, int budget_generations, const TeamFile& start,
                        const std::vector<TeamFile>& opponents, const SceneConfig& scene, nlohmann::json* headline) {

  std::string dir = o.resume;
  std::vector<EvaluationRecord> replay;
  // What a fitness is minus: the mean goal difference of whole matches, or the mean advantage
  // over the starting θ on starts.
  const std::string measure = e.starts.enabled() ? "start advantage" : "goal difference";
  const std::string measure_key = e.starts.enabled() ? "start_advantage" : "goal_difference";
  const std::string metrics_header = e.starts.enabled() ? "evaluation,generation,fitness,mean_start_advantage,best_start_advantage\n"
                                                        : "evaluation,generation,fitness,mean_goal_difference,best_goal_difference\n";
  std::optional<RunFolderLock> lock;
  if (o.resume.empty()) {
    dir = new_results_dir(o, e);
    lock.emplace(dir);
    write_file_atomically(dir + "/checkpoint.csv", kCheckpointHeader);
    write_file_atomically(dir + "/metrics.csv", metrics_header);
    if (o.on_folder) o.on_folder(dir);  // once it can be resumed
  } else {
    lock.emplace(resumable_folder(dir));
    check_resumable(o, dir);
    bool torn = false;
    replay = read_checkpoint(dir + "/checkpoint.csv", torn);
    if (torn) {
      // Rewrite the record without its torn tail, whole or not at all; metrics follow it.
      std::string checkpoint = kCheckpointHeader, metrics = metrics_header;
      double best_so_far = std::numeric_limits<double>::infinity();
      for (const EvaluationRecord& r : replay) {
        checkpoint += checkpoint_row(r);
        best_so_far = std::min(best_so_far, r.fitness);
        metrics += metrics_row(r, best_so_far);
      }
      write_file_atomically(dir + "/checkpoint.csv", checkpoint);
      write_file_atomically(dir + "/metrics.csv", metrics);
    }
  }

  const int generations = budget_generations;
  const int population = static_cast<int>(e.option("population"));
  const int total = (generations + 1) * population;  // the first population, then each generation
  int fresh = 0;
  double best = std::numeric_limits<double>::infinity();
  const auto started = std::chrono::steady_clock::now();
  const bool terminal = isatty(STDERR_FILENO) != 0;

  // Minus the mean goal difference over every opponent and `pairs` side-swapped seeds from `first`.
  const auto play_fitness = [&](const Theta& theta, std::uint64_t first, int pairs) {
    if (o.stop_after >= 0 && fresh >= o.stop_after) throw StopRequested{};
    TeamFile candidate = start;
    candidate.theta = theta;
    std::vector<MatchSpec> specs;
    for (const TeamFile& opponent : opponents)
      for (int k = 0; k < pairs; ++k) {
        const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
        specs.push_back({"", "", seed, &candidate, &opponent});
        specs.push_back({"", "", seed, &opponent, &candidate});
      }
    const std::vector<MatchOutcome> outcomes = play_matches_anywhere(specs, scene, e.minutes, o.jobs);
    double gd = 0.0;
    for (std::size_t i = 0; i < outcomes.size(); ++i)
      gd += i % 2 == 0 ? outcomes[i].home_goals - outcomes[i].away_goals : outcomes[i].away_goals - outcomes[i].home_goals;
    ++fresh;
    return -gd / static_cast<double>(outcomes.size());
  };
  StartFitness from_starts(e, start, opponents, scene, o.jobs, dir + "/.starts");
  // Minus the mean advantage over the starting θ on the starts of those seeds' origins.
  const auto play_starts = [&](const Theta& theta, std::uint64_t first, int pairs) {
    if (o.stop_after >= 0 && fresh >= o.stop_after) throw StopRequested{};
    const double advantage = from_starts.advantage(theta, first, pairs);
    ++fresh;
    return -advantage;
  };
  const auto evaluate = [&](const Theta& theta, std::uint64_t first, int pairs) {
    return e.starts.enabled() ? play_starts(theta, first, pairs) : play_fitness(theta, first, pairs);
  };
  const int pairs = e.matches / 2;
  const bool fresh_seeds = e.option("fresh_seeds") != 0.0;
  const FitnessFunction fitness = [&](const Theta& theta, int generation) {
    const std::uint64_t block = fresh_seeds ? static_cast<std::uint64_t>(generation) * static_cast<std::uint64_t>(pairs) : 0;
    return evaluate(theta, e.training_seed + block, pairs);
  };
  std::vector<EvaluationRecord> records;  // every evaluation, replayed or new, in order
  const EvaluationObserver observer = [&](const EvaluationRecord& r, bool replayed) {
    records.push_back(r);
    best = std::min(best, r.fitness);
    if (replayed) return;  // already in the record
    std::ofstream(dir + "/checkpoint.csv", std::ios::app) << checkpoint_row(r) << std::flush;
    std::ofstream(dir + "/metrics.csv", std::ios::app) << metrics_row(r, best) << std::flush;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const double eta = fresh > 0 ? elapsed / fresh * (total - r.index - 1) : 0.0;
    char line[200];
    std::snprintf(line, sizeof line, "%s generation %d  evaluation %d/%d  %s %+.3f  best %+.3f  ETA %.0f s",
                  terminal ? "\r" : "", r.generation + 1, r.index + 1, total, measure.c_str(), -r.fitness, -best, eta);
    std::fprintf(stderr, "%s%s", line, terminal ? "\033[K" : "\n");
  };

  CmaesResult result;
  bool stopped = false;
  const int reevaluate = static_cast<int>(e.option("reevaluate"));
  const TrainingSeeds seeds = training_seed_blocks(e, generations);
  const std::uint64_t validation_seed = seeds.reevaluation.first;
  const int validation_pairs = kValidationFactor * pairs;
  nlohmann::json reevaluated = nlohmann::json::array();
  std::optional<int> picked;  // the record whose θ is written, when candidates were played again
  double picked_again = 0.0;  // its fitness on the re-evaluation seeds
  bool kept_start = false;    // no leader beat the starting θ when played again
  std::vector<std::size_t> leaders;  // the records played again, then in whole matches (`confirm`)
  const int confirm_pairs = static_cast<int>(e.option("confirm"));
  const std::uint64_t confirm_seed = seeds.confirmation.first;
  nlohmann::json confirmed = nlohmann::json::array();
  std::optional<int> written;  // after confirmation: the record written; none: the starting θ
  double written_goal_difference = 0.0;
  double start_goal_difference = 0.0;  // the starting θ's in the confirmation matches
  try {
    result = run_cmaes(e, start.theta, generations, fitness, replay, observer);
    const ThetaSearchSpace space(start.theta, e.include);
    if (reevaluate > 0) {
      // The leaders again, on seeds of their own; a resumed run takes the ones already played.
      ReplayRecord again(dir + "/reevaluation.csv");
      double best_again = std::numeric_limits<double>::infinity();
      for (const std::size_t i : leading_candidates(records, reevaluate)) {
        const EvaluationRecord& r = records[i];
        const double f = again.fitness(r.index, [&] { return evaluate(space.to_theta(r.z), validation_seed, validation_pairs); });
        leaders.push_back(i);
        reevaluated.push_back({{"evaluation", r.index},
                               {"generation", r.generation},
                               {"training_" + measure_key, -r.fitness},
                               {"reevaluated_" + measure_key, -f}});
        if (f < best_again) {
          best_again = f;
          picked = static_cast<int>(i);
          picked_again = f;
        }
      }
      // From starts the starting θ is a candidate too, with advantage 0 on any start: a leader
      // that does not beat it on the re-evaluation starts is not written in its place.
      kept_start = picked && e.starts.enabled() && best_again >= 0.0;
      if (kept_start) {
        result.best = start.theta;
        result.best_fitness = 0.0;
      } else if (picked) {
        result.best = space.to_theta(records[static_cast<std::size_t>(*picked)].z);
        result.best_fitness = records[static_cast<std::size_t>(*picked)].fitness;
      }
    }
    if (confirm_pairs > 0) {
      // A start or a short match can favour a θ that loses whole matches (a reference run's
      // leader, +0.025 a start, lost 0.4 goals a 5-minute match): the starting θ and every
      // leader play the same whole matches, and a leader is written only if it does better
      // there than the starting θ (it is no prize to beat an opponent the start beats too).
      ReplayRecord record(dir + "/confirmation.csv");
      const auto confirmation = [&](int evaluation, const Theta& theta) {
        return record.fitness(evaluation, [&] { return play_fitness(theta, confirm_seed, confirm_pairs); });
      };
      const double start_fitness = confirmation(kStartingTheta, start.theta);
      start_goal_difference = -start_fitness;
      double best_confirmed = start_fitness;
      for (const std::size_t i : leaders) {
        const EvaluationRecord& r = records[i];
        const double f = confirmation(r.index, space.to_theta(r.z));
        confirmed.push_back({{"evaluation", r.index}, {"mean_goal_difference", -f}});
        if (f < best_confirmed) {
          best_confirmed = f;
          written = static_cast<int>(i);
          written_goal_difference = -f;
        }
      }
      if (written) {
        result.best = space.to_theta(records[static_cast<std::size_t>(*written)].z);
        result.best_fitness = records[static_cast<std::size_t>(*written)].fitness;
      } else {
        result.best = start.theta;
        // From starts the starting θ's advantage is 0 by definition; from whole matches it
        // was never a training candidate, so it has no training figure.
        result.best_fitness = e.starts.enabled() ? 0.0 : std::numeric_limits<double>::quiet_NaN();
      }
    }
  } catch (const StopRequested&) {
    stopped = true;
  }
  if (terminal) std::fprintf(stderr, "\n");
  if (stopped) {
    if (headline != nullptr)
      *headline = {{"summary", "stopped after " + std::to_string(fresh) + " new evaluations (resumable)"}, {"folder", dir},
                   {"stopped", true}};
    return "stopped after " + std::to_string(fresh) + " new evaluations; resume with --resume " + dir + "\n";
  }

  TeamFile tuned = start;
  tuned.theta = result.best;
  tuned.name = start.name + "-" + e.name;
  // Relative, so the folder can move with its repository (results/reference/ is committed).
  write_team_file(dir + "/params.xml", tuned, fs::relative(fs::absolute(start.tree_path), fs::absolute(dir)).string());

  nlohmann::json summary;
  summary["experiment"] = e.name;
  summary["experiment_file"] = o.experiment;
  summary["learner"] = e.learner;
  summary["budget"] = {{"name", o.budget}, {"generations", generations}, {"population", population}};
  summary["evaluations"] = result.evaluations;
  summary["matches_per_evaluation"] = e.matches * static_cast<int>(opponents.size());
  summary["minutes_per_match"] = e.minutes;
  summary["training_seeds"] = {seeds.training.first, seeds.training.last()};
  summary["fresh_seeds_per_generation"] = fresh_seeds;
  if (e.starts.enabled())
    summary["starts"] = {{"per_origin_match", e.starts.count},
                         {"horizon_seconds", e.starts.horizon},
                         {"reward", e.starts.reward == StartReward::Goals ? "goals" : "primary"},
                         {"origin_matches_per_evaluation", e.matches * static_cast<int>(opponents.size())}};
  if (reevaluate > 0) {
    summary["reevaluation"] = {{"seeds", {seeds.reevaluation.first, seeds.reevaluation.last()}},
                               {"matches_per_candidate", 2 * validation_pairs * static_cast<int>(opponents.size())},
                               {"candidates", reevaluated},
                               {"picked_evaluation", picked && !kept_start ? records[static_cast<std::size_t>(*picked)].index : -1},
                               {"picked_reevaluated_" + measure_key, kept_start ? nlohmann::json() : nlohmann::json(-picked_again)}};
    if (e.starts.enabled()) summary["reevaluation"]["kept_starting_theta"] = kept_start;
  }
  if (reevaluate > 0) {
    // What params.xml holds, whichever stage decided: an evaluation's θ, or -1 the starting θ.
    const std::optional<int> final = confirm_pairs > 0 ? written : (picked && !kept_start ? picked : std::nullopt);
    summary["written_evaluation"] = final ? records[static_cast<std::size_t>(*final)].index : -1;
  }
  if (confirm_pairs > 0) {
    const int per_candidate = 2 * confirm_pairs * static_cast<int>(opponents.size());
    summary["confirmation"] = {{"seeds", {seeds.confirmation.first, seeds.confirmation.last()}},
                               {"matches_per_candidate", per_candidate},
                               {"minutes_per_match", e.minutes},
                               {"starting_theta_mean_goal_difference", start_goal_difference},
                               {"candidates", confirmed},
                               {"written_evaluation", written ? records[static_cast<std::size_t>(*written)].index : -1},
                               {"kept_starting_theta", !written.has_value()}};
  }
  summary["learner_seed"] = e.seed;
  summary["start_team"] = e.team;
  summary["opponents"] = e.opponents;
  summary["best_mean_" + measure_key] = -result.best_fitness;
  summary["git_commit"] = current_git_commit();
  nlohmann::json tuned_params = nlohmann::json::object();
  for (std::size_t i = 0; i < start.theta.size(); ++i)
    if (start.theta.value(i) != result.best.value(i))
      tuned_params[start.theta.info(i).name] = {{"start", start.theta.value(i)}, {"best", result.best.value(i)}};
  summary["changed_parameters"] = tuned_params;
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");

  const std::string plotted = plot_learning_curve(dir, 450,
                                                  "set key autotitle columnhead; set xlabel 'evaluation'; "
                                                  "set ylabel 'mean " + measure + "'; plot "
                                                  "'metrics.csv' using 1:4 with points pt 7 ps 0.5, '' using 1:5 with lines lw 2");

  if (headline != nullptr)
    *headline = {{"summary", std::to_string(result.evaluations) + " evaluations, " +
                                 (std::isnan(result.best_fitness) ? std::string("the starting θ kept")
                                                                  : "best mean " + measure + " " + exact_number_text(unsigned_zero(-result.best_fitness)))},
                 {"folder", dir}, {"learner", e.learner}, {"evaluations", result.evaluations},
                 {"best_mean_" + measure_key, -result.best_fitness}, {"changed_parameters", tuned_params.size()}};
  std::ostringstream out;
  out << "trained " << e.name << " (" << e.learner << ", budget " << o.budget << "): " << result.evaluations << " evaluations, "
      << (std::isnan(result.best_fitness) ? "the starting θ kept (no training figure: it was not a candidate)"
                                          : "best mean " + measure + " " + exact_number_text(unsigned_zero(-result.best_fitness)))
      << "\n";
  const std::string replayed_on = std::to_string(2 * validation_pairs * opponents.size()) +
                                  (e.starts.enabled() ? " matches' starts" : " matches each");
  // With `confirm` the whole matches below decide what is written, not the re-evaluation.
  if (kept_start && confirm_pairs == 0)
    out << "no leader beat the starting θ when the " << reevaluated.size() << " best were played again on " << replayed_on
        << " (seeds " << validation_seed << ".." << validation_seed + static_cast<std::uint64_t>(validation_pairs) - 1
        << "): the starting θ is written\n";
  if (picked && !kept_start && confirm_pairs == 0)
    out << "picked by re-evaluating the " << reevaluated.size() << " best on " << replayed_on << " (seeds " << validation_seed << ".."
        << validation_seed + static_cast<std::uint64_t>(validation_pairs) - 1 << "): evaluation "
        << records[static_cast<std::size_t>(*picked)].index << ", mean " << measure << " there "
        << exact_number_text(unsigned_zero(-picked_again)) << "\n";
  if (confirm_pairs > 0) {
    const std::string matches = std::to_string(2 * confirm_pairs * opponents.size()) + " whole matches (seeds " +
                                std::to_string(confirm_seed) + ".." +
                                std::to_string(confirm_seed + static_cast<std::uint64_t>(confirm_pairs) - 1) + ")";
    if (written)
      out << "confirmed in " << matches << ": evaluation " << records[static_cast<std::size_t>(*written)].index
          << ", mean goal difference " << exact_number_text(unsigned_zero(written_goal_difference)) << " against the starting θ's "
          << exact_number_text(unsigned_zero(start_goal_difference)) << "; it is written\n";
    else
      out << "no leader of " << confirmed.size() << " did better than the starting θ (mean goal difference "
          << exact_number_text(unsigned_zero(start_goal_difference)) << ") in " << matches << ": the starting θ is written\n";
  }
  out << "results: " << dir << "/ (params.xml, summary.json, metrics.csv, checkpoint.csv"
      << plotted << ")\n";
  return out.str();
}

// The online learners: training match k plays seed training_seed + k, the learner at home in
// even matches and away in odd ones, against the opponents in turn. A checkpoint after every
// match holds the whole learner state; metrics rows of a match not yet checkpointed are dropped
// on resume, so a resumed run writes exactly what an uninterrupted one does.
std::string train_online(const TrainOptions& o, const ExperimentConfig& e, int budget, const TeamFile& start,
                         const std::vector<TeamFile>& opponents, const SceneConfig& scene, nlohmann::json* headline) {
  const std::unique_ptr<OnlineLearner> learner = make_online_learner(e, start);
  if (o.jobs > 1)
    std::fprintf(stderr, "note: %s learns inside one match at a time; --jobs %d is not used for training\n", e.learner.c_str(), o.jobs);
  std::string header = "update,match";
  for (const std::string& n : learner->metric_names()) header += "," + n;
  header += "\n";
  const std::string matches_header = "match,seed,side,opponent,goals_for,goals_against\n";
  std::string dir = o.resume;
  int done = 0;
  long updates = 0;
  std::optional<RunFolderLock> lock;
  if (o.resume.empty()) {
    dir = new_results_dir(o, e);
    lock.emplace(dir);
    write_file_atomically(dir + "/metrics.csv", header);
    write_file_atomically(dir + "/matches.csv", matches_header);
    if (o.on_folder) o.on_folder(dir);  // once it can be resumed
  } else {
    lock.emplace(resumable_folder(dir));
    check_resumable(o, dir);
    const std::string checkpoint_path = dir + "/learner-checkpoint.txt";
    if (fs::exists(checkpoint_path)) {
      const std::string text = read_text(checkpoint_path);
      const auto newline = text.find('\n');
      const std::string first = text.substr(0, newline);
      const auto budget_at = first.find(" budget ");
      if (first.rfind("match ", 0) != 0 || newline == std::string::npos || budget_at == std::string::npos)
        throw ConfigError(checkpoint_path, 1, "not a learner checkpoint (expected 'match N budget NAME')");
      done = parse_count(first.substr(6, budget_at - 6), checkpoint_path, 1);
      const std::string started_with = first.substr(budget_at + 8);
      if (started_with != o.budget)
        throw std::invalid_argument(dir + " was started with budget '" + started_with + "': resume it with --budget " + started_with);
      if (done < 0 || done > budget) throw ConfigError(checkpoint_path, 1, "match count outside the budget");
      learner->load(text.substr(newline + 1), checkpoint_path);
    }
    // Keep the rows of checkpointed matches only (the header, then match < done).
    auto keep = [&](const std::string& file, const std::string& head, int match_column) {
      std::string text = read_text(dir + "/" + file);
      text.erase(text.find_last_of('\n') + 1);  // a torn last line belongs to an unfinished match
      std::stringstream lines(text);
      std::string kept = head, line;
      long rows = 0;
      for (int n = 0; std::getline(lines, line); ++n) {
        if (n == 0 || line.empty()) continue;
        std::stringstream row(line);
        std::string cell;
        for (int c = 0; c <= match_column; ++c) std::getline(row, cell, ',');
        if (parse_exact(cell, dir + "/" + file, n + 1) < done) kept += line + "\n", ++rows;
      }
      write_file_atomically(dir + "/" + file, kept);
      return rows;
    };
    updates = keep("metrics.csv", header, 1);
    keep("matches.csv", matches_header, 0);
  }

  const std::vector<std::string> names = learner->metric_names();
  const std::size_t signal = learner->signal_metric();
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const auto started = std::chrono::steady_clock::now();
  int fresh = 0;
  for (int k = done; k < budget; ++k) {
    if (o.stop_after >= 0 && fresh >= o.stop_after) {
      if (headline != nullptr)
        *headline = {{"summary", "stopped after " + std::to_string(fresh) + " new training matches (resumable)"},
                     {"folder", dir}, {"stopped", true}};
      return "stopped after " + std::to_string(fresh) + " new training matches; resume with --resume " + dir + "\n";
    }
    const int side = k % 2;
    const std::size_t opponent = static_cast<std::size_t>(k / 2) % opponents.size();
    MatchConfig c;
    c.scene = scene;
    c.home = side == 0 ? start : opponents[opponent];
    c.away = side == 0 ? opponents[opponent] : start;
    c.seed = e.training_seed + static_cast<std::uint64_t>(k);
    c.minutes = e.minutes;
    Match match(c);
    MetricRows rows;
    std::string metrics;
    double signal_sum = 0.0;
    long signal_rows = 0;
    auto take_rows = [&] {
      for (const auto& row : rows) {
        signal_sum += row[signal], ++signal_rows;
        metrics += std::to_string(++updates) + "," + std::to_string(k);
        for (double v : row) metrics += "," + exact_number_text(v);
        metrics += "\n";
      }
      rows.clear();
    };
    try {
      learner->begin_match(match, side);
      while (match.step()) {
        learner->after_cycle(match, rows);
        take_rows();
      }
      learner->end_match(match, rows);
      take_rows();
    } catch (const LearningDiverged& d) {
      throw std::runtime_error(std::string(d.what()) + " (training match " + std::to_string(k) +
                               "); the run stopped, its last checkpoint (after " + std::to_string(k) +
                               " matches) is intact in " + dir);
    }
    const MatchResult r = match.result();
    const int gf = r.teams[static_cast<std::size_t>(side)].goals, ga = r.teams[static_cast<std::size_t>(1 - side)].goals;
    // The match's rows first, checked; only then the checkpoint that says the match is done.
    std::ofstream metrics_out(dir + "/metrics.csv", std::ios::app), matches_out(dir + "/matches.csv", std::ios::app);
    metrics_out << metrics << std::flush;
    matches_out << k << "," << c.seed << "," << (side == 0 ? "home" : "away") << "," << opponents[opponent].name << "," << gf << ","
                << ga << "\n" << std::flush;
    if (!metrics_out || !matches_out) throw std::runtime_error("cannot append to the records in " + dir);
    write_file_atomically(dir + "/learner-checkpoint.txt",
                          "match " + std::to_string(k + 1) + " budget " + o.budget + "\n" + learner->save());
    ++fresh;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    char line[200];
    std::snprintf(line, sizeof line, "%s match %d/%d  %d-%d  updates %ld  mean %s %.4g  ETA %.0f s", terminal ? "\r" : "", k + 1,
                  budget, gf, ga, updates, names[signal].c_str(), signal_rows > 0 ? signal_sum / static_cast<double>(signal_rows) : 0.0,
                  elapsed / fresh * (budget - k - 1));
    std::fprintf(stderr, "%s%s", line, terminal ? "\033[K" : "\n");
  }
  if (terminal) std::fprintf(stderr, "\n");

  TeamFile tuned = start;
  tuned.theta = learner->theta();
  tuned.name = start.name + "-" + e.name;
  const std::string tree = learner->export_files(dir);
  const std::string tree_path = tree.empty() ? start.tree_path : tree;
  write_team_file(dir + "/params.xml", tuned, fs::relative(fs::absolute(tree_path), fs::absolute(dir)).string());

  nlohmann::json summary;
  summary["experiment"] = e.name;
  summary["experiment_file"] = o.experiment;
  summary["learner"] = e.learner;
  if (!e.method.empty()) summary["method"] = e.method;
  summary["options"] = e.options;
  summary["budget"] = {{"name", o.budget}, {"matches", budget}};
  summary["updates"] = updates;
  summary["minutes_per_match"] = e.minutes;
  const SeedBlock played = training_seed_blocks(e, budget).training;
  summary["training_seeds"] = {played.first, played.last()};
  summary["learner_seed"] = e.seed;
  summary["start_team"] = e.team;
  summary["tree"] = fs::relative(fs::absolute(tree_path), fs::absolute(dir)).string();
  summary["opponents"] = e.opponents;
  nlohmann::json changed = nlohmann::json::object();
  for (std::size_t i = 0; i < start.theta.size(); ++i)
    if (start.theta.value(i) != tuned.theta.value(i))
      changed[start.theta.info(i).name] = {{"start", start.theta.value(i)}, {"learned", tuned.theta.value(i)}};
  summary["changed_parameters"] = changed;
  summary["git_commit"] = current_git_commit();
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");

  // Two panels: the learner's own signal per update, and the training matches' goal difference.
  const std::string column = std::to_string(signal + 3);  // after update, match
  const std::string plotted = plot_learning_curve(
      dir, 700,
      "set multiplot layout 2,1; set xlabel 'update'; set ylabel '" + names[signal] + "'; plot 'metrics.csv' using 1:" +
          column + " with points pt 7 ps 0.3 title '" + names[signal] + "', '' using 1:" + column +
          " smooth bezier lw 2 title 'trend'; set xlabel 'training match'; set ylabel 'goals for - against'; plot "
          "'matches.csv' using 1:(column(5)-column(6)) with impulses title 'goal difference', '' using 1:(column(5)-column(6)) "
          "smooth bezier lw 2 title 'trend'; unset multiplot");

  if (headline != nullptr)
    *headline = {{"summary", std::to_string(budget) + " training matches, " + std::to_string(updates) + " updates, " +
                                 std::to_string(changed.size()) + " parameters changed"},
                 {"folder", dir}, {"learner", e.learner}, {"training_matches", budget}, {"updates", updates},
                 {"changed_parameters", changed.size()}};
  std::ostringstream out;
  out << "trained " << e.name << " (" << e.learner << (e.method.empty() ? "" : " " + e.method) << ", budget " << o.budget
      << "): " << budget << " training matches, " << updates << " updates\n";
  out << "results: " << dir << "/ (params.xml, summary.json, metrics.csv, matches.csv, learner-checkpoint.txt"
      << (tree.empty() ? "" : ", policy-tree.xml, policy.csv") << plotted << ")\n";
  return out.str();
}

}  // namespace
}  // namespace coulomb
