#include "coulomb/stack/robot_driver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

// A camera whose driver hangs once, on its 10th read, for far longer than the watchdog allows:
// 1.5 s against a 0.3 s timeout, so that no ordinary cycle (under sanitizers, on two busy
// cores) comes near tripping it and the hang cannot slip under it.
class HangingCamera : public InputChannel {
 public:
  std::string name() const override { return "hanging"; }
  void read(Stamp, RawPercepts& into, FaultReports&) override {
    if (++reads_ == 10) std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    into.vision_fresh = true;
    into.vision.push_back({VisionId::Ball, 2.0, 0.0});
  }

 private:
  int reads_{0};
};

class CountingOutput : public OutputChannel {
 public:
  std::string name() const override { return "counting"; }
  void write(const ActuatorCommand&) override { ++writes; }
  std::atomic<int> writes{0};
};

TEST(RobotDriver, AHungLayerTripsTheWatchdogAndIsRestartedWhenItReturns) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  auto gate = std::make_unique<Gate>();
  gate->add_input(std::make_unique<HangingCamera>());
  auto output = std::make_unique<CountingOutput>();
  CountingOutput* out = output.get();
  gate->add_output(std::move(output));
  AgentConfig config;
  config.supervisor.heartbeat_timeout.fill(0.0);  // this test is about the watchdog alone
  AgentStack stack(config, team, std::move(gate));

  std::atomic<int> trips{0};
  std::atomic<int> hung_layer{-1};
  RobotDriver driver(stack, {0.01, 0.3}, [&](std::optional<LayerId> layer) {
    hung_layer = layer ? static_cast<int>(*layer) : -2;
    ++trips;
  });
  driver.start();
  // Bounded wait for the hang and a few cycles after it; the loop never waits past 8 s.
  for (int i = 0; i < 800 && (trips == 0 || driver.cycles() < 20); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  driver.stop();

  EXPECT_EQ(trips.load(), 1);
  EXPECT_EQ(driver.trips(), 1u);
  EXPECT_EQ(hung_layer.load(), static_cast<int>(LayerId::Gate));
  EXPECT_GE(driver.cycles(), 20u);
  EXPECT_EQ(stack.supervisor().restarts(LayerId::Gate), 1u);
  EXPECT_EQ(stack.supervisor().restarts(LayerId::Decision), 0u);
  EXPECT_EQ(stack.events().count(EventKind::MissedHeartbeat, LayerId::Gate), 1u);
  EXPECT_EQ(out->writes.load(), static_cast<int>(driver.cycles()));
}


// A camera that always sees the ball: a stack that cycles without fault.
class SteadyCamera : public InputChannel {
 public:
  std::string name() const override { return "steady"; }
  void read(Stamp, RawPercepts& into, FaultReports&) override {
    into.vision_fresh = true;
    into.vision.push_back({VisionId::Ball, 2.0, 0.0});
  }
};

TEST(RobotDriver, AfterEveryCycleItHandsTheStackAtRestToTheReport) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  auto gate = std::make_unique<Gate>();
  gate->add_input(std::make_unique<SteadyCamera>());
  auto output = std::make_unique<CountingOutput>();
  CountingOutput* out = output.get();
  gate->add_output(std::move(output));
  AgentStack stack(AgentConfig{}, team, std::move(gate));

  std::atomic<int> reports{0}, out_of_step{0};
  std::atomic<bool> threw{false};
  RobotDriver driver(
      stack, {0.005, 0.3}, {},
      [&](const AgentStack& s) {
        // The cycle has written its command before the report runs, and no other cycle runs beside it.
        if (out->writes.load() != reports.load() + 1) ++out_of_step;
        if (&s != &stack) ++out_of_step;
        ++reports;
        if (reports == 3 && !threw.exchange(true)) throw std::runtime_error("a telemetry socket that failed");
      });
  driver.start();
  for (int i = 0; i < 400 && driver.cycles() < 10; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  driver.stop();

  EXPECT_GE(driver.cycles(), 10u);
  EXPECT_EQ(reports.load(), static_cast<int>(driver.cycles()));
  EXPECT_EQ(out_of_step.load(), 0);
  EXPECT_EQ(driver.escaped_exceptions(), 1u);  // the report's own failure, and the loop went on
}

}  // namespace
}  // namespace coulomb
