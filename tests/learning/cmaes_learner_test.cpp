#include "coulomb/learning/cmaes_learner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coulomb/learning/experiment.h"
#include "coulomb/params/team_file.h"

namespace coulomb {
namespace {

TEST(Cmaes, ImprovesASimpleFunctionOfTheta) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  ExperimentConfig e;
  e.options = {{"population", 8}, {"sigma", 0.5}};
  e.seed = 5;
  e.include = {"psi.kick_ratio", "psi.cone_half_angle"};
  // Minimum at kick_ratio 2.5, cone 20°: far from the baseline's 1.0 and 10°.
  std::vector<int> generations;
  const FitnessFunction f = [&](const Theta& t, int generation) {
    generations.push_back(generation);
    return std::pow(t.psi(PsiParam::KickRatio) - 2.5, 2) + std::pow((t.psi(PsiParam::ConeHalfAngle) - 20.0) / 10.0, 2);
  };
  const double start = f(team.theta, 0);
  generations.clear();
  int evaluations = 0;
  const CmaesResult r = run_cmaes(e, team.theta, 30, f, {}, [&](const EvaluationRecord&, bool) { ++evaluations; });
  EXPECT_EQ(evaluations, 31 * 8);
  // The fitness is told each vector's generation: 8 of generation 0 (the first population), then 8 of each.
  ASSERT_EQ(generations.size(), 31u * 8u);
  for (std::size_t i = 0; i < generations.size(); ++i) EXPECT_EQ(generations[i], static_cast<int>(i / 8));
  EXPECT_LT(r.best_fitness, 0.01 * start);
  EXPECT_NEAR(r.best.psi(PsiParam::KickRatio), 2.5, 0.1);
  EXPECT_NEAR(r.best.psi(PsiParam::ConeHalfAngle), 20.0, 1.0);
  // Parameters it was not asked to tune stay where they were.
  EXPECT_EQ(r.best.psi(PsiParam::KickFull), team.theta.psi(PsiParam::KickFull));
}

TEST(Cmaes, ANonFiniteFitnessStopsTheRunNamingTheEvaluation) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  ExperimentConfig e;
  e.options = {{"population", 8}, {"sigma", 0.5}};
  e.include = {"psi.kick_ratio"};
  int calls = 0;
  const FitnessFunction f = [&](const Theta&, int) { return ++calls == 3 ? std::nan("") : 1.0; };
  try {
    run_cmaes(e, team.theta, 2, f, {}, {});
    FAIL();
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("evaluation 2 is not finite"), std::string::npos) << err.what();
  }
}

TEST(ThetaSearchSpace, EveryShippedExperimentTunesWhatItNames) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(COULOMB_SOURCE_DIR) + "/configs/experiments")) {
    const ExperimentConfig e = load_experiment(entry.path().string());
    const Theta theta = load_team_file(e.team).theta;
    if (e.learner == "psi-mdp") {
      // ψ's choices are no search space's (not learnable by a continuous learner): its <tune>
      // names them, and only them.
      for (std::size_t i = 0; i < theta.size(); ++i)
        EXPECT_EQ(selected(theta.info(i).name, e.include), theta.info(i).family == ParamFamily::PsiChoice) << theta.info(i).name;
      continue;
    }
    EXPECT_NO_THROW(ThetaSearchSpace(theta, e.include)) << entry.path();
  }
}

TEST(ThetaSearchSpace, SelectsLearnableNonZeroEntriesAndRespectsBounds) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  const ThetaSearchSpace space(team.theta, {"charge.GotoBall.move.*"});
  EXPECT_EQ(space.size(), 8u);  // the eight non-zero GotoBall move charges
  const Theta far = space.to_theta(std::vector<double>(space.size(), 1e6));
  for (std::size_t i : space.indices()) EXPECT_EQ(far.value(i), far.info(i).bounds.upper);
  EXPECT_THROW(ThetaSearchSpace(team.theta, {"charge.Nothing.*"}), std::invalid_argument);
  // One pattern that names nothing is a typo, even beside one that does.
  try {
    ThetaSearchSpace(team.theta, {"charge.GotoBall.move.*", "psi.kick_ratoi"});
    ADD_FAILURE() << "a pattern matching nothing was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'psi.kick_ratoi' matches no learnable"), std::string::npos) << e.what();
  }
}


TEST(Cmaes, TheLeadingCandidatesAreTheBestDistinctVectorsBestFirst) {
  std::vector<EvaluationRecord> records = {
      {0, 0, {0.0, 0.0}, -0.5}, {1, 0, {1.0, 0.0}, -1.0}, {2, 1, {0.0, 0.0}, -2.0},  // the start vector again
      {3, 1, {2.0, 0.0}, -1.0}, {4, 1, {3.0, 0.0}, 0.5},
  };
  // Record 2 repeats record 0's vector: the vector counts once, as its first record.
  EXPECT_EQ(leading_candidates(records, 3), (std::vector<std::size_t>{1, 3, 0}));
  EXPECT_EQ(leading_candidates(records, 10), (std::vector<std::size_t>{1, 3, 0, 4}));
  EXPECT_TRUE(leading_candidates(records, 0).empty());
  EXPECT_TRUE(leading_candidates({}, 3).empty());
}

}  // namespace
}  // namespace coulomb
