#include "coulomb/learning/experiment.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& body) {
  const std::string path = (std::filesystem::temp_directory_path() / ("exp-" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path) << "<coulomb-experiment format=\"1\" name=\"x\">\n" << body << "</coulomb-experiment>\n";
  std::string what;
  try {
    load_experiment(path);
  } catch (const ConfigError& e) {
    what = e.what();
  }
  std::filesystem::remove(path);
  return what;
}

const std::string kRest = R"(  <team file="t.xml"/>
  <opponent file="o.xml"/>
  <scene file="s.xml"/>
  <tune parameters="psi.*"/>
)";

TEST(Experiment, EveryShippedExperimentLoadsWithAShortBudget) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(COULOMB_SOURCE_DIR) + "/configs/experiments")) {
    const ExperimentConfig e = load_experiment(entry.path().string());
    EXPECT_EQ(e.budgets.count("short"), 1u) << entry.path();
  }
}

TEST(Experiment, AnOnlineLearnerCountsMatchesAndFillsItsDefaults) {
  const std::string path = (std::filesystem::temp_directory_path() / ("exp-ok-" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path) << "<coulomb-experiment format=\"1\" name=\"x\">\n<learner name=\"actor-critic\" sigma=\"0.2\"/>\n" << kRest
                      << "<matches minutes=\"1\" seed=\"5\"/>\n<budget name=\"short\" matches=\"3\"/>\n</coulomb-experiment>\n";
  const ExperimentConfig e = load_experiment(path);
  std::filesystem::remove(path);
  EXPECT_EQ(e.budget_unit, BudgetUnit::Matches);
  EXPECT_EQ(e.budgets.at("short"), 3);
  EXPECT_DOUBLE_EQ(e.option("sigma"), 0.2);
  EXPECT_DOUBLE_EQ(e.option("gamma"), 0.95);
}

TEST(Experiment, BadFilesNameTheLine) {
  EXPECT_THAT(error_of("<learner name=\"genetic\"/>\n"), HasSubstr(":2: unknown learner 'genetic'"));
  EXPECT_THAT(error_of("<learner name=\"actor-critic\" rate=\"1\"/>\n"), HasSubstr(":2: <learner> has unknown attribute 'rate'"));
  EXPECT_THAT(error_of("<learner name=\"actor-critic\" gamma=\"1.5\"/>\n"), HasSubstr(":2: gamma must be in"));
  EXPECT_THAT(error_of("<learner name=\"soccer-mdp\" method=\"sarsa\"/>\n"), HasSubstr(":2: unknown method 'sarsa'"));
  EXPECT_THAT(error_of("<learner name=\"error-correction\"/>\n" + kRest + "<matches minutes=\"1\" seed=\"1\"/>\n"),
              HasSubstr("needs a <budget name=\"short\""));
  EXPECT_THAT(error_of("<learner name=\"error-correction\"/>\n" + kRest +
                       "<matches minutes=\"1\" seed=\"1\"/>\n<budget name=\"short\" generations=\"3\"/>\n"),
              HasSubstr(":8: <budget> has unknown attribute 'generations'"));
  EXPECT_THAT(error_of("<learner name=\"cmaes\"/>\n" + kRest + "<matches minutes=\"1\" seed=\"1\"/>\n<budget name=\"short\" generations=\"3\"/>\n"),
              HasSubstr(":7: CMA-ES needs per_evaluation"));
  // Confirming in whole matches means confirming the leaders that were played again.
  EXPECT_THAT(error_of("<learner name=\"cmaes\" confirm=\"2\"/>\n" + kRest +
                       "<matches per_evaluation=\"2\" minutes=\"1\" seed=\"1\"/>\n<budget name=\"short\" generations=\"3\"/>\n"),
              HasSubstr(":2: confirm plays the leaders of the re-evaluation in whole matches: it needs reevaluate"));
  // A second <team>, <scene> or <matches> would silently win over the first.
  for (const char* twice : {"<team file=\"u.xml\"/>\n", "<scene file=\"u.xml\"/>\n", "<matches minutes=\"2\" seed=\"1\"/>\n"})
    EXPECT_THAT(error_of("<learner name=\"error-correction\"/>\n" + kRest + "<matches minutes=\"1\" seed=\"1\"/>\n" + twice),
                HasSubstr(":8: <" + std::string(twice).substr(1, std::string(twice).find(' ') - 1) + "> given twice"));
}

TEST(Experiment, SeedsAreNotNegativeAndMatchesEnd) {
  const std::string learner = "<learner name=\"error-correction\"/>\n" + kRest;
  EXPECT_THAT(error_of(learner + "<matches minutes=\"1\" seed=\"-1\"/>\n"), HasSubstr(":7: seed must not be negative"));
  EXPECT_THAT(error_of("<learner name=\"actor-critic\" seed=\"-3\"/>\n"), HasSubstr(":2: seed must not be negative"));
  EXPECT_THAT(error_of(learner + "<matches minutes=\"1e308\" seed=\"1\"/>\n"), HasSubstr(":7: minutes must be in (0, 600]"));
  EXPECT_THAT(error_of(learner + "<matches minutes=\" \" seed=\"1\"/>\n"), HasSubstr(":7: 'minutes' is not a number"));
}

TEST(Experiment, CmaesCanScoreCandidatesFromTrainingStarts) {
  const std::string path = (std::filesystem::temp_directory_path() / ("exp-starts-" + std::to_string(::getpid()) + ".xml")).string();
  std::ofstream(path) << "<coulomb-experiment format=\"1\" name=\"x\">\n<learner name=\"cmaes\"/>\n" << kRest
                      << "<matches per_evaluation=\"2\" minutes=\"5\" seed=\"1\"/>\n<starts count=\"12\" horizon=\"15\" reward=\"goals\"/>\n"
                      << "<budget name=\"short\" generations=\"1\"/>\n</coulomb-experiment>\n";
  const ExperimentConfig e = load_experiment(path);
  std::filesystem::remove(path);
  EXPECT_TRUE(e.starts.enabled());
  EXPECT_EQ(e.starts.count, 12);
  EXPECT_DOUBLE_EQ(e.starts.horizon, 15.0);
  EXPECT_EQ(e.starts.reward, StartReward::Goals);
  EXPECT_DOUBLE_EQ(e.minutes, 5.0);  // the origin matches' length
}

TEST(Experiment, BadStartsNameTheLine) {
  const std::string cmaes = "<learner name=\"cmaes\"/>\n" + kRest + "<matches per_evaluation=\"2\" minutes=\"1\" seed=\"1\"/>\n";
  const std::string budget = "<budget name=\"short\" generations=\"1\"/>\n";
  EXPECT_THAT(error_of(cmaes + "<starts count=\"4\" horizon=\"10\" reward=\"xg\"/>\n" + budget),
              HasSubstr(":8: reward must be 'goals' or 'primary', got 'xg'"));
  EXPECT_THAT(error_of(cmaes + "<starts count=\"0\" horizon=\"10\" reward=\"goals\"/>\n" + budget),
              HasSubstr(":8: count must be an integer in [1, 200]"));
  EXPECT_THAT(error_of(cmaes + "<starts count=\"4\" horizon=\"0.5\" reward=\"goals\"/>\n" + budget),
              HasSubstr(":8: horizon must be in [1, 120] seconds"));
  EXPECT_THAT(error_of(cmaes + "<starts count=\"4\" horizon=\"60\" reward=\"goals\"/>\n" + budget),
              HasSubstr(":8: the horizon must be shorter than a half of the matches the starts are drawn from"));
  EXPECT_THAT(error_of("<learner name=\"cmaes\"/>\n" + kRest + "<matches per_evaluation=\"20\" minutes=\"5\" seed=\"1\"/>\n" +
                       "<starts count=\"11\" horizon=\"10\" reward=\"goals\"/>\n" + budget),
              HasSubstr(":8: at most 200 starts an evaluation (count x per_evaluation x opponents)"));
  EXPECT_THAT(error_of(cmaes + "<starts count=\"4\" horizon=\"10\" reward=\"goals\"/>\n<starts count=\"4\" horizon=\"10\" reward=\"goals\"/>\n"),
              HasSubstr(":9: <starts> given twice"));
  EXPECT_THAT(error_of("<learner name=\"actor-critic\"/>\n<starts count=\"4\" horizon=\"10\" reward=\"goals\"/>\n"),
              HasSubstr(":3: <starts> is for CMA-ES"));
}

}  // namespace
}  // namespace coulomb
