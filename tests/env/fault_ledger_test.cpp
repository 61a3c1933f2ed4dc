#include "coulomb/env/fault_ledger.h"

#include <gtest/gtest.h>

#include "env_fixtures.h"

namespace coulomb {
namespace {

MatchConfig faulty_match() {
  MatchConfig c;
  c.scene = test::msl();
  c.home = load_team_file(test::kConfigs + "teams/baseline.xml");
  c.away = load_team_file(test::kConfigs + "teams/baseline.xml");
  c.seed = 2;
  c.minutes = 0.5;
  c.faults = {parse_fault("camera-loss:m2:10-13"), parse_fault("exception:c3:Predict:12-13"),
              parse_fault("power-failure:m4:5-8"), parse_fault("exception:all:Decision:20-21")};
  return c;
}

const FaultOutcome& outcome(const FaultLedger& l, FaultType type, int robot, LayerId layer = LayerId::Decision) {
  for (const FaultOutcome& o : l.outcomes())
    if (o.window.type == type && o.window.robot == robot && (type != FaultType::LayerException || o.window.layer == layer)) return o;
  throw std::logic_error("no such outcome");
}

TEST(FaultLedger, FollowsEachInjectedFaultToItsRecoveryAndCountsEveryEventOnce) {
  const MatchConfig c = faulty_match();
  Match m(c);
  FaultLedger ledger(c);
  while (m.step()) ledger.observe(m);
  ASSERT_EQ(ledger.outcomes().size(), 3u + kRobots);  // a window on all robots: one outcome each

  const FaultOutcome& camera = outcome(ledger, FaultType::CameraLoss, 1);
  EXPECT_TRUE(camera.detected);
  EXPECT_TRUE(camera.recovered);
  EXPECT_GE(camera.restarts_by_layer[static_cast<std::size_t>(LayerId::Gate)], 1u);  // the dead camera's gate
  EXPECT_EQ(camera.restarts_by_layer[static_cast<std::size_t>(LayerId::Decision)], 0u);

  const FaultOutcome& predict = outcome(ledger, FaultType::LayerException, 7, LayerId::Predict);
  EXPECT_TRUE(predict.detected);
  EXPECT_TRUE(predict.recovered);
  EXPECT_GE(predict.restarts_by_layer[static_cast<std::size_t>(LayerId::Predict)], 1u);
  EXPECT_LT(predict.recovery_cycles, 30);

  const FaultOutcome& power = outcome(ledger, FaultType::PowerFailure, 3);
  EXPECT_TRUE(power.detected);  // it booted from its checkpoint
  EXPECT_EQ(power.events, 1u);
  EXPECT_TRUE(power.recovered);
  EXPECT_GE(power.recovery_cycles, 0);
  EXPECT_LT(power.recovery_cycles, 30);

  for (int r = 0; r < kRobots; ++r) {
    const FaultOutcome& decision = outcome(ledger, FaultType::LayerException, r, LayerId::Decision);
    EXPECT_EQ(decision.window.from, 20.0);
    EXPECT_TRUE(decision.detected) << r;
    EXPECT_TRUE(decision.recovered) << r;
  }

  // Every event is counted once: in an outcome's window, or in the background.
  std::size_t per_minute = 0, attributed = 0, background = 0;
  for (const auto& minute : ledger.per_minute())
    for (const std::size_t n : minute) per_minute += n;
  for (const std::size_t n : ledger.background()) background += n;
  for (const FaultOutcome& o : ledger.outcomes()) {
    attributed += o.events_in_window;
    // A power failure is answered by the rebooted stack's restore, which no minute counts.
    if (o.window.type != FaultType::PowerFailure) {
      EXPECT_LE(o.events, o.events_in_window);
    }
  }
  EXPECT_EQ(per_minute, attributed + background);  // the windows do not overlap on one robot
  const MatchResult r = m.result();
  std::size_t faults = 0;
  for (const auto& minute : ledger.per_minute()) faults += minute[static_cast<std::size_t>(LedgerCount::Faults)];
  EXPECT_EQ(faults, r.teams[0].faults + r.teams[1].faults);
}

}  // namespace
}  // namespace coulomb
