#include "export_command.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coulomb/bundle/manifest.h"
#include "coulomb/stack/robot_config.h"
#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {
namespace fs = std::filesystem;

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("coulomb-export-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  static std::string source(const std::string& relative) { return std::string(COULOMB_SOURCE_DIR) + "/" + relative; }
  fs::path root_;
};

// A run folder as `coulomb train` leaves it: the trained team pointing at the shipped tree,
// the training summary, the experiment's copy and an evaluation (a CMA-ES run of the earlier
// game, kept in tests/experiments/data/ as a fixture).
std::string make_run_folder(const fs::path& dir) {
  fs::create_directories(dir);
  const std::string reference = std::string(COULOMB_SOURCE_DIR) + "/tests/experiments/data/cmaes-vs-baseline/";
  for (const char* file : {"summary.json", "experiment.xml", "evaluation.txt"}) fs::copy_file(reference + file, dir / file);
  TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  team.name = "trained";
  write_team_file((dir / "params.xml").string(), team, std::string(COULOMB_SOURCE_DIR) + "/configs/trees/baseline.xml");
  return dir.string();
}

TEST_F(Export, ARunFolderBecomesAVerifiedBundleThatNeedsNothingOutsideIt) {
  const std::string bundle = (root_ / "robot").string();
  const std::string run = make_run_folder(root_ / "run");
  export_bundle({run, bundle, ""});
  EXPECT_NO_THROW(verify_bundle(bundle));
  // Moved elsewhere, the team still finds its tree: inside the bundle.
  const fs::path moved = root_ / "elsewhere" / "robot";
  fs::create_directories(moved.parent_path());
  fs::rename(bundle, moved);
  const TeamFile team = load_team_file((moved / "team.xml").string());
  EXPECT_EQ(fs::path(team.tree_path).parent_path(), moved);
  EXPECT_NO_THROW(verify_bundle(moved.string()));
  // The robot file template loads, and keeps no checkpoint inside the bundle.
  const RobotConfig robot = load_robot_config((moved / "robot.xml").string(), ChannelRegistry::with_builtin_channels());
  EXPECT_EQ(robot.checkpoint_path, "");
  const TeamFile trained = load_team_file(run + "/params.xml");
  for (std::size_t i = 0; i < trained.theta.size(); ++i) EXPECT_EQ(team.theta.value(i), trained.theta.value(i)) << i;

  std::ifstream in(moved / "provenance.json");
  const nlohmann::json p = nlohmann::json::parse(in);
  EXPECT_EQ(p["learner"], "cmaes");
  EXPECT_EQ(p["scene_from"], "the run's experiment");
  EXPECT_TRUE(p["git_commit"].is_string());
  EXPECT_TRUE(p["training_seeds"].is_array());
  EXPECT_NE(p["evaluation"]["report"][2].get<std::string>().find("95% bootstrap interval"), std::string::npos);
}

TEST_F(Export, ARunWhoseTrainingSceneCannotBeFoundNeedsTheSceneNamed) {
  const std::string run = make_run_folder(root_ / "run");
  fs::remove(root_ / "run" / "experiment.xml");
  EXPECT_THROW(export_bundle({run, (root_ / "robot").string(), ""}), ConfigError);
  EXPECT_FALSE(fs::exists(root_ / "robot"));
  export_bundle({run, (root_ / "robot").string(), source("configs/scenes/msl.xml")});
  std::ifstream in(root_ / "robot" / "provenance.json");
  EXPECT_EQ(nlohmann::json::parse(in)["scene_from"], "--scene");
}

TEST_F(Export, AnExistingFolderIsNeverWrittenInto) {
  const std::string bundle = (root_ / "robot").string();
  fs::create_directories(bundle);
  EXPECT_THROW(export_bundle({source("configs/teams/baseline.xml"), bundle, ""}), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(bundle));
}

TEST_F(Export, ABadTeamLeavesNothingBehind) {
  std::ofstream(root_ / "bad.xml") << "<coulomb-team format=\"1\" name=\"x\"><tree file=\"missing.xml\"/></coulomb-team>\n";
  EXPECT_THROW(export_bundle({(root_ / "bad.xml").string(), (root_ / "robot").string(), ""}), ConfigError);
  for (const auto& entry : fs::directory_iterator(root_)) EXPECT_EQ(entry.path().filename(), "bad.xml");
}

TEST_F(Export, ATreeThatNoLongerFitsTheTrainedThetaIsRefused) {
  // The fixture run was trained before the tree gained the Clear decision: its θ does
  // not name it, so the robot could not load the shipped tree with it.
  try {
    export_bundle({source("tests/experiments/data/cmaes-vs-baseline"), (root_ / "robot").string(), ""});
    ADD_FAILURE() << "exported a team whose tree does not load";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown local decision 'Clear'"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(root_));
}

}  // namespace
}  // namespace coulomb
