#include "export_command.h"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "coulomb/bundle/manifest.h"
#include "coulomb/core/atomic_write.h"
#include "coulomb/core/errors.h"
#include "coulomb/decision/tree.h"
#include "coulomb/env/scene_config.h"
#include "coulomb/learning/experiment.h"
#include "coulomb/params/team_file.h"
#include "data_path.h"

namespace coulomb {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kProvenanceFormat = 1;

// Whole, up to the bound a bundle file may have: a larger source is refused, not copied.
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "cannot be opened");
  std::string text(kMaxBundleFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBundleFileBytes) throw ConfigError(path, 0, "larger than a bundle file may be (16 MiB)");
  return text;
}

// What a run folder says about how its team was made: the training summary's fields, and the
// evaluation against the baseline when one was run.
json run_provenance(const std::string& run_dir, std::string& experiment_scene) {
  json p = json::object();
  const std::string summary_path = run_dir + "/summary.json";
  if (fs::is_regular_file(summary_path)) {
    json summary;
    try {
      summary = json::parse(read_text(summary_path));
    } catch (const json::exception& e) {
      throw ConfigError(summary_path, 0, std::string("not JSON: ") + e.what());
    }
    if (!summary.is_object()) throw ConfigError(summary_path, 1, "not a training summary");
    for (const char* key : {"experiment", "experiment_file", "learner", "learner_seed", "git_commit", "training_seeds",
                            "minutes_per_match", "matches_per_evaluation", "opponents", "start_team"})
      if (summary.contains(key)) p[key] = summary[key];
    // The experiment as the run copied it, its paths anchored where it was read from.
    const std::string copy = run_dir + "/experiment.xml";
    if (summary.contains("experiment_file") && summary["experiment_file"].is_string() && fs::is_regular_file(copy)) {
      // Training recorded the path as it was given, relative to where it ran: from elsewhere,
      // the shipped experiments are found where coulomb finds its data.
      std::string anchor = summary["experiment_file"].get<std::string>();
      if (!fs::path(anchor).is_absolute() && !fs::exists(anchor)) anchor = default_data_file(anchor);
      const ExperimentConfig e = parse_experiment(read_text(copy), anchor);
      if (fs::is_regular_file(e.scene)) experiment_scene = e.scene;
    }
  }
  const std::string evaluation = run_dir + "/evaluation.txt";
  if (fs::is_regular_file(evaluation)) {
    json lines = json::array();
    std::istringstream in(read_text(evaluation));
    for (std::string line; std::getline(in, line) && lines.size() < 20;) lines.push_back(line);
    p["evaluation"] = {{"file", "evaluation.txt"}, {"report", lines}};
  }
  return p;
}

}  // namespace

std::string export_bundle(const ExportOptions& o) {
  if (o.out.empty()) throw std::invalid_argument("export needs --out DIR");
  std::error_code ec;
  if (fs::exists(fs::symlink_status(o.out, ec)))
    throw std::invalid_argument(o.out + ": already exists; export writes a new folder");
  const bool from_run = fs::is_directory(o.source, ec);
  const std::string team_path = from_run ? o.source + "/params.xml" : o.source;
  if (from_run && !fs::is_regular_file(team_path)) throw ConfigError(o.source, 0, "a run folder holds params.xml; this one does not");
  const TeamFile team = load_team_file(team_path);
  // The tree must load with this θ's names, as the robot will load it: a run folder whose tree
  // file was edited since training (its locals renamed) is refused here, not on the robot.
  (void)load_tree(team.tree_path, team.theta);

  json provenance = {{"coulomb_provenance", kProvenanceFormat}, {"source", o.source}, {"team", team.name}};
  std::string scene_path = o.scene, scene_from = "--scene";
  if (from_run) {
    std::string experiment_scene;
    json run = run_provenance(o.source, experiment_scene);
    for (auto it = run.begin(); it != run.end(); ++it) provenance[it.key()] = it.value();
    if (scene_path.empty()) {
      // The scene is the robot's body: a guess would ship the wrong kinematics as trained ones.
      if (experiment_scene.empty())
        throw ConfigError(o.source, 0, "cannot find the scene this run was trained in (its experiment's scene): give --scene");
      scene_path = experiment_scene;
      scene_from = "the run's experiment";
    }
  } else if (scene_path.empty()) {
    scene_path = default_data_file("configs/scenes/msl.xml");
    scene_from = "the shipped MSL scene (no --scene given)";
  }
  (void)load_scene_config(scene_path);  // a robot must never get a scene coulomb would refuse
  provenance["scene"] = scene_path;
  provenance["scene_from"] = scene_from;

  // Built beside the target, then renamed into place: a reader sees the whole bundle or none.
  const fs::path target = fs::absolute(o.out);
  const fs::path building = target.parent_path() / (target.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::create_directories(target.parent_path());
  fs::remove_all(building, ec);
  fs::create_directory(building);
  try {
    const std::string dir = building.string();
    write_file_atomically(dir + "/team.xml", team_file_to_xml(team, "tree.xml"));
    write_file_atomically(dir + "/tree.xml", read_text(team.tree_path));
    write_file_atomically(dir + "/scene.xml", read_text(scene_path));
    // A template for each robot's own file (player, cycle, checkpoint, channels): the robots
    // copy and edit it; coulomb-robot reads it when no --config is given.
    write_file_atomically(dir + "/robot.xml", read_text(default_data_file("configs/robots/loopback.xml")));
    // And the base station's (coulomb-robot --coach): it names the team key, kept outside.
    write_file_atomically(dir + "/coach.xml", read_text(default_data_file("configs/robots/base-station.xml")));
    std::vector<std::string> files{"team.xml", "tree.xml", "scene.xml", "robot.xml", "coach.xml", "provenance.json"};
    if (provenance.contains("evaluation")) {
      write_file_atomically(dir + "/evaluation.txt", read_text(o.source + "/evaluation.txt"));
      files.push_back("evaluation.txt");
    }
    write_file_atomically(dir + "/provenance.json", provenance.dump(2, ' ', false, json::error_handler_t::replace) + "\n");
    write_manifest(dir, files);
    verify_bundle(dir);  // what the robot will check, checked before anyone can use it
    // Never over a folder that appeared since the check above (RENAME_NOREPLACE).
    if (::renameat2(AT_FDCWD, building.c_str(), AT_FDCWD, target.c_str(), RENAME_NOREPLACE) != 0)
      throw std::invalid_argument(o.out + ": cannot be created (" + std::strerror(errno) + ")");
  } catch (...) {
    fs::remove_all(building, ec);
    throw;
  }
  return "exported " + team.name + " to " + o.out + ": " + std::to_string(provenance.contains("evaluation") ? 5 : 4) +
         " files and " + kManifestName + " (manifest sha256 " + sha256_hex(read_bundle_file(o.out + "/" + kManifestName)).substr(0, 16) +
         ")\n";
}

}  // namespace coulomb
