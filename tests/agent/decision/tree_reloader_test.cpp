#include "coulomb/decision/tree_reloader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "coulomb/core/errors.h"
#include "test_world.h"

namespace coulomb {
namespace {

std::string tree_text(const char* atomic) {
  return std::string(R"(<coulomb-tree format="1" name="r">
  <strategic><strategy name="Attack"/></strategic>
  <strategy name="Attack"><local name="GotoBall"/></strategy>
  <strategy name="Defend"><local name="GotoBall"/></strategy>
  <local name="GotoBall"><atomic name=")") + atomic + R"("/></local>
</coulomb-tree>
)";
}

class TreeReloaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("coulomb-reload-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = (dir_ / "tree.xml").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void write(const std::string& text) {
    std::ofstream(path_) << text;
    // Make sure the change is visible even on coarse-mtime file systems.
    const auto t = std::filesystem::last_write_time(path_) + std::chrono::seconds(++bumps_);
    std::filesystem::last_write_time(path_, t);
  }
  AtomicDecision decide(const DecisionTree& tree) {
    TreeDecision d;
    tree.decide(ArplWorld{}, d);
    return d.atomic;
  }
  std::filesystem::path dir_;
  std::string path_;
  int bumps_{0};
  Theta theta_ = test::small_theta();
};

TEST_F(TreeReloaderTest, PicksUpAChangedFileAtTheNextPoll) {
  write(tree_text("Move"));
  TreeReloader r(path_, 1);
  EXPECT_EQ(decide(*r.load_initial(theta_)), AtomicDecision::Move);
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Unchanged);
  write(tree_text("Stop"));
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Reloaded);
  EXPECT_EQ(decide(*r.tree()), AtomicDecision::Stop);
}

TEST_F(TreeReloaderTest, ABrokenFileIsRejectedWithItsLineAndTheLastGoodTreeStays) {
  write(tree_text("Move"));
  TreeReloader r(path_, 1);
  r.load_initial(theta_);
  write(tree_text("Teleport"));
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Rejected);
  EXPECT_NE(r.last_error().find("tree.xml:5: unknown atomic decision 'Teleport'"), std::string::npos) << r.last_error();
  EXPECT_EQ(decide(*r.tree()), AtomicDecision::Move);
  write("<coulomb-tree format=\"1\" name=\"half written");
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Rejected);
  EXPECT_EQ(decide(*r.tree()), AtomicDecision::Move);
  write(tree_text("Rotate"));
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Reloaded);
  EXPECT_EQ(decide(*r.tree()), AtomicDecision::Rotate);
}

TEST_F(TreeReloaderTest, AHostilelyDeepFileIsRejectedAndTheRunningTreeStays) {
  write(tree_text("Move"));
  TreeReloader r(path_, 1);
  r.load_initial(theta_);
  std::string deep = tree_text("Move");
  deep.replace(deep.find("<local name=\"GotoBall\"/></strategy>"), std::string("<local name=\"GotoBall\"/>").size(),
               "<if test=\"" + std::string(20000, '(') + "handler" + std::string(20000, ')') + "\"><local name=\"GotoBall\"/></if>"
               "<local name=\"GotoBall\"/>");
  write(deep);
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Rejected);
  EXPECT_NE(r.last_error().find("at most 1000 characters"), std::string::npos) << r.last_error();
  EXPECT_LT(r.last_error().size(), 300u);  // one readable line, not the file echoed back
  EXPECT_EQ(decide(*r.tree()), AtomicDecision::Move);
  // And <if> inside <if>: 70 deep is past the tree's limit, 200 past tinyxml2's own.
  for (int depth : {70, 200}) {
    std::string ifs;
    for (int i = 0; i < depth; ++i) ifs += "<if test=\"handler\">";
    ifs += "<local name=\"GotoBall\"/>";
    for (int i = 0; i < depth; ++i) ifs += "</if>";
    std::string nested = tree_text("Move");
    nested.replace(nested.find("<local name=\"GotoBall\"/></strategy>"), std::string("<local name=\"GotoBall\"/>").size(),
                   ifs + "<local name=\"GotoBall\"/>");
    write(nested);
    EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Rejected) << depth;
    if (depth == 70) {
      EXPECT_NE(r.last_error().find("nested deeper than 64"), std::string::npos) << r.last_error();
    }
    EXPECT_EQ(decide(*r.tree()), AtomicDecision::Move);
  }
}

TEST_F(TreeReloaderTest, PollsOnlyEveryNCycles) {
  write(tree_text("Move"));
  TreeReloader r(path_, 3);
  r.load_initial(theta_);
  write(tree_text("Stop"));
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Unchanged);
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Unchanged);
  EXPECT_EQ(r.poll(theta_), TreeReloader::Outcome::Reloaded);
}

TEST_F(TreeReloaderTest, TheInitialTreeMustLoad) {
  write(tree_text("Teleport"));
  TreeReloader r(path_, 1);
  EXPECT_THROW(r.load_initial(theta_), ConfigError);
}

}  // namespace
}  // namespace coulomb
