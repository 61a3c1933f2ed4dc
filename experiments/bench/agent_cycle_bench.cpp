// One full agent cycle (Gate -> Transfer -> Predict -> World Model -> Decision -> Transfer ->
// Gate, under the supervisor) for one robot seeing a realistic frame of ~25 objects.
// Budget (DESIGN §6): <= 20 µs median on the project's 2-core machines.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "coulomb/core/angle.h"
#include "coulomb/gate/gate.h"
#include "coulomb/params/team_file.h"
#include "coulomb/stack/agent_stack.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

// A camera that sees the same 25-object scene every frame, with the ball circling the robot
// and opponents drifting, so every layer does real work each cycle.
class LoopingVision : public InputChannel {
 public:
  std::string name() const override { return "looping"; }
  void read(Stamp now, RawPercepts& into) override {
    const double t = now.seconds();
    into.vision_fresh = true;
    into.encoders.fresh = true;
    into.encoders.speeds = {0.3, -0.3, 0.0};
    into.vision.push_back({VisionId::Ball, 2.5 + 0.5 * std::sin(t), normalize_deg(40.0 * t)});
    for (int i = 0; i < 4; ++i) into.vision.push_back({VisionId::TmPlayer, 3.0 + i, -150.0 + 70.0 * i});
    for (int i = 0; i < 5; ++i)
      into.vision.push_back({VisionId::OpPlayer, 2.0 + 1.5 * i + 0.2 * std::sin(t + i), -60.0 + 30.0 * i});
    into.vision.push_back({VisionId::OpGoalLeft, 7.0, 8.0});
    into.vision.push_back({VisionId::OpGoalRight, 7.0, -8.0});
    into.vision.push_back({VisionId::TmGoalLeft, 11.0, 175.0});
    into.vision.push_back({VisionId::TmGoalRight, 11.0, -175.0});
    into.vision.push_back({VisionId::TmOut, 11.0, 180.0});
    into.vision.push_back({VisionId::OpOut, 7.0, 0.0});
    into.vision.push_back({VisionId::LeftOut, 4.0, 90.0});
    into.vision.push_back({VisionId::RightOut, 8.0, -90.0});
    into.vision.push_back({VisionId::MidLine, 2.0, 180.0});
    into.vision.push_back({VisionId::Center, 2.2, 170.0});
    into.vision.push_back({VisionId::OpLeftCorner, 8.0, 30.0});
    into.vision.push_back({VisionId::OpRightCorner, 10.0, -50.0});
    into.vision.push_back({VisionId::Obstacle, 5.0, 120.0});
    if (first_) {
      into.referee.push_back(RefereeCommand::FirstHalf);
      into.referee.push_back(RefereeCommand::Start);
      first_ = false;
    }
    into.datagrams.push_back(strategy_);
  }

 private:
  bool first_{true};
  RawDatagram strategy_ = encode_datagram(CoachDatagram{0, StrategyData{0}});
};

class NullOutput : public OutputChannel {
 public:
  std::string name() const override { return "null"; }
  void write(const ActuatorCommand& c) override { benchmark::DoNotOptimize(c.wheel_speeds[0]); }
};

void BM_AgentCycle(benchmark::State& state) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  auto gate = std::make_unique<Gate>();
  gate->add_input(std::make_unique<LoopingVision>());
  gate->add_output(std::make_unique<NullOutput>());
  AgentConfig config;
  config.player_number = 2;
  AgentStack stack(config, team, std::move(gate));
  std::int64_t cycle = 0;
  std::size_t objects = 0;
  for (auto _ : state) {
    const CycleTrace& t = stack.cycle(Stamp{cycle++ * 33333});
    benchmark::DoNotOptimize(t.actuators.wheel_speeds[0]);
  }
  for (const auto& o : stack.trace().world.objects) objects += o.known();
  state.counters["objects"] = static_cast<double>(objects);
  state.counters["restarts"] = static_cast<double>(stack.events().count(EventKind::Restart));
}
BENCHMARK(BM_AgentCycle)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace coulomb

BENCHMARK_MAIN();
