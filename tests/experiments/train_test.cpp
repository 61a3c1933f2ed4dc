#include "train_command.h"
#include "run_records.h"

#include "run_lock.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coulomb/core/errors.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

namespace fs = std::filesystem;
const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

class TrainTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("coulomb-train-" + std::to_string(::getpid()));
    fs::create_directories(root_);
    experiment_ = (root_ / "tiny.xml").string();
    std::ofstream(experiment_) << R"(<coulomb-experiment format="1" name="tiny">
  <learner name="cmaes" population="5" sigma="0.5" seed="3"/>
  <team file=")" << kConfigs << R"(teams/baseline.xml"/>
  <opponent file=")" << kConfigs << R"(teams/keeper-only.xml"/>
  <scene file=")" << kConfigs << R"(scenes/msl.xml"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <tune parameters="psi.kick_ratio"/>
  <matches per_evaluation="2" minutes="0.1" seed="1"/>
  <budget name="short" generations="2"/>
</coulomb-experiment>
)";
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string run(const std::string& results, const std::string& resume = "", int stop_after = -1) {
    TrainOptions o;
    o.experiment = experiment_;
    o.results = (root_ / results).string();
    o.resume = resume;
    o.stop_after = stop_after;
    return train(o);
  }
  static std::string only_run_in(const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir)) return entry.path().string();
    return "";
  }
  // A one-generation CMA-ES against the chaser in 12-second matches: `learner` is the
  // <learner> element's options beyond population, sigma and seed.
  void write_short_cmaes(const std::string& name, const std::string& learner) const {
    std::ofstream(experiment_) << R"(<coulomb-experiment format="1" name=")" << name << R"(">
  <learner name="cmaes" population="5" sigma="0.5" )" << learner << R"( seed="3"/>
  <team file=")" << kConfigs << R"(teams/baseline.xml"/>
  <opponent file=")" << kConfigs << R"(teams/chaser.xml"/>
  <scene file=")" << kConfigs << R"(scenes/msl.xml"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <tune parameters="psi.kick_ratio"/>
  <matches per_evaluation="2" minutes="0.2" seed="1"/>
  <budget name="short" generations="1"/>
</coulomb-experiment>
)";
  }
  static std::string read(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::path root_;
  std::string experiment_;
};

TEST_F(TrainTest, WritesEveryResultFile) {
  const std::string out = run("a");
  const std::string dir = only_run_in(root_ / "a");
  for (const char* file : {"experiment.xml", "metrics.csv", "checkpoint.csv", "params.xml", "summary.json"})
    EXPECT_TRUE(fs::exists(dir + "/" + file)) << file;
  std::ifstream summary(dir + "/summary.json");
  const nlohmann::json s = nlohmann::json::parse(summary);
  EXPECT_EQ(s["evaluations"], 15);  // the first population, then two generations of five
  EXPECT_EQ(s["learner"], "cmaes");
  const TeamFile tuned = load_team_file(dir + "/params.xml");
  EXPECT_EQ(tuned.theta.strategies(), load_team_file(kConfigs + "teams/baseline.xml").theta.strategies());
  // metrics: a header and one row per evaluation
  std::ifstream metrics(dir + "/metrics.csv");
  int rows = 0;
  for (std::string line; std::getline(metrics, line);) ++rows;
  EXPECT_EQ(rows, 16);
}

TEST_F(TrainTest, AResumedRunEndsWithTheSameThetaAsAnUninterruptedOne) {
  run("whole");
  const TeamFile whole = load_team_file(only_run_in(root_ / "whole") + "/params.xml");
  const std::string stopped = run("parts", "", 3);
  EXPECT_NE(stopped.find("stopped after 3 new evaluations"), std::string::npos) << stopped;
  const std::string dir = only_run_in(root_ / "parts");
  EXPECT_FALSE(fs::exists(dir + "/params.xml"));
  run("parts", dir);
  const TeamFile resumed = load_team_file(dir + "/params.xml");
  EXPECT_TRUE(resumed.theta == whole.theta);
  // Not only the end: every evaluated parameter vector and fitness is the same, bit for bit.
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string a = read(only_run_in(root_ / "whole") + "/checkpoint.csv"), b = read(dir + "/checkpoint.csv");
  EXPECT_EQ(a, b);
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 15);
}

