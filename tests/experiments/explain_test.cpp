#include "explain.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

TEST(Explain, EveryShippedSnapshotGivesValidJsonWithEveryField) {
  int snapshots = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kConfigs + "snapshots")) {
    ++snapshots;
    const std::string out = explain({kConfigs + "teams/baseline.xml", entry.path().string(), true});
    const nlohmann::json doc = nlohmann::json::parse(out);
    for (const char* key : {"objects", "tree_path", "decision", "charges", "fields", "psi", "motion", "wheel_speeds", "faults"})
      EXPECT_TRUE(doc.contains(key)) << entry.path() << " lacks " << key;
    ASSERT_FALSE(doc["objects"].empty());
    EXPECT_TRUE(doc["objects"][0].contains("fuzzy"));
    EXPECT_FALSE(doc["tree_path"].empty());
    for (const char* type : {"move", "kick"}) {
      const auto& f = doc["fields"][type];
      // The per-object terms add up to the field vector.
      double x = 0, y = 0;
      for (const auto& term : f["terms"]) {
        x += term["force"][0].get<double>();
        y += term["force"][1].get<double>();
      }
      EXPECT_NEAR(x, f["vector"][0].get<double>(), 1e-9);
      EXPECT_NEAR(y, f["vector"][1].get<double>(), 1e-9);
    }
    EXPECT_EQ(doc["wheel_speeds"]["target"].size(), 3u);
    EXPECT_EQ(doc["motion"]["atomic"], doc["decision"]["atomic"]);
  }
  EXPECT_GE(snapshots, 4);
}

TEST(Explain, TextReportShowsThePathAndTheFields) {
  const std::string out = explain({kConfigs + "teams/baseline.xml", kConfigs + "snapshots/ball-held-shot.xml", false});
  EXPECT_NE(out.find("local Shoot"), std::string::npos);
  EXPECT_NE(out.find("F_kick"), std::string::npos);
  EXPECT_NE(out.find("ψ: F_T = F_kick"), std::string::npos);
}

TEST(Explain, ABrokenTeamFileIsAConfigError) {
  EXPECT_THROW(explain({kConfigs + "snapshots/ball-held-shot.xml", kConfigs + "snapshots/ball-held-shot.xml", false}),
               ConfigError);
}

}  // namespace
}  // namespace coulomb
