#include "coulomb/learning/experiment.h"

#include "coulomb/core/xml_file.h"

namespace coulomb {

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

ExperimentConfig load_experiment(const std::string& path) {
  using tinyxml2::XMLElement;
  const XmlFile f = XmlFile::load(path);
  const XMLElement& root = f.root("coulomb-experiment", kExperimentFormatVersion);
  f.only_attrs(root, {"format", "name"});
  const auto slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  auto resolve = [&](const std::string& p) { return !p.empty() && p[0] == '/' ? p : dir + "/" + p; };
  ExperimentConfig c;
  c.file = path;
  c.name = f.attr(root, "name");
  const XMLElement* learner = nullptr;
  for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "learner") {
      if (learner != nullptr) f.fail(*e, "<learner> given twice");
      learner = e;
      f.only_attrs(*e, {"name", "population", "sigma", "seed"});
      c.learner = f.attr(*e, "name");
      if (c.learner != "cmaes") f.fail(*e, "unknown learner '" + c.learner + "' (this build has: cmaes)");
      c.population = f.optional_number(*e, "population") ? f.integer(*e, "population") : c.population;
      if (c.population < 5 || c.population > 200) f.fail(*e, "population must be 5..200 (CMA-ES needs 5)");
      c.sigma = f.optional_number(*e, "sigma").value_or(c.sigma);
      if (!(c.sigma > 0.0 && c.sigma <= 10.0)) f.fail(*e, "sigma must lie in (0, 10]");
      if (e->Attribute("seed") != nullptr) c.seed = static_cast<std::uint64_t>(f.integer(*e, "seed"));
    } else if (tag == "team") {
      f.only_attrs(*e, {"file"});
      c.team = resolve(f.attr(*e, "file"));
    } else if (tag == "opponent") {
      f.only_attrs(*e, {"file"});
      c.opponents.push_back(resolve(f.attr(*e, "file")));
    } else if (tag == "scene") {
      f.only_attrs(*e, {"file"});
      c.scene = resolve(f.attr(*e, "file"));
    } else if (tag == "tune") {
      f.only_attrs(*e, {"parameters"});
      c.include.push_back(f.attr(*e, "parameters"));
    } else if (tag == "matches") {
      f.only_attrs(*e, {"per_evaluation", "minutes", "seed"});
      c.matches = f.integer(*e, "per_evaluation");
      if (c.matches < 2 || c.matches % 2 != 0) f.fail(*e, "per_evaluation must be even (each seed twice, sides swapped)");
      c.minutes = f.number(*e, "minutes");
      if (!(c.minutes > 0.0)) f.fail(*e, "minutes must be positive");
      c.training_seed = static_cast<std::uint64_t>(f.integer(*e, "seed"));
    } else if (tag == "budget") {
      f.only_attrs(*e, {"name", "generations"});
      const std::string name = f.attr(*e, "name");
      const int g = f.integer(*e, "generations");
      if (g < 1) f.fail(*e, "generations must be at least 1");
      if (!c.budgets.emplace(name, g).second) f.fail(*e, "budget '" + name + "' given twice");
    } else {
      f.fail(*e, "unknown element <" + tag + "> in experiment");
    }
  }
  if (learner == nullptr) f.fail(root, "experiment names no <learner>");
  if (c.team.empty()) f.fail(root, "experiment has no <team file=\"...\"/>");
  if (c.opponents.empty()) f.fail(root, "experiment has no <opponent file=\"...\"/>");
  if (c.scene.empty()) f.fail(root, "experiment has no <scene file=\"...\"/>");
  if (c.include.empty()) f.fail(root, "experiment tunes nothing: add <tune parameters=\"...\"/>");
  if (c.budgets.count("short") == 0) f.fail(root, "experiment needs a <budget name=\"short\" .../>");
  return c;
}

}  // namespace coulomb