TEST_F(TrainTest, FreshSeedsEachGenerationAndTheLeadersPlayedAgainPickTheTeamWritten) {
  write_short_cmaes("tiny-reevaluated", R"(fresh_seeds="1" reevaluate="2")");
  const std::string out = run("whole");
  EXPECT_NE(out.find("picked by re-evaluating the 2 best on 8 matches each (seeds 500001..500004)"), std::string::npos)
      << out;
  const std::string whole = only_run_in(root_ / "whole");
  const nlohmann::json s = nlohmann::json::parse(read(whole + "/summary.json"));
  EXPECT_EQ(s["evaluations"], 10);
  EXPECT_EQ(s["training_seeds"], nlohmann::json::array({1, 2}));  // one seed a generation, two generations
  const nlohmann::json& again = s["reevaluation"];
  ASSERT_EQ(again["candidates"].size(), 2u);
  EXPECT_EQ(again["matches_per_candidate"], 8);
  // The candidate written is the one that did best when played again, whatever its training luck.
  const nlohmann::json& c = again["candidates"];
  const int better = c[0]["reevaluated_goal_difference"].get<double>() >= c[1]["reevaluated_goal_difference"].get<double>() ? 0 : 1;
  EXPECT_EQ(again["picked_evaluation"], c[better]["evaluation"]);
  EXPECT_EQ(again["picked_reevaluated_goal_difference"], c[better]["reevaluated_goal_difference"]);
  EXPECT_GE(c[0]["training_goal_difference"].get<double>(), c[1]["training_goal_difference"].get<double>());
  const std::string record = read(whole + "/reevaluation.csv");
  EXPECT_EQ(std::count(record.begin(), record.end(), '\n'), 3);  // the header and the two

  // Stopped after the first re-evaluation, a bad record is refused naming its line, and the
  // resumed run writes what the uninterrupted one wrote.
  const std::string stopped = run("parts", "", 11);
  EXPECT_NE(stopped.find("stopped after 11 new evaluations"), std::string::npos) << stopped;
  const std::string dir = only_run_in(root_ / "parts");
  const std::string first = read(dir + "/reevaluation.csv");
  ASSERT_EQ(std::count(first.begin(), first.end(), '\n'), 2);
  std::ofstream(dir + "/reevaluation.csv", std::ios::app) << "7,not-a-number\n";
  try {
    run("parts", dir);
    ADD_FAILURE() << "a bad re-evaluation record was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("reevaluation.csv:3: not a re-evaluation record"), std::string::npos) << e.what();
  }
  std::ofstream(dir + "/reevaluation.csv", std::ios::trunc) << first;
  run("parts", dir);
  EXPECT_EQ(read(dir + "/reevaluation.csv"), record);
  EXPECT_TRUE(load_team_file(dir + "/params.xml").theta == load_team_file(whole + "/params.xml").theta);
}

