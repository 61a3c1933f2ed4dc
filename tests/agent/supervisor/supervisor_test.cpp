#include "coulomb/supervisor/supervisor.h"

#include "coulomb/protocol/names.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace coulomb {
namespace {

class SupervisorTest : public ::testing::Test {
 protected:
  SupervisorTest() {
    config_.max_restarts = 3;
    config_.restart_window = 10.0;
    config_.heartbeat_timeout = {0.5, 0.0, 0.0, 0.0, 0.0};
    make();
  }
  void make() {
    supervisor_ = std::make_unique<Supervisor>(config_, log_);
    for (int i = 0; i < kLayerCount; ++i) {
      const auto layer = static_cast<LayerId>(i);
      std::vector<LayerId> dependants;
      if (layer == LayerId::Transfer) dependants = {LayerId::Predict};
      supervisor_->add_layer(layer, [this, i] { ++restarted_[i]; }, dependants);
    }
    supervisor_->set_stack_restart([this] { ++stack_restarts_; });
  }
  void at(double t) { supervisor_->begin_cycle(cycle_++, Stamp::from_seconds(t)); }
  bool fail(LayerId layer) {
    return supervisor_->run(layer, [] { throw std::runtime_error("driver lost"); });
  }
  int restarted(LayerId l) const { return restarted_[static_cast<int>(l)]; }

