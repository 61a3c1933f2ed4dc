#include "sweep_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace coulomb {
namespace {

TEST(SweepAxis, ReadsALearnerOptionAndItsValues) {
  const SweepAxis a = parse_sweep_axis("learner.rate=0.01,0.02,0.05");
  EXPECT_EQ(a.option, "rate");
  ASSERT_EQ(a.values.size(), 3u);
  EXPECT_EQ(a.values[0], 0.01);
  EXPECT_EQ(a.values[2], 0.05);
}

TEST(SweepAxis, RefusesWhatIsNoAxis) {
  for (const char* bad : {"rate=0.1", "learner.=1", "learner.rate", "learner.rate=", "learner.rate=1,,2", "learner.rate=nan",
                          "learner.rate=1,1", "learner.rate=0.1x"})
    EXPECT_THROW(parse_sweep_axis(bad), std::invalid_argument) << bad;
}

TEST(StudentT, MatchesTheTableAndApproachesTheNormal) {
  EXPECT_NEAR(student_t_95(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_95(7), 2.365, 1e-3);   // eight training seeds
  EXPECT_NEAR(student_t_95(31), 2.0395, 3e-4);  // beyond the table
  EXPECT_NEAR(student_t_95(40), 2.0211, 3e-4);
  EXPECT_NEAR(student_t_95(120), 1.9799, 3e-4);
  EXPECT_GT(student_t_95(31), student_t_95(60));
}

TEST(SweepInputs, HeldOutSeedsMissTheSeedsCmaesReplaysItsLeadersOn) {
  // The shipped CMA-ES experiment replays its leaders from seed 1 + 500000 (`reevaluate`).
  SweepOptions o;
  o.experiment = std::string(COULOMB_SOURCE_DIR) + "/configs/experiments/cmaes-vs-baseline.xml";
  o.training_seeds = 2;
  o.budget = "reference";
  o.seed = 500003;
  try {
    check_sweep_inputs(o);
    ADD_FAILURE() << "held-out seeds on the re-evaluation's were taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("overlap the trainings' re-evaluation seeds 500001.."));
  }
  o.seed = 300000;
  EXPECT_NO_THROW(check_sweep_inputs(o));
}

}  // namespace
}  // namespace coulomb