TEST_F(TrainTest, TheLeadersAndTheStartingThetaPlayWholeMatchesAndOnlyABetterLeaderIsWritten) {
  write_short_cmaes("tiny-confirmed", R"(reevaluate="2" confirm="1")");
  const std::string out = run("whole");
  const std::string whole = only_run_in(root_ / "whole");
  const nlohmann::json s = nlohmann::json::parse(read(whole + "/summary.json"));
  const nlohmann::json& c = s["confirmation"];
  EXPECT_EQ(c["seeds"], nlohmann::json::array({600001, 600001}));
  EXPECT_EQ(c["matches_per_candidate"], 2);
  ASSERT_EQ(c["candidates"].size(), 2u);
  // Written: the leader with the best whole-match goal difference if it beat the starting θ's
  // on the same matches, else the starting θ.
  const double start = c["starting_theta_mean_goal_difference"].get<double>();
  int best = -1;
  double best_gd = start;
  for (int i = 0; i < 2; ++i)
    if (c["candidates"][i]["mean_goal_difference"].get<double>() > best_gd) {
      best = i;
      best_gd = c["candidates"][i]["mean_goal_difference"].get<double>();
    }
  const TeamFile written = load_team_file(whole + "/params.xml");
  if (best < 0) {
    EXPECT_EQ(c["written_evaluation"], -1);
    EXPECT_TRUE(c["kept_starting_theta"].get<bool>());
    EXPECT_TRUE(written.theta == load_team_file(std::string(kConfigs) + "teams/baseline.xml").theta);
    EXPECT_NE(out.find("did better than the starting θ"), std::string::npos) << out;
  } else {
    EXPECT_EQ(c["written_evaluation"], c["candidates"][best]["evaluation"]);
    EXPECT_FALSE(written.theta == load_team_file(std::string(kConfigs) + "teams/baseline.xml").theta);
    EXPECT_NE(out.find("confirmed in 2 whole matches (seeds 600001..600001)"), std::string::npos) << out;
  }
  EXPECT_EQ(s["written_evaluation"], c["written_evaluation"]);  // what params.xml holds, said once
  const std::string record = read(whole + "/confirmation.csv");
  EXPECT_EQ(record.rfind("evaluation,fitness\nstart,", 0), 0u) << record;  // the starting θ first
  EXPECT_EQ(std::count(record.begin(), record.end(), '\n'), 4);

  // Stopped inside the confirmation (10 training evaluations, 2 played again, the start), the
  // resumed run plays only what is missing and writes what the uninterrupted one wrote.
  const std::string stopped = run("parts", "", 13);
  EXPECT_NE(stopped.find("stopped after 13 new evaluations"), std::string::npos) << stopped;
  const std::string dir = only_run_in(root_ / "parts");
  const std::string first = read(dir + "/confirmation.csv");
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), 2);
  std::ofstream(dir + "/confirmation.csv", std::ios::app) << "3,-0.2";  // a row torn by a kill
  run("parts", dir);
  EXPECT_EQ(read(dir + "/confirmation.csv"), record);
  EXPECT_TRUE(load_team_file(dir + "/params.xml").theta == written.theta);
}

TEST(RunRecords, EveryNumberIsWrittenAtFullPrecision) {
  // Fitness is a mean over matches: thirds and sixths need every digit (the live metrics rows
  // once had six, the rows a resume rewrote all of them).
  EvaluationRecord r;
  r.index = 7;
  r.generation = 1;
  r.fitness = -1.0 / 3.0;
  r.z = {0.1, -2.0 / 3.0};
  EXPECT_EQ(checkpoint_row(r), "7,1,-0.3333333333333333,0.1;-0.6666666666666666\n");
  EXPECT_EQ(metrics_row(r, -5.0 / 6.0), "7,1,-0.3333333333333333,0.3333333333333333,0.8333333333333334\n");
}

TEST_F(TrainTest, AResumeAfterATornLastRowWritesTheRecordAnUninterruptedRunWrites) {
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  run("whole");
  const std::string whole = only_run_in(root_ / "whole");
  run("parts", "", 3);
  const std::string dir = only_run_in(root_ / "parts");
  // Killed in the middle of writing the third row: half of it, no newline.
  std::string checkpoint = read(dir + "/checkpoint.csv");
  ASSERT_EQ(checkpoint.back(), '\n');
  checkpoint.pop_back();
  checkpoint.erase(checkpoint.size() - (checkpoint.size() - checkpoint.find_last_of('\n')) / 2);
  std::ofstream(dir + "/checkpoint.csv", std::ios::trunc) << checkpoint;
  run("parts", dir);
  // Rows rewritten on resume and rows written live come from one writer: the same bytes.
  EXPECT_EQ(read(dir + "/checkpoint.csv"), read(whole + "/checkpoint.csv"));
  EXPECT_EQ(read(dir + "/metrics.csv"), read(whole + "/metrics.csv"));
}

