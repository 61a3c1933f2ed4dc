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
    write("team.xml", "<coulomb-team/>\n");
    write("sub/tree.xml", "<coulomb-tree/>\n");
    write_manifest(dir(), {"team.xml", "sub/tree.xml"});
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir() const { return dir_.string(); }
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
  EXPECT_EQ(manifest(), sha256_hex("<coulomb-tree/>\n") + "  sub/tree.xml\n" + sha256_hex("<coulomb-team/>\n") + "  team.xml\n");
  EXPECT_EQ(refusal(), "accepted");
}

TEST_F(Manifest, OneChangedByteIsRefusedNamingTheFile) {
  write("team.xml", "<coulomb-team/>\r");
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
}

TEST_F(Manifest, AManifestLineThatLeavesTheBundleOrIsNotALineIsRefused) {
  const std::string digest = sha256_hex("x"), team = sha256_hex("<coulomb-team/>\n");
  for (const std::string& line : {digest + "  ../outside.xml", digest + "  /etc/passwd", digest + "  sub//tree.xml",
                                  digest + " team.xml", std::string("not a digest  team.xml"), team + "  team.xml\n" + team + "  team.xml"}) {
    write(kManifestName, line + "\n");
    EXPECT_NE(refusal().find(std::string(kManifestName) + ":"), std::string::npos) << line;
  }
  write(kManifestName, "");
  EXPECT_NE(refusal().find("lists no file"), std::string::npos);
}

TEST_F(Manifest, WritingRefusesAPathOutsideTheBundle) {
  EXPECT_THROW(write_manifest(dir(), {"../team.xml"}), std::invalid_argument);
  EXPECT_THROW(write_manifest(dir(), {kManifestName}), std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
