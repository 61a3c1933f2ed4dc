#include "coulomb/bundle/manifest.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {
namespace fs = std::filesystem;

// A bundle of two files and its manifest, in a fresh folder per test.
class Manifest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("coulomb-bundle-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
    write("team.xml", team_text("sub/tree.xml"));
    write("sub/tree.xml", "<coulomb-tree/>\n");
    write_manifest(dir(), {"team.xml", "sub/tree.xml"});
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }
  // The shipped baseline team, playing the tree at `tree`.
  static std::string team_text(const std::string& tree) {
    std::ifstream in(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string shipped = "<tree file=\"../trees/baseline.xml\"/>";
    text.replace(text.find(shipped), shipped.size(), "<tree file=\"" + tree + "\"/>");
    return text;
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name, std::ios::binary) << text; }
  std::string manifest() const {
    std::ifstream in(dir_ / kManifestName);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  // The ConfigError verify_bundle throws: "file[:line]: message".
  std::string refusal() const {
    try {
      verify_bundle(dir());
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "accepted";
  }
  fs::path dir_;
};

TEST(Sha256, MatchesTheStandardTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_F(Manifest, ListsEveryFileSortedInSha256sumsFormat) {
  EXPECT_EQ(manifest(), sha256_hex("<coulomb-tree/>\n") + "  sub/tree.xml\n" + sha256_hex(team_text("sub/tree.xml")) + "  team.xml\n");
  EXPECT_EQ(refusal(), "accepted");
}

TEST_F(Manifest, OneChangedByteIsRefusedNamingTheFile) {
  write("team.xml", team_text("sub/tree.xml") + " ");
  EXPECT_EQ(refusal(), dir() + "/" + kManifestName + ":2: 'team.xml' was changed since export");
}

TEST_F(Manifest, AMissingFileAnExtraFileOrALinkIsRefused) {
  fs::remove(dir_ / "sub/tree.xml");
  EXPECT_EQ(refusal(), dir() + "/" + kManifestName + ":1: 'sub/tree.xml': missing from the bundle");
  SetUp();
  write("extra.xml", "<x/>");
  EXPECT_EQ(refusal(), dir() + "/extra.xml: is in the bundle but not in its manifest");
  SetUp();
  fs::remove(dir_ / "team.xml");
  fs::create_symlink("/etc/hostname", dir_ / "team.xml");
  EXPECT_NE(refusal().find("'team.xml': not a regular file"), std::string::npos);
  SetUp();
  // An unlisted link to a listed file is still a file the manifest does not vouch for.
  fs::create_symlink("team.xml", dir_ / "alias.xml");
  EXPECT_EQ(refusal(), dir() + "/alias.xml: is a link; a bundle holds files only");
}

TEST_F(Manifest, ATeamWhoseTreeLiesOutsideTheBundleIsRefused) {
  for (const std::string& tree : {std::string("../outside.xml"), std::string(COULOMB_SOURCE_DIR) + "/configs/trees/baseline.xml"}) {
    write("team.xml", team_text(tree));
    write_manifest(dir(), {"team.xml", "sub/tree.xml"});
    EXPECT_NE(refusal().find("team.xml: its tree '"), std::string::npos) << tree;
  }
  fs::remove(dir_ / "team.xml");
  write_manifest(dir(), {"sub/tree.xml"});
  EXPECT_NE(refusal().find("the bundle has no team.xml"), std::string::npos);
}

TEST_F(Manifest, AManifestLineThatLeavesTheBundleOrIsNotALineIsRefused) {
  // The files these lines name exist with the digest given: only the path rule refuses them.
  const fs::path outside_file = dir_.parent_path() / (dir_.filename().string() + "-outside.xml");
  std::ofstream(outside_file) << "x";
  const std::string outside = sha256_hex("x"), tree = sha256_hex("<coulomb-tree/>\n");
  for (const std::string& line : {outside + "  ../" + outside_file.filename().string(), outside + "  " + outside_file.string(),
                                  tree + "  sub//tree.xml", tree + "  ./sub/tree.xml"}) {
    write(kManifestName, line + "\n");
    EXPECT_NE(refusal().find("is not a path inside the bundle"), std::string::npos) << line;
  }
  fs::remove(outside_file);
  const std::string team = sha256_hex(team_text("sub/tree.xml"));
  for (const std::string& line : {tree + " sub/tree.xml", std::string("not a digest  team.xml")}) {
    write(kManifestName, line + "\n");
    EXPECT_NE(refusal().find("not a manifest line"), std::string::npos) << line;
  }
  write(kManifestName, team + "  team.xml\n" + team + "  team.xml\n");
  EXPECT_NE(refusal().find("listed twice"), std::string::npos);
  write(kManifestName, "");
  EXPECT_NE(refusal().find("lists no file"), std::string::npos);
}

TEST_F(Manifest, WritingRefusesAPathOutsideTheBundle) {
  EXPECT_THROW(write_manifest(dir(), {"../team.xml"}), std::invalid_argument);
  EXPECT_THROW(write_manifest(dir(), {kManifestName}), std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
