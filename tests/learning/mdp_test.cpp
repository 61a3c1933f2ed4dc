#include "coulomb/learning/mdp.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

using ::testing::HasSubstr;

const std::string kConfigs = std::string(COULOMB_SOURCE_DIR) + "/configs/";

std::string error_of(const std::string& body) {
  try {
    parse_mdp("<coulomb-mdp format=\"1\" name=\"m\">\n<state name=\"a\"/>\n<state name=\"end\" terminal=\"true\"/>\n"
              "<action name=\"go\"/>\n" + body + "\n</coulomb-mdp>",
              "m.xml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(FiniteMdp, ReadsStatesActionsAndTransitions) {
  const FiniteMdp m = load_mdp(kConfigs + "mdps/corridor.xml");
  EXPECT_EQ(m.state_count(), 4);
  EXPECT_EQ(m.action_count(), 2);
  EXPECT_TRUE(m.terminal[3]);
  EXPECT_DOUBLE_EQ(m.gamma, 0.9);
  EXPECT_NEAR(m.expected_reward(2, 0), 0.8 * 10 - 0.2, 1e-12);
  EXPECT_FALSE(m.available(3, 0));
}

TEST(FiniteMdp, BadFilesNameFileAndLine) {
  EXPECT_THAT(error_of("<transition from=\"a\" action=\"go\" to=\"end\" probability=\"0.7\"/>"),
              HasSubstr("m.xml:5: probabilities of 'go' in state 'a' sum to 0.700000, not 1"));
  EXPECT_THAT(error_of("<transition from=\"b\" action=\"go\" to=\"end\" probability=\"1\"/>"), HasSubstr("m.xml:5: unknown state 'b'"));
  EXPECT_THAT(error_of("<transition from=\"a\" action=\"jump\" to=\"end\" probability=\"1\"/>"),
              HasSubstr("m.xml:5: unknown action 'jump'"));
  EXPECT_THAT(error_of("<transition from=\"a\" action=\"go\" to=\"end\" probability=\"1.5\"/>"),
              HasSubstr("m.xml:5: probability must lie in [0, 1]"));
  EXPECT_THAT(error_of("<transition from=\"end\" action=\"go\" to=\"a\" probability=\"1\"/>"), HasSubstr("is terminal"));
  EXPECT_THAT(error_of(""), HasSubstr("non-terminal state 'a' has no action"));
  EXPECT_THAT(error_of("<transition from=\"a\" action=\"go\" to=\"end\"/>"), HasSubstr("missing attribute 'probability'"));
  EXPECT_THAT(error_of("<reward/>"), HasSubstr("m.xml:5: unknown element <reward>"));
}

TEST(Policy, ReadsChoicesAndKeepsUnlistedStatesUniform) {
  const FiniteMdp m = load_mdp(kConfigs + "mdps/corridor.xml");
  const StochasticPolicy pi = parse_policy(
      "<coulomb-policy format=\"1\"><choose state=\"s0\" action=\"stay\"/>"
      "<choose state=\"s1\" action=\"forward\" probability=\"0.25\"/><choose state=\"s1\" action=\"stay\" probability=\"0.75\"/>"
      "</coulomb-policy>",
      "p.xml", m);
  EXPECT_EQ(pi[0], (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(pi[1], (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(pi[2], (std::vector<double>{0.5, 0.5}));
  EXPECT_THROW(parse_policy("<coulomb-policy format=\"1\"><choose state=\"s0\" action=\"stay\" probability=\"0.5\"/></coulomb-policy>",
                            "p.xml", m),
               ConfigError);
}

}  // namespace
}  // namespace coulomb
