#include "sweep_command.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "coulomb/bundle/manifest.h"
#include "coulomb/core/atomic_write.h"
#include "coulomb/core/xml_file.h"
#include "coulomb/learning/experiment.h"
#include "coulomb/params/team_file.h"
#include "evaluate_command.h"
#include "mpi_matches.h"
#include "run_program.h"
#include "train_command.h"
#include "worker_processes.h"

namespace coulomb {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxTrainingSeeds = 1000;
constexpr std::size_t kMaxSettings = 256;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The shortest text that reads back as exactly `v`: 0.3, not 0.29999999999999999.
std::string exact(double v) {
  char buf[64];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

const LearnerKind& kind_of(const ExperimentConfig& e) {
  for (const LearnerKind& k : learner_kinds())
    if (k.name == e.learner) return k;
  throw std::logic_error("sweep: an experiment with an unknown learner was loaded");
}

// One point of the grid: a value for every axis.
using Setting = std::vector<double>;

std::vector<Setting> grid(const std::vector<SweepAxis>& axes) {
  std::vector<Setting> out{{}};
  for (const SweepAxis& a : axes) {
    std::vector<Setting> next;
    for (const Setting& s : out)
      for (double v : a.values) {
        Setting t = s;
        t.push_back(v);
        next.push_back(t);
        if (next.size() > kMaxSettings) throw std::invalid_argument("sweep: more than 256 settings in the grid");
      }
    out = next;
  }
  return out;
}

std::string setting_label(const std::vector<SweepAxis>& axes, const Setting& s) {
  if (axes.empty()) return "as in the experiment";
  std::string out;
  for (std::size_t i = 0; i < axes.size(); ++i) out += (i ? " " : "") + axes[i].option + "=" + exact(s[i]);
  return out;
}

// Seeds one training uses: CMA-ES plays the same matches each evaluation, an online learner
// one new seed per training match.
// The experiment file of one training: the sweep's option values, the learner's seed and its
// match seeds moved to training seed k, and every file it names made relative to `variant_dir`,
// the folder the copy lives in: a sweep folder inside a checkout (results/reference/) can be
// continued from any clone of it.
std::string sweep_folder(const SweepOptions& o, const ExperimentConfig& e) {
  return o.out.empty() ? "results/sweep-" + e.name : o.out;
}

// The experiment as one setting of the grid trains it: its learner options set.
ExperimentConfig with_setting(ExperimentConfig e, const std::vector<SweepAxis>& axes, const Setting& s) {
  for (std::size_t i = 0; i < axes.size(); ++i) e.options[axes[i].option] = s[i];
  return e;
}

// One stride for the whole grid, the largest span any setting trains: a setting's options
// (fresh_seeds, reevaluate, confirm) change how many seeds a training plays.
std::uint64_t sweep_stride(const ExperimentConfig& e, const std::vector<SweepAxis>& axes,
                           const std::vector<Setting>& settings, int budget) {
  std::uint64_t stride = 0;
  for (const Setting& s : settings) stride = std::max(stride, training_seed_span(with_setting(e, axes, s), budget));
  return stride;
}

std::string variant_text(const std::string& original, const ExperimentConfig& e, const std::vector<SweepAxis>& axes,
                         const Setting& s, int k, std::uint64_t stride, const std::string& variant_dir) {
  const auto from_variant = [&](const std::string& file) {
    return fs::relative(fs::absolute(file), fs::absolute(variant_dir)).string();
  };
  tinyxml2::XMLDocument doc;
  if (doc.Parse(original.c_str(), original.size()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(e.file + ": changed while the sweep read it");
  tinyxml2::XMLElement* root = doc.RootElement();
  std::size_t opponent = 0;
  for (tinyxml2::XMLElement* c = root->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    if (tag == "learner") {
      for (std::size_t i = 0; i < axes.size(); ++i) c->SetAttribute(axes[i].option.c_str(), exact(s[i]).c_str());
      c->SetAttribute("seed", std::to_string(e.seed + static_cast<std::uint64_t>(k)).c_str());
    } else if (tag == "team") {
      c->SetAttribute("file", from_variant(e.team).c_str());
    } else if (tag == "opponent" && opponent < e.opponents.size()) {
      c->SetAttribute("file", from_variant(e.opponents[opponent++]).c_str());
    } else if (tag == "scene") {
      c->SetAttribute("file", from_variant(e.scene).c_str());
    } else if (tag == "matches") {
      c->SetAttribute("seed", std::to_string(e.training_seed + stride * static_cast<std::uint64_t>(k)).c_str());
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

struct SeedResult {
  bool evaluated{false};
  std::vector<double> mean;                        // per opponent
  std::vector<std::pair<double, double>> interval; // per opponent
};

// Mean, and Student's t interval across seeds (none for a single seed).
struct AcrossSeeds {
  double mean{0.0}, low{NAN}, high{NAN};
  int seeds{0}, beating{0}, significantly{0};
};

AcrossSeeds across(const std::vector<SeedResult>& seeds, std::size_t opponent) {
  AcrossSeeds a;
  std::vector<double> x;
  for (const SeedResult& r : seeds) {
    if (!r.evaluated) continue;
    x.push_back(r.mean[opponent]);
    if (r.mean[opponent] > 0.0) ++a.beating;
    if (r.interval[opponent].first > 0.0) ++a.significantly;
  }
  a.seeds = static_cast<int>(x.size());
  if (x.empty()) return a;
  for (double v : x) a.mean += v;
  a.mean /= static_cast<double>(x.size());
  if (x.size() >= 2) {
    double ss = 0.0;
    for (double v : x) ss += (v - a.mean) * (v - a.mean);
    const double se = std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
    const double t = student_t_95(static_cast<int>(x.size()) - 1);
    a.low = a.mean - t * se;
    a.high = a.mean + t * se;
  }
  return a;
}

// The learning curve's column in a learner's metrics.csv: what the learner itself improves.
std::string curve_column(const ExperimentConfig& e) {
  const std::string& learner = e.learner;
  if (learner == "cmaes") return e.starts.enabled() ? "mean_start_advantage" : "mean_goal_difference";
  if (learner == "soccer-mdp" || learner == "psi-mdp") return "mean_reward";
  if (learner == "actor-critic") return "reward";
  if (learner == "error-correction") return "mean_squared_error";
  return "";
}

// One curve per seed (x = the file's first column), read from its metrics.csv.
std::vector<std::pair<double, double>> read_curve(const std::string& path, const std::string& column) {
  std::vector<std::pair<double, double>> out;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return out;
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string n; std::getline(header, n, ',');) names.push_back(n);
  const auto at = std::find(names.begin(), names.end(), column);
  if (at == names.end()) return out;
  const std::size_t col = static_cast<std::size_t>(at - names.begin());
  while (std::getline(in, line) && out.size() < 1000000) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (cells.size() <= col) continue;
    char* end = nullptr;
    const double x = std::strtod(cells[0].c_str(), &end);
    const double y = std::strtod(cells[col].c_str(), &end);
    if (std::isfinite(x) && std::isfinite(y)) out.push_back({x, y});
  }
  return out;
}

std::vector<SweepAxis> axes_of(const SweepOptions& o, const ExperimentConfig& e) {
  std::vector<SweepAxis> axes;
  const LearnerKind& kind = kind_of(e);
  for (const std::string& text : o.sets) {
    SweepAxis a = parse_sweep_axis(text);
    const auto option = std::find_if(kind.options.begin(), kind.options.end(), [&](const LearnerOption& x) { return x.name == a.option; });
    if (option == kind.options.end()) throw std::invalid_argument("--set: " + e.learner + " has no option '" + a.option + "'");
    for (double v : a.values) {
      if (v < option->lower || v > option->upper)
        throw std::invalid_argument("--set: " + a.option + " = " + exact(v) + " is outside [" + exact(option->lower) + ", " +
                                    exact(option->upper) + "]");
      if (option->integer && v != std::floor(v)) throw std::invalid_argument("--set: " + a.option + " takes whole numbers");
    }
    for (const SweepAxis& b : axes)
      if (b.option == a.option) throw std::invalid_argument("--set: " + a.option + " is given twice");
    axes.push_back(a);
  }
  return axes;
}

}  // namespace

SweepAxis parse_sweep_axis(const std::string& text) {
  const std::string prefix = "learner.";
  const std::size_t eq = text.find('=');
  if (text.rfind(prefix, 0) != 0 || eq == std::string::npos || eq <= prefix.size())
    throw std::invalid_argument("--set takes learner.OPTION=v1,v2,...: not '" + text + "'");
  SweepAxis a;
  a.option = text.substr(prefix.size(), eq - prefix.size());
  std::stringstream values(text.substr(eq + 1));
  for (std::string v; std::getline(values, v, ',');) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(x)) throw std::invalid_argument("--set " + a.option + ": '" + v + "' is not a number");
    if (std::find(a.values.begin(), a.values.end(), x) != a.values.end())
      throw std::invalid_argument("--set " + a.option + ": " + v + " is given twice");
    a.values.push_back(x);
  }
  if (a.values.empty()) throw std::invalid_argument("--set " + a.option + ": no values");
  return a;
}

double student_t_95(int df) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return NAN;
  if (df <= 30) return table[df - 1];
  // Beyond the table, three terms of the Cornish-Fisher expansion: within 0.0002 of the exact
  // quantile from 31 degrees of freedom on (2.0394 against 2.0395 there).
  const double z = 1.959964, d = static_cast<double>(df);
  return z + (z * z * z + z) / (4.0 * d) + (5.0 * std::pow(z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * d * d);
}

void check_sweep_inputs(const SweepOptions& o) {
  if (o.training_seeds < 1 || o.training_seeds > kMaxTrainingSeeds)
    throw std::invalid_argument("--training-seeds must be 1 .. 1000");
  if (o.matches < 2 || o.matches % 2 != 0) throw std::invalid_argument("--matches must be even: each seed is played with sides swapped");
  const ExperimentConfig e = check_training_inputs({o.experiment, "", o.budget, "results", o.jobs, -1, {}});
  const std::vector<SweepAxis> axes = axes_of(o, e);
  const std::vector<Setting> settings = grid(axes);
  const std::uint64_t stride = sweep_stride(e, axes, settings, e.budgets.at(o.budget));
  const std::uint64_t last = e.training_seed + stride * static_cast<std::uint64_t>(o.training_seeds) - 1;
  if (last >= o.seed)
    throw std::invalid_argument("the training seeds reach " + std::to_string(last) + ": give evaluation seeds above them (--seed)");
  if (o.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(o.matches / 2))
    throw std::invalid_argument("--seed: the evaluation seeds would pass 2^64 - 1");
  // CMA-ES plays its leaders again, and in whole matches, on seeds of their own above the
  // training seeds: the held-out seeds must miss those as well.
  if (e.budget_unit == BudgetUnit::Generations) {
    const std::uint64_t held_out_last = o.seed + static_cast<std::uint64_t>(o.matches / 2) - 1;
    const std::uint64_t span = stride * static_cast<std::uint64_t>(o.training_seeds);
    const auto used = [&](const char* option) {
      return std::any_of(settings.begin(), settings.end(),
                         [&](const Setting& st) { return with_setting(e, axes, st).option(option) > 0.0; });
    };
    // The re-evaluations of all trainings lie in one block from +500000, the confirmations in
    // one from +600000: the two must not meet.
    if (used("reevaluate") && used("confirm") && span > kConfirmationSeedOffset - kValidationSeedOffset)
      throw std::invalid_argument("the trainings' re-evaluation seeds (" + std::to_string(span) + " from seed + " +
                                  std::to_string(kValidationSeedOffset) + ") would reach their confirmation seeds: train fewer seeds");
    for (const auto& [option, offset, what] : {std::tuple{"reevaluate", kValidationSeedOffset, "re-evaluation"},
                                               std::tuple{"confirm", kConfirmationSeedOffset, "confirmation"}}) {
      if (!used(option)) continue;
      const std::uint64_t first = e.training_seed + offset, final = first + span - 1;
      if (o.seed <= final && held_out_last >= first)
        throw std::invalid_argument(std::string("the evaluation seeds from --seed overlap the trainings' ") + what + " seeds " +
                                    std::to_string(first) + ".." + std::to_string(final) + ": give --seed outside them");
    }
  }
  // The last training's experiment, read as train will read it: its seeds must still be ones
  // an experiment file can hold, now rather than hours into the sweep.
  const std::string original = XmlFile::read(o.experiment);
  const std::string dir = sweep_folder(o, e);
  for (std::size_t si = 0; si < settings.size(); ++si) {
    const std::string seed_dir = dir + "/setting-" + std::to_string(si) + "/seed-" + std::to_string(o.training_seeds - 1);
    (void)parse_experiment(variant_text(original, e, axes, settings[si], o.training_seeds - 1, stride, seed_dir),
                           seed_dir + "/experiment.xml");
  }
}

std::string sweep(const SweepOptions& o, nlohmann::json* headline) {
  check_sweep_inputs(o);
  const ExperimentConfig e = load_experiment(o.experiment);
  const std::string original = XmlFile::read(o.experiment);
  const std::vector<SweepAxis> axes = axes_of(o, e);
  const std::vector<Setting> settings = grid(axes);
  const int budget = e.budgets.at(o.budget);
  const std::uint64_t stride = sweep_stride(e, axes, settings, budget);
  const std::string dir = sweep_folder(o, e);

  // A folder from an earlier sweep is continued only if it is this sweep.
  nlohmann::json plan = {{"experiment", e.name},     {"experiment_file", o.experiment}, {"budget", o.budget},
                         {"training_seeds", o.training_seeds}, {"sets", o.sets},            {"matches", o.matches},
                         {"minutes", o.minutes},     {"seed", o.seed}};
  const std::string plan_path = dir + "/sweep.json";
  if (fs::exists(plan_path)) {
    nlohmann::json earlier;
    try {
      earlier = nlohmann::json::parse(read_text(plan_path));
    } catch (const std::exception&) {
      throw std::invalid_argument(plan_path + ": not a sweep's plan");
    }
    // The training seeds may grow (or shrink): training k's seeds do not depend on how many there are.
    nlohmann::json same = earlier;
    if (same.is_object() && same.contains("training_seeds")) same["training_seeds"] = plan["training_seeds"];
    if (same != plan)
      throw std::invalid_argument(dir + " holds another sweep (its sweep.json differs): give another --out");
    if (earlier != plan) write_file_atomically(plan_path, plan.dump(2) + "\n");
  } else {
    fs::create_directories(dir);
    write_file_atomically(plan_path, plan.dump(2) + "\n");
  }
  if (o.on_folder) o.on_folder(dir);

  std::vector<std::vector<SeedResult>> results(settings.size(), std::vector<SeedResult>(static_cast<std::size_t>(o.training_seeds)));
  std::vector<std::vector<std::string>> run_dirs(settings.size(), std::vector<std::string>(static_cast<std::size_t>(o.training_seeds)));
  int trained = 0, evaluated = 0;
  auto seed_dir_of = [&](std::size_t si, int k) { return dir + "/setting-" + std::to_string(si) + "/seed-" + std::to_string(k); };
  // The run folder a training of that seed began ("" when none has).
  auto recorded_run = [&](std::size_t si, int k) {
    const std::string run_file = seed_dir_of(si, k) + "/run-folder.txt";
    std::string run_dir = fs::exists(run_file) ? read_text(run_file) : "";
    if (!run_dir.empty() && run_dir.back() == '\n') run_dir.pop_back();
    return run_dir;
  };
  auto finished = [](const std::string& run_dir) { return !run_dir.empty() && fs::exists(run_dir + "/summary.json"); };
  // Setting si's training seed k's experiment file, written or checked.
  auto prepared_variant = [&](std::size_t si, int k) {
    const std::string seed_dir = seed_dir_of(si, k);
    fs::create_directories(seed_dir);
    const std::string variant = seed_dir + "/experiment.xml";
    const std::string text = variant_text(original, e, axes, settings[si], k, stride, seed_dir);
    if (!fs::exists(variant)) write_file_atomically(variant, text);
    else if (read_text(variant) != text) throw std::invalid_argument(variant + ": changed since the sweep wrote it");
    return variant;
  };
  // Its run folder once trained (finished: its summary.json; interrupted: resumed; not begun:
  // trained now).
  auto trained_run = [&](std::size_t si, int k, int jobs) {
    const std::string seed_dir = seed_dir_of(si, k);
    const std::string variant = prepared_variant(si, k);
    const std::string run_file = seed_dir + "/run-folder.txt";
    std::string run_dir = recorded_run(si, k);
    if (finished(run_dir)) return run_dir;
    TrainOptions t{variant, run_dir, o.budget, seed_dir + "/runs", jobs, -1, {}};
    t.on_folder = [&](const std::string& folder) { write_file_atomically(run_file, folder + "\n"); };
    std::fprintf(stderr, "coulomb: sweep: training setting %zu (%s), seed %d of %d\n", si, setting_label(axes, settings[si]).c_str(),
                 k + 1, o.training_seeds);
    nlohmann::json trained_headline;
    train(t, &trained_headline);
    run_dir = trained_headline.value("folder", std::string());
    if (run_dir.empty()) throw std::runtime_error("sweep: a training did not name its folder");
    ++trained;
    return run_dir;
  };
  // An online learner learns inside one match at a time, so --jobs would leave cores idle in
  // its training: the sweep trains that many seeds at once instead, each in a process of its
  // own, before any evaluation (CMA-ES spreads its own evaluations over --jobs). Not under
  // mpirun, even with one rank: a process that initialised MPI does not fork.
  if (kind_of(e).unit == BudgetUnit::Matches && o.jobs > 1 && !mpi_initialised()) {
    std::vector<std::pair<std::size_t, int>> pending;
    for (std::size_t si = 0; si < settings.size(); ++si)
      for (int k = 0; k < o.training_seeds; ++k)
        if (!finished(recorded_run(si, k))) {
          prepared_variant(si, k);  // a changed experiment file is refused here, before any training
          pending.emplace_back(si, k);
        }
    if (pending.size() > 1) {
      const int processes = std::min(o.jobs, static_cast<int>(pending.size()));
      std::fprintf(stderr, "coulomb: sweep: training %zu seeds in %d processes\n", pending.size(), processes);
      try {
        run_in_worker_processes(static_cast<int>(pending.size()), processes, dir + "/.trainings", [&](int i) {
          const auto& [si, k] = pending[static_cast<std::size_t>(i)];
          try {
            return trained_run(si, k, 1);
          } catch (const std::exception& ex) {
            throw std::runtime_error("setting " + std::to_string(si) + ", seed " + std::to_string(k + 1) + ": " + ex.what());
          }
        });
      } catch (const std::runtime_error& ex) {
        // A failed worker said which training failed and why, on its own line; the others'
        // trainings are kept, and the sweep run again resumes them.
        throw std::runtime_error(std::string("sweep: side-by-side trainings: ") + ex.what());
      }
      trained += static_cast<int>(pending.size());
    }
  }
  for (std::size_t si = 0; si < settings.size(); ++si)
    for (int k = 0; k < o.training_seeds; ++k) {
      const std::string seed_dir = seed_dir_of(si, k);
      const std::string run_dir = trained_run(si, k, o.jobs);
      run_dirs[si][static_cast<std::size_t>(k)] = run_dir;

      // The learned team against every opponent, on the same held-out seeds.
      SeedResult& r = results[si][static_cast<std::size_t>(k)];
      // The team is its θ and its tree: the soccer MDP's learning is all in its policy tree.
      const TeamFile learned = load_team_file(run_dir + "/params.xml");
      const std::string team_sha = sha256_hex(read_text(run_dir + "/params.xml") + read_text(learned.tree_path));
      for (std::size_t j = 0; j < e.opponents.size(); ++j) {
        const std::string stem = seed_dir + "/evaluation-" + std::to_string(j);
        // A saved evaluation counts only for the team it played: a training redone since is not it.
        if (fs::exists(stem + ".json") && nlohmann::json::parse(read_text(stem + ".json")).value("team_sha256", "") != team_sha)
          fs::remove(stem + ".json");
        if (!fs::exists(stem + ".json")) {
          EvaluateOptions ev;
          ev.candidate = run_dir + "/params.xml";
          ev.baseline = e.opponents[j];
          ev.scene = e.scene;
          ev.matches = o.matches;
          ev.minutes = o.minutes;
          ev.seed = o.seed;
          ev.jobs = o.jobs;
          ev.csv = stem + ".csv";
          nlohmann::json figures;
          const std::string report = evaluate(ev, &figures);
          figures["team_sha256"] = team_sha;
          write_file_atomically(stem + ".txt", report);
          write_file_atomically(stem + ".json", figures.dump(2) + "\n");  // last: it marks the evaluation done
          ++evaluated;
        }
        const nlohmann::json figures = nlohmann::json::parse(read_text(stem + ".json"));
        r.mean.push_back(figures.at("mean_goal_difference").get<double>());
        r.interval.push_back({figures.at("interval").at(0).get<double>(), figures.at("interval").at(1).get<double>()});
      }
      r.evaluated = true;
    }

  // The table: per setting and opponent, across training seeds.
  std::ostringstream csv, out;
  csv << "setting";
  for (const SweepAxis& a : axes) csv << "," << a.option;
  csv << ",opponent,training_seeds,mean_goal_difference,low,high,seeds_ahead,seeds_significantly_ahead\n";
  out << "sweep of " << e.name << " (" << e.learner << ", budget " << o.budget << "): " << settings.size() << " setting(s) x "
      << o.training_seeds << " training seeds, each learned team against each opponent over " << o.matches << " matches of "
      << o.minutes << " min, seeds " << o.seed << ".." << o.seed + static_cast<std::uint64_t>(o.matches / 2) - 1 << "\n";
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t si = 0; si < settings.size(); ++si)
    for (std::size_t j = 0; j < e.opponents.size(); ++j) {
      const AcrossSeeds a = across(results[si], j);
      const std::string opponent = fs::path(e.opponents[j]).stem().string();
      csv << si;
      for (double v : settings[si]) csv << "," << exact(v);
      csv << "," << opponent << "," << a.seeds << "," << exact(a.mean) << "," << (std::isnan(a.low) ? "" : exact(a.low)) << ","
          << (std::isnan(a.high) ? "" : exact(a.high)) << "," << a.beating << "," << a.significantly << "\n";
      out << "setting " << si << " (" << setting_label(axes, settings[si]) << ") vs " << opponent << ": mean goal difference "
          << fmt("%+.3f", a.mean);
      if (!std::isnan(a.low)) out << "  95% interval across training seeds [" << fmt("%+.3f", a.low) << ", " << fmt("%+.3f", a.high) << "]";
      out << "  ahead on " << a.beating << " of " << a.seeds << " seeds (" << a.significantly << " with their own interval above 0)\n";
      table.push_back({{"setting", si}, {"values", settings[si]}, {"opponent", opponent}, {"training_seeds", a.seeds},
                       {"mean_goal_difference", a.mean}, {"interval", std::isnan(a.low) ? nlohmann::json() : nlohmann::json({a.low, a.high})},
                       {"seeds_ahead", a.beating}, {"seeds_significantly_ahead", a.significantly}});
    }
  write_file_atomically(dir + "/sweep.csv", csv.str());

  // The learning curves: per setting, the mean of the seeds' curves and their range as a band.
  const std::string column = curve_column(e);
  std::string plots;
  for (std::size_t si = 0; si < settings.size() && !column.empty(); ++si) {
    std::map<std::size_t, std::vector<double>> by_row;
    std::map<std::size_t, double> x_of_row;
    for (const std::string& run : run_dirs[si]) {
      const auto curve = read_curve(run + "/metrics.csv", column);
      for (std::size_t i = 0; i < curve.size(); ++i) {
        by_row[i].push_back(curve[i].second);
        x_of_row.emplace(i, curve[i].first);
      }
    }
    std::ostringstream data;
    data << "x,mean,low,high\n";
    for (const auto& [row, ys] : by_row) {
      if (ys.size() < run_dirs[si].size()) break;  // the band ends where the shortest run ends
      double sum = 0.0;
      for (double y : ys) sum += y;
      data << exact(x_of_row[row]) << "," << exact(sum / static_cast<double>(ys.size())) << ","
           << exact(*std::min_element(ys.begin(), ys.end())) << "," << exact(*std::max_element(ys.begin(), ys.end())) << "\n";
    }
    const std::string name = "curve-setting-" + std::to_string(si) + ".csv";
    write_file_atomically(dir + "/" + name, data.str());
    plots += std::string(plots.empty() ? "plot " : ", ") + "'" + name + "' using 1:3:4 with filledcurves fs transparent solid 0.2 title 'setting " +
             std::to_string(si) + ": range over seeds', '" + name + "' using 1:2 with lines lw 2 title 'setting " + std::to_string(si) + ": mean'";
  }
  std::string plotted;
  if (!plots.empty()) {
    write_file_atomically(dir + "/learning-curves.gp",
                          "set terminal svg size 900,500 noenhanced\nset output 'learning-curves.svg'\nset datafile separator ','\n"
                          "set key autotitle columnhead\nset xlabel '" + std::string(e.learner == "cmaes" ? "evaluation" : "update") +
                              "'\nset ylabel '" + column + "'\n" + plots + "\n");
    plotted = run_program({"gnuplot", "learning-curves.gp"}, dir) == 0 ? ", learning-curves.svg" : "; gnuplot missing: no plot";
  }
  nlohmann::json summary = {{"experiment", e.name}, {"learner", e.learner}, {"budget", o.budget}, {"training_seeds", o.training_seeds},
                            {"settings", settings.size()}, {"table", table}, {"curve", column}};
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
  out << "trained " << trained << " and evaluated " << evaluated << " this time; results: " << dir << "/ (sweep.csv, summary.json"
      << plotted << ")\n";
  if (headline != nullptr) {
    *headline = {{"summary", std::to_string(settings.size()) + " setting(s) x " + std::to_string(o.training_seeds) + " seeds"},
                 {"table", table}, {"folder", dir}};
  }
  return out.str();
}

}  // namespace coulomb
