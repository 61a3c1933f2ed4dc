#include "coulomb/learning/experiment.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "coulomb/core/number_text.h"
#include "coulomb/core/xml_file.h"

namespace coulomb {
namespace {

constexpr double kMaxMatchMinutes = 600.0;  // a match that never ends is a typo, not a study
constexpr long kMaxStartsPerEvaluation = 200;  // roughly 10 MB each (a run holding 96 peaked at 1.1 GB)

// A seed is a non-negative integer: -1 would wrap to 2^64 - 1.
std::uint64_t seed_of(const XmlFile& f, const tinyxml2::XMLElement& e) {
  const int seed = f.integer(e, "seed");
  if (seed < 0) f.fail(e, "seed must not be negative, got " + std::to_string(seed));
  return static_cast<std::uint64_t>(seed);
}

// The two tabular learners (value iteration or Q-learning) share their options; only the
// step's length and the discount differ.
LearnerKind tabular_kind(const std::string& name, double period, double gamma) {
  return {name,
          BudgetUnit::Matches,
          {{"period", period, 0.1, 10.0},
           {"gamma", gamma, 0.0, 0.9999},
           {"epsilon", 0.15, 0.0, 1.0},
           {"alpha", 0.2, 1e-6, 1.0},
           {"min_visits", 10, 1, 1e6, true}},
          {"value-iteration", "q-learning"}};
}

}  // namespace

const std::vector<LearnerKind>& learner_kinds() {
  static const std::vector<LearnerKind> kinds = {
      {"cmaes",
       BudgetUnit::Generations,
       {{"population", 8, 5, 200, true}, {"sigma", 0.5, 1e-6, 10.0}, {"fresh_seeds", 0, 0, 1, true}, {"reevaluate", 0, 0, 20, true},
        {"confirm", 0, 0, 50, true}},
       {}},
      {"error-correction",
       BudgetUnit::Matches,
       {{"rate", 0.02, 1e-6, 1.0}, {"batch_seconds", 1.0, 0.1, 60.0}},
       {}},
      {"actor-critic",
       BudgetUnit::Matches,
       {{"period", 1.0, 0.1, 10.0},
        {"gamma", 0.95, 0.0, 0.9999},
        {"lambda", 0.8, 0.0, 1.0},
        {"critic_rate", 0.05, 1e-6, 1.0},
        {"actor_rate", 0.05, 1e-6, 10.0},
        {"sigma", 0.3, 1e-3, 5.0},
        {"hidden", 16, 0, 256, true}},
       {}},
      tabular_kind("soccer-mdp", 0.5, 0.95),
      tabular_kind("psi-mdp", 1.0, 0.9),
  };
  return kinds;
}

bool selected(const std::string& name, const std::vector<std::string>& patterns) {
  for (const std::string& p : patterns) {
    if (!p.empty() && p.back() == '*') {
      if (name.compare(0, p.size() - 1, p, 0, p.size() - 1) == 0) return true;
    } else if (name == p) {
      return true;
    }
  }
  return false;
}

namespace {

ExperimentConfig experiment_from(const XmlFile& f, const std::string& path) {
  using tinyxml2::XMLElement;
  const XMLElement& root = f.root("coulomb-experiment", kExperimentFormatVersion);
  f.only_attrs(root, {"format", "name"});
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  auto resolve = [&](const std::string& p) { return !p.empty() && p[0] == '/' ? p : dir + "/" + p; };
  ExperimentConfig c;
  c.file = path;
  c.name = f.attr(root, "name");
  // The name becomes a folder under --results: one plain path component, nothing else.
  const bool plain = !c.name.empty() && c.name.size() <= 100 && c.name[0] != '.' &&
                     std::all_of(c.name.begin(), c.name.end(), [](char ch) {
                       return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' ||
                              ch == '_' || ch == '.';
                     });
  if (!plain)
    f.fail(root, "experiment name '" + c.name + "' must be 1-100 letters, digits, '-', '_' or '.' (not first): it names the results folder");
  const XMLElement* learner = nullptr;
  const XMLElement* matches = nullptr;
  const XMLElement* starts = nullptr;
  std::set<std::string> once;  // <team>, <scene>, <matches>: a second would silently win
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "learner") {
      if (learner != nullptr) f.fail(*e, "<learner> given twice");
      learner = e;
      c.learner = f.attr(*e, "name");
      const auto& kinds = learner_kinds();
      const auto kind = std::find_if(kinds.begin(), kinds.end(), [&](const LearnerKind& k) { return k.name == c.learner; });
      if (kind == kinds.end()) {
        std::string known;
        for (const LearnerKind& k : kinds) known += (known.empty() ? "" : ", ") + k.name;
        f.fail(*e, "unknown learner '" + c.learner + "' (this build has: " + known + ")");
      }
      std::vector<std::string> allowed = {"name", "seed"};
      if (!kind->methods.empty()) allowed.push_back("method");
      for (const LearnerOption& o : kind->options) allowed.push_back(o.name);
      std::vector<const char*> allowed_names;
      for (const std::string& a : allowed) allowed_names.push_back(a.c_str());
      f.only_attrs(*e, allowed_names);
      c.budget_unit = kind->unit;
      for (const LearnerOption& o : kind->options) {
        const double v = f.optional_number(*e, o.name.c_str()).value_or(o.default_value);
        if (!(v >= o.lower && v <= o.upper) || (o.integer && v != std::floor(v)))
          f.fail(*e, o.name + " must be " + (o.integer ? "an integer " : "") + "in [" + exact_number_text(o.lower) + ", " +
                         exact_number_text(o.upper) + "]");
        c.options[o.name] = v;
      }
      if (!kind->methods.empty()) {
        c.method = e->Attribute("method") != nullptr ? f.attr(*e, "method") : kind->methods.front();
        if (std::find(kind->methods.begin(), kind->methods.end(), c.method) == kind->methods.end())
          f.fail(*e, "unknown method '" + c.method + "' for learner " + c.learner);
      }
      if (e->Attribute("seed") != nullptr) c.seed = seed_of(f, *e);
    } else if (tag == "team") {
      if (!once.insert(tag).second) f.fail(*e, "<team> given twice");
      f.only_attrs(*e, {"file"});
      c.team = resolve(f.attr(*e, "file"));
    } else if (tag == "opponent") {
      f.only_attrs(*e, {"file"});
      c.opponents.push_back(resolve(f.attr(*e, "file")));
    } else if (tag == "scene") {
      if (!once.insert(tag).second) f.fail(*e, "<scene> given twice");
      f.only_attrs(*e, {"file"});
      c.scene = resolve(f.attr(*e, "file"));
    } else if (tag == "tune") {
      f.only_attrs(*e, {"parameters"});
      c.include.push_back(f.attr(*e, "parameters"));
    } else if (tag == "matches") {
      if (!once.insert(tag).second) f.fail(*e, "<matches> given twice");
      f.only_attrs(*e, {"per_evaluation", "minutes", "seed"});
      matches = e;
      if (e->Attribute("per_evaluation") != nullptr) {
        c.matches = f.integer(*e, "per_evaluation");
        if (c.matches < 2 || c.matches % 2 != 0) f.fail(*e, "per_evaluation must be even (each seed twice, sides swapped)");
      }
      c.minutes = f.number(*e, "minutes");
      if (!(c.minutes > 0.0) || c.minutes > kMaxMatchMinutes)
        f.fail(*e, "minutes must be in (0, " + exact_number_text(kMaxMatchMinutes) + "]");
      c.training_seed = seed_of(f, *e);
    } else if (tag == "starts") {
      if (!once.insert(tag).second) f.fail(*e, "<starts> given twice");
      if (learner == nullptr || c.budget_unit != BudgetUnit::Generations)
        f.fail(*e, "<starts> is for CMA-ES (after its <learner>): the online learners learn inside whole matches");
      f.only_attrs(*e, {"count", "horizon", "reward"});
      starts = e;
      c.starts.count = f.integer(*e, "count");
      if (c.starts.count < 1 || c.starts.count > 200) f.fail(*e, "count must be an integer in [1, 200]");
      c.starts.horizon = f.number(*e, "horizon");
      if (!(c.starts.horizon >= 1.0 && c.starts.horizon <= 120.0)) f.fail(*e, "horizon must be in [1, 120] seconds");
      const std::string reward = f.attr(*e, "reward");
      if (reward == "goals") c.starts.reward = StartReward::Goals;
      else if (reward == "primary") c.starts.reward = StartReward::Primary;
      else f.fail(*e, "reward must be 'goals' or 'primary', got '" + reward + "'");
    } else if (tag == "budget") {
      if (learner == nullptr) f.fail(*e, "<budget> before <learner>: the learner says what a budget counts");
      const char* unit = c.budget_unit == BudgetUnit::Generations ? "generations" : "matches";
      f.only_attrs(*e, {"name", unit});
      const std::string name = f.attr(*e, "name");
      const int g = f.integer(*e, unit);
      if (g < 1) f.fail(*e, std::string(unit) + " must be at least 1");
      if (!c.budgets.emplace(name, g).second) f.fail(*e, "budget '" + name + "' given twice");
    } else {
      f.fail(*e, "unknown element <" + tag + "> in experiment");
    }
  }
  if (learner == nullptr) f.fail(root, "experiment names no <learner>");
  if (c.team.empty()) f.fail(root, "experiment has no <team file=\"...\"/>");
  if (c.opponents.empty()) f.fail(root, "experiment has no <opponent file=\"...\"/>");
  if (matches == nullptr) f.fail(root, "experiment has no <matches minutes=\"...\" seed=\"...\"/>");
  const bool per_evaluation = matches->Attribute("per_evaluation") != nullptr;
  if (c.budget_unit == BudgetUnit::Generations && !per_evaluation)
    f.fail(*matches, "CMA-ES needs per_evaluation: the matches behind each fitness value");
  if (c.budget_unit == BudgetUnit::Matches && per_evaluation)
    f.fail(*matches, "per_evaluation is for CMA-ES; " + c.learner + " learns during every training match");
  if (c.budget_unit == BudgetUnit::Generations && c.option("confirm") > 0.0 && !(c.option("reevaluate") > 0.0))
    f.fail(*learner, "confirm plays the leaders of the re-evaluation in whole matches: it needs reevaluate");
  if (starts != nullptr && c.starts.horizon >= 30.0 * c.minutes)
    f.fail(*starts, "the horizon must be shorter than a half of the matches the starts are drawn from (<matches minutes>)");
  // Every start is a whole match state in memory, four times as many when leaders are replayed.
  if (starts != nullptr && static_cast<long>(c.starts.count) * c.matches * static_cast<long>(c.opponents.size()) > kMaxStartsPerEvaluation)
    f.fail(*starts, "at most " + std::to_string(kMaxStartsPerEvaluation) +
                        " starts an evaluation (count x per_evaluation x opponents): each is a whole match state in memory");
  if (c.scene.empty()) f.fail(root, "experiment has no <scene file=\"...\"/>");
  if (c.include.empty()) f.fail(root, "experiment tunes nothing: add <tune parameters=\"...\"/>");
  if (c.budgets.count("short") == 0) f.fail(root, "experiment needs a <budget name=\"short\" .../>");
  return c;
}

}  // namespace

ExperimentConfig load_experiment(const std::string& path) { return experiment_from(XmlFile::load(path), path); }

ExperimentConfig parse_experiment(const std::string& text, const std::string& path) {
  return experiment_from(XmlFile::parse(text, path), path);
}

}  // namespace coulomb