TEST_F(TrainTest, AnOnlineLearnerResumesToTheSameThetaAndRecord) {
  std::ofstream(experiment_) << R"(<coulomb-experiment format="1" name="tiny-online">
  <learner name="error-correction" rate="0.05" seed="3"/>
  <team file=")" << kConfigs << R"(teams/baseline.xml"/>
  <opponent file=")" << kConfigs << R"(teams/chaser.xml"/>
  <scene file=")" << kConfigs << R"(scenes/msl.xml"/>
  <tune parameters="charge.GotoBall.*"/>
  <matches minutes="0.2" seed="1"/>
  <budget name="short" matches="3"/>
</coulomb-experiment>
)";
  run("whole");
  const std::string whole = only_run_in(root_ / "whole");
  for (const char* file : {"metrics.csv", "matches.csv", "learner-checkpoint.txt", "params.xml", "summary.json"})
    EXPECT_TRUE(fs::exists(whole + "/" + file)) << file;
  const std::string stopped = run("parts", "", 2);
  EXPECT_NE(stopped.find("stopped after 2 new training matches"), std::string::npos) << stopped;
  const std::string dir = only_run_in(root_ / "parts");
  // A run killed after writing a match's metrics but before its checkpoint: the rows go.
  std::ofstream(dir + "/metrics.csv", std::ios::app) << "999,2,1,2,3,4\n";
  run("parts", dir);
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  EXPECT_TRUE(load_team_file(dir + "/params.xml").theta == load_team_file(whole + "/params.xml").theta);
  EXPECT_EQ(read(dir + "/metrics.csv"), read(whole + "/metrics.csv"));
  EXPECT_EQ(read(dir + "/matches.csv"), read(whole + "/matches.csv"));
  const std::string matches = read(whole + "/matches.csv");
  EXPECT_EQ(std::count(matches.begin(), matches.end(), '\n'), 4);  // the header and three matches
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST_F(TrainTest, ACorruptCheckpointIsRefusedWithItsLine) {
  run("bad", "", 3);
  const std::string dir = only_run_in(root_ / "bad");
  const std::string path = dir + "/checkpoint.csv";
  std::ifstream in(path, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::size_t row = good.find('\n') + 1, comma = good.find(',', good.find(',', row) + 1);  // row 2's fitness
  auto error_after = [&](const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    try {
      run("bad", dir);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto with_fitness = [&](const std::string& v) {
    const std::size_t end = good.find(',', comma + 1);
    return good.substr(0, comma + 1) + v + good.substr(end);
  };
  EXPECT_NE(error_after("").find(":1: not a checkpoint"), std::string::npos);
  EXPECT_NE(error_after(with_fitness("0x10")).find(":2: malformed number '0x10'"), std::string::npos);
  EXPECT_NE(error_after(with_fitness("1e-400")).find(":2: malformed number '1e-400'"), std::string::npos);
  EXPECT_NE(error_after(with_fitness(std::string("1\0002", 3))).find(":2: malformed number '1\\x002'"), std::string::npos);
  EXPECT_NE(error_after(good.substr(0, row) + "0.5" + good.substr(good.find(',', row))).find(":2: '0.5' is not a count"),
            std::string::npos);
  EXPECT_EQ(error_after(good), "no error");  // the untouched checkpoint still resumes
}

TEST_F(TrainTest, ARunFolderInUseIsNotResumedASecondTime) {
  run("busy", "", 3);
  const std::string dir = only_run_in(root_ / "busy");
  {
    const RunFolderLock another_process_resuming(dir);  // flock is per open file: as another process
    try {
      run("busy", dir);
      FAIL() << "a second resume of a locked folder ran";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("another coulomb is running on this run folder"), std::string::npos) << e.what();
    }
  }
  EXPECT_NO_THROW(run("busy", dir));  // released: it resumes
  EXPECT_THROW(run("busy", (root_ / "busy" / "nosuch").string()), std::invalid_argument);
}

TEST_F(TrainTest, NoPathOrNameReachesAShell) {
  // A results folder with shell and gnuplot metacharacters: nothing runs, the plot is drawn.
  const fs::path hostile = root_ / "r$(touch PWNED)'`touch PWNED2`";
  fs::create_directories(hostile);
  TrainOptions o;
  o.experiment = experiment_;
  o.results = hostile.string();
  EXPECT_NO_THROW(train(o));
  EXPECT_FALSE(fs::exists("PWNED"));
  EXPECT_FALSE(fs::exists(root_ / "PWNED"));
  EXPECT_FALSE(fs::exists("PWNED2"));
  const std::string dir = only_run_in(hostile);
  EXPECT_TRUE(fs::exists(dir + "/learning-curve.gp"));
  EXPECT_TRUE(fs::exists(dir + "/learning-curve.svg"));  // gnuplot is one of ./dev setup's packages
}

TEST_F(TrainTest, AnExperimentNameThatIsNotOnePlainFolderNameIsRefused) {
  for (const char* name : {"x$(touch PWNED)", "../../x", "a/b", ".hidden", ""}) {
    std::string text;
    {
      std::ifstream in(experiment_);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::string bad = (root_ / "bad.xml").string();
    std::string renamed = text;
    renamed.replace(renamed.find("name=\"tiny\""), 11, std::string("name=\"") + name + "\"");
    std::ofstream(bad) << renamed;
    TrainOptions o;
    o.experiment = bad;
    o.results = (root_ / "n").string();
    try {
      train(o);
      ADD_FAILURE() << name << " was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.xml:1:"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(root_ / "n"));
  EXPECT_FALSE(fs::exists("PWNED"));
}

TEST_F(TrainTest, CandidatesScoredFromTrainingStartsAreTheSameWithAnyJobsAndAfterAResume) {
  std::ofstream(experiment_) << R"(<coulomb-experiment format="1" name="tiny-starts">
  <learner name="cmaes" population="5" sigma="0.5" fresh_seeds="1" reevaluate="1" seed="3"/>
  <team file=")" << kConfigs << R"(teams/baseline.xml"/>
  <opponent file=")" << kConfigs << R"(teams/chaser.xml"/>
  <scene file=")" << kConfigs << R"(scenes/msl.xml"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <tune parameters="charge.Support.move.VirtualPoint"/>
  <matches per_evaluation="2" minutes="0.25" seed="1"/>
  <starts count="3" horizon="2" reward="primary"/>
  <budget name="short" generations="1"/>
</coulomb-experiment>
)";
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string out = run("one");
  EXPECT_NE(out.find("best mean start advantage"), std::string::npos) << out;
  const std::string one = only_run_in(root_ / "one");
  const nlohmann::json s = nlohmann::json::parse(read(one + "/summary.json"));
  EXPECT_EQ(s["starts"]["per_origin_match"], 3);
  EXPECT_EQ(s["starts"]["reward"], "primary");
  EXPECT_TRUE(s.contains("best_mean_start_advantage"));
  EXPECT_EQ(read(one + "/metrics.csv").rfind("evaluation,generation,fitness,mean_start_advantage,best_start_advantage\n", 0), 0u);
  const std::string record = read(one + "/checkpoint.csv");
  EXPECT_EQ(std::count(record.begin(), record.end(), '\n'), 11);  // the header and 2 x 5 evaluations
  // A score is the advantage over the starting θ on the same starts: the starting θ itself
  // (the first population's mean, z = 0) scores exactly 0, and some candidate does not.
  bool torn = false;
  const std::vector<EvaluationRecord> rows = read_checkpoint(one + "/checkpoint.csv", torn);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0].fitness, 0.0);
  EXPECT_TRUE(std::any_of(rows.begin(), rows.end(), [](const EvaluationRecord& r) { return r.fitness != 0.0; }));
  // The leader replayed is written only if it beat the starting θ there; else the starting θ is.
  const nlohmann::json& again = s["reevaluation"];
  ASSERT_EQ(again["candidates"].size(), 1u);
  const double replayed = again["candidates"][0]["reevaluated_start_advantage"].get<double>();
  EXPECT_EQ(again["kept_starting_theta"], replayed <= 0.0);
  const Theta written = load_team_file(one + "/params.xml").theta;
  EXPECT_EQ(written == load_team_file(kConfigs + "teams/baseline.xml").theta, replayed <= 0.0);
  EXPECT_EQ(again["picked_evaluation"], replayed <= 0.0 ? nlohmann::json(-1) : again["candidates"][0]["evaluation"]);

  // The starts played in two worker processes, stopped and resumed: the same record and θ.
  TrainOptions o;
  o.experiment = experiment_;
  o.results = (root_ / "two").string();
  o.jobs = 2;
  o.stop_after = 4;
  train(o);
  const std::string two = only_run_in(root_ / "two");
  o.resume = two;
  o.stop_after = -1;
  train(o);
  EXPECT_EQ(read(two + "/checkpoint.csv"), record);
  EXPECT_EQ(read(two + "/reevaluation.csv"), read(one + "/reevaluation.csv"));
  EXPECT_TRUE(load_team_file(two + "/params.xml").theta == load_team_file(one + "/params.xml").theta);
  EXPECT_FALSE(fs::exists(two + "/.starts"));  // the workers' results are cleaned away
}

TEST_F(TrainTest, MoreStartsThanAMatchHoldsAreRefusedBeforeAnythingIsWritten) {
  std::ofstream(experiment_) << R"(<coulomb-experiment format="1" name="tiny-starts">
  <learner name="cmaes" population="5" seed="3"/>
  <team file=")" << kConfigs << R"(teams/baseline.xml"/>
  <opponent file=")" << kConfigs << R"(teams/chaser.xml"/>
  <scene file=")" << kConfigs << R"(scenes/msl.xml"/>
  <tune parameters="charge.Shoot.kick.OppGoal"/>
  <matches per_evaluation="2" minutes="0.1" seed="1"/>
  <starts count="100" horizon="2" reward="goals"/>
  <budget name="short" generations="1"/>
</coulomb-experiment>
)";
  TrainOptions o;
  o.experiment = experiment_;
  o.results = (root_ / "never").string();
  for (const bool checking_only : {true, false}) {
    try {
      if (checking_only) check_training_inputs(o);
      else train(o);
      ADD_FAILURE() << "100 starts were asked of a 6-second match";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("tiny.xml: <starts count=\"100\"> is more than the"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(root_ / "never"));
}

TEST(TrainingSeedSpan, NoTwoTrainingsOfASweepShareAMatchSeed) {
  ExperimentConfig e;
  e.learner = "cmaes";
  e.budget_unit = BudgetUnit::Generations;
  e.matches = 4;  // two seeds an evaluation
  e.options = {{"fresh_seeds", 0.0}, {"reevaluate", 0.0}, {"confirm", 0.0}};
  EXPECT_EQ(training_seed_span(e, 6), 2u);  // the same two seeds every generation
  e.options["reevaluate"] = 2.0;
  EXPECT_EQ(training_seed_span(e, 6), 8u);  // the leaders replayed on four times as many
  e.options["confirm"] = 10.0;
  EXPECT_EQ(training_seed_span(e, 6), 10u);  // then ten pairs of whole matches
  e.options["fresh_seeds"] = 1.0;
  EXPECT_EQ(training_seed_span(e, 6), 14u);  // a block for the first population and each generation
  e.budget_unit = BudgetUnit::Matches;
  EXPECT_EQ(training_seed_span(e, 100), 100u);  // an online learner: a seed a training match
}

TEST(TrainingSeedSpan, TheBlocksAreTheTrainingTheReevaluationAndTheConfirmationSeeds) {
  ExperimentConfig e;
  e.learner = "cmaes";
  e.budget_unit = BudgetUnit::Generations;
  e.matches = 4;
  e.training_seed = 7;
  e.options = {{"fresh_seeds", 1.0}, {"reevaluate", 2.0}, {"confirm", 3.0}};
  const TrainingSeeds s = training_seed_blocks(e, 2);
  EXPECT_EQ(s.training.first, 7u);
  EXPECT_EQ(s.training.last(), 12u);  // three blocks of two seeds: the first population, two generations
  EXPECT_EQ(s.reevaluation.first, 7u + kValidationSeedOffset);
  EXPECT_EQ(s.reevaluation.count, 8u);
  EXPECT_EQ(s.confirmation.first, 7u + kConfirmationSeedOffset);
  EXPECT_EQ(s.confirmation.last(), 9u + kConfirmationSeedOffset);
  e.options = {{"fresh_seeds", 0.0}, {"reevaluate", 0.0}, {"confirm", 0.0}};
  EXPECT_EQ(training_seed_blocks(e, 2).reevaluation.count, 0u);  // none played
  EXPECT_EQ(training_seed_blocks(e, 2).confirmation.count, 0u);
}

}  // namespace
}  // namespace coulomb