  SupervisorConfig config_;
  EventLog log_;
  std::unique_ptr<Supervisor> supervisor_;
  std::array<int, kLayerCount> restarted_{};
  int stack_restarts_{0};
  std::int64_t cycle_{0};
};

TEST_F(SupervisorTest, AnExceptionRestartsOnlyTheLayerThatThrew) {
  at(0.0);
  EXPECT_FALSE(fail(LayerId::Decision));
  EXPECT_TRUE(supervisor_->run(LayerId::WorldModel, [] {}));
  EXPECT_EQ(restarted(LayerId::Decision), 1);
  for (LayerId other : {LayerId::Gate, LayerId::Transfer, LayerId::Predict, LayerId::WorldModel})
    EXPECT_EQ(restarted(other), 0) << to_string(other);
  EXPECT_EQ(log_.count(EventKind::Exception, LayerId::Decision), 1u);
  EXPECT_EQ(log_.count(EventKind::Restart, LayerId::Decision), 1u);
  EXPECT_EQ(log_.events().front().detail, "driver lost");
}

TEST_F(SupervisorTest, DependantsRestartWithTheLayerTheyDependOn) {
  at(0.0);
  fail(LayerId::Transfer);
  EXPECT_EQ(restarted(LayerId::Transfer), 1);
  EXPECT_EQ(restarted(LayerId::Predict), 1);
  EXPECT_EQ(restarted(LayerId::Gate), 0);
  EXPECT_EQ(restarted(LayerId::WorldModel), 0);
}

TEST_F(SupervisorTest, EscalatesExactlyPastNRestartsWithinT) {
  // N = 3 restarts within 10 s are tolerated ...
  for (int i = 0; i < 3; ++i) {
    at(i * 2.0);
    fail(LayerId::Gate);
  }
  EXPECT_EQ(stack_restarts_, 0);
  EXPECT_EQ(supervisor_->escalations(), 0u);
  // ... the fourth within the window restarts the whole stack.
  at(7.0);
  fail(LayerId::Gate);
  EXPECT_EQ(stack_restarts_, 1);
  EXPECT_EQ(supervisor_->escalations(), 1u);
  EXPECT_EQ(log_.count(EventKind::Escalation), 1u);
}

TEST_F(SupervisorTest, RestartsOutsideTheWindowDoNotEscalate) {
  for (int i = 0; i < 8; ++i) {
    at(i * 4.0);  // at most 3 restarts in any 10 s
    fail(LayerId::Gate);
  }
  EXPECT_EQ(stack_restarts_, 0);
  EXPECT_EQ(restarted(LayerId::Gate), 8);
}

TEST_F(SupervisorTest, AMissedHeartbeatRestartsTheSilentLayer) {
  at(0.0);
  supervisor_->beat(LayerId::Gate);
  supervisor_->end_cycle();
  at(0.4);
  supervisor_->end_cycle();
  EXPECT_EQ(restarted(LayerId::Gate), 0);
  at(0.6);
  supervisor_->end_cycle();
  EXPECT_EQ(restarted(LayerId::Gate), 1);
  EXPECT_EQ(log_.count(EventKind::MissedHeartbeat, LayerId::Gate), 1u);
  at(0.8);  // a restart grants a fresh timeout
  supervisor_->end_cycle();
  EXPECT_EQ(restarted(LayerId::Gate), 1);
  at(1.2);  // still silent: the next try waits twice as long (1.0 s after the restart)
  supervisor_->end_cycle();
  EXPECT_EQ(restarted(LayerId::Gate), 1);
  at(1.7);
  supervisor_->end_cycle();
  EXPECT_EQ(restarted(LayerId::Gate), 2);
  supervisor_->beat(LayerId::Gate);  // back: the wait resets
  at(2.3);
  supervisor_->end_cycle();
  EXPECT_EQ(restarted(LayerId::Gate), 3);
}

TEST_F(SupervisorTest, AFloodOfFaultsFromAChannelRestartsTheLayerBehindIt) {
  config_.fault_limit = 5;
  config_.fault_window = 1.0;
  make();
  at(0.0);
  FaultReports faults;
  for (int i = 0; i < 5; ++i) faults.push_back({Stamp{}, LayerId::Predict, Channel::Vision, FaultKind::PredictionDiscrepancy});
  supervisor_->report(faults);
  EXPECT_EQ(restarted(LayerId::Gate), 0);
  faults.clear();
  faults.push_back({Stamp{}, LayerId::Transfer, Channel::Vision, FaultKind::NotANumber});
  supervisor_->report(faults);
  EXPECT_EQ(restarted(LayerId::Gate), 1);
  EXPECT_EQ(log_.count(EventKind::Fault), 6u);
  // Corrupt commands come from the Decision layer.
  faults.clear();
  for (int i = 0; i < 6; ++i) faults.push_back({Stamp{}, LayerId::Transfer, Channel::Motors, FaultKind::CorruptCommand});
  supervisor_->report(faults);
  EXPECT_EQ(restarted(LayerId::Decision), 1);
}

TEST_F(SupervisorTest, AFloodOnTheTeamIntranetIsLoggedButRestartsNothing) {
  config_.fault_limit = 5;
  make();
  at(0.0);
  FaultReports faults;
  for (int i = 0; i < 40; ++i) faults.push_back({Stamp{}, LayerId::Gate, Channel::Intranet, FaultKind::CorruptDatagram});
  supervisor_->report(faults);  // forged datagrams from anyone who reaches the port
  EXPECT_EQ(restarted(LayerId::Gate), 0);
  EXPECT_EQ(restarted(LayerId::Transfer), 0);
  EXPECT_EQ(log_.count(EventKind::Fault), 40u);
}

TEST(EventLog, KeepsTheNewestEventsAndCountsAll) {
  EventLog log(2);
  for (int i = 0; i < 5; ++i) log.record({i, Stamp{}, EventKind::Restart, LayerId::Gate, Channel::None, FaultKind::Exception, -1, 0.0, ""});
  EXPECT_EQ(log.events().size(), 2u);
  EXPECT_EQ(log.events().front().cycle, 3);
  EXPECT_EQ(log.count(EventKind::Restart), 5u);
  const std::string line = EventLog::to_json_line({7, Stamp::from_seconds(1.5), EventKind::Fault, LayerId::Predict,
                                                   Channel::Vision, FaultKind::PredictionDiscrepancy, 3, 2.5, "a \"b\""});
  EXPECT_EQ(line,
            "{\"cycle\":7,\"t\":1.500000,\"event\":\"Fault\",\"layer\":\"Predict\",\"channel\":\"Vision\","
            "\"fault\":\"PredictionDiscrepancy\",\"slot\":3,\"value\":2.5,\"detail\":\"a \\\"b\\\"\"}");
}

}  // namespace
}  // namespace coulomb
