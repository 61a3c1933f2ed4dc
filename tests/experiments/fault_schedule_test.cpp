#include "fault_schedule.h"

#include <gtest/gtest.h>

#include <map>

namespace coulomb {
namespace {

TEST(FaultSchedule, EachTeamMeetsEveryKindOfFaultOnceOrTwiceApartAndInsideTheMatch) {
  const std::vector<FaultWindow> a = competition_faults(7, 600.0);
  ASSERT_EQ(a.size(), 2u * (2 + 2 + 1 + 1 + kLayerCount));
  std::map<std::pair<int, FaultType>, int> per_team;
  std::map<std::pair<int, LayerId>, int> exceptions;
  for (const FaultWindow& w : a) {
    ASSERT_GE(w.robot, 0);
    ASSERT_LT(w.robot, kRobots);
    EXPECT_GE(w.from, 20.0);
    EXPECT_LE(w.to, 580.0);
    EXPECT_GT(w.to, w.from);
    ++per_team[{team_of(w.robot), w.type}];
    if (w.type == FaultType::LayerException) ++exceptions[{team_of(w.robot), w.layer}];
    for (const FaultWindow& v : a)  // one robot's windows a second apart at least
      if (&v != &w && v.robot == w.robot) EXPECT_TRUE(v.from >= w.to + 1.0 || w.from >= v.to + 1.0);
  }
  for (int team = 0; team < 2; ++team) {
    EXPECT_EQ((per_team[{team, FaultType::CameraLoss}]), 2);
    EXPECT_EQ((per_team[{team, FaultType::CorruptVision}]), 2);
    EXPECT_EQ((per_team[{team, FaultType::MotorFault}]), 1);
    EXPECT_EQ((per_team[{team, FaultType::IntranetLoss}]), 1);
    for (int l = 0; l < kLayerCount; ++l) EXPECT_EQ((exceptions[{team, static_cast<LayerId>(l)}]), 1);
  }
}

TEST(FaultSchedule, OneSeedGivesOneScheduleAndItsTextReadsBackExactly) {
  const std::vector<FaultWindow> a = competition_faults(7, 600.0), b = competition_faults(7, 600.0), c = competition_faults(8, 600.0);
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(fault_text(a[i]), fault_text(b[i]));
    differs = differs || fault_text(a[i]) != fault_text(c[i]);
    const FaultWindow back = parse_fault(fault_text(a[i]));
    EXPECT_EQ(back.type, a[i].type);
    EXPECT_EQ(back.robot, a[i].robot);
    EXPECT_EQ(back.from, a[i].from);
    EXPECT_EQ(back.to, a[i].to);
    if (a[i].type == FaultType::LayerException) EXPECT_EQ(back.layer, a[i].layer);
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(fault_text(parse_fault("power-failure:c2:1.5-3")), "power-failure:c2:1.5-3");
  EXPECT_THROW(competition_faults(1, 30.0), std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
