// One full agent cycle (Gate -> Transfer -> Predict -> World Model -> Decision -> Transfer ->
// Gate, under the supervisor) for one robot seeing a realistic frame of 23 vision objects (21 world objects once goal posts merge).
// Budget (DESIGN §6): <= 20 µs median on the project's 2-core machines.
#include <benchmark/benchmark.h>

#include <memory>

#include "coulomb/gate/gate.h"
#include "coulomb/gate/synthetic_camera.h"
#include "coulomb/transfer/intranet.h"
#include "coulomb/params/team_file.h"
#include "coulomb/stack/agent_stack.h"

namespace coulomb {
namespace {

class NullOutput : public OutputChannel {
 public:
  std::string name() const override { return "null"; }
  void write(const ActuatorCommand& c) override { benchmark::DoNotOptimize(c.wheel_speeds[0]); }
};

void BM_AgentCycle(benchmark::State& state) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  auto gate = std::make_unique<Gate>();
  BoundedVector<RawDatagram, 4> coach;
  coach.push_back(encode_datagram(CoachDatagram{0, StrategyData{0}}));
  gate->add_input(std::make_unique<SyntheticCamera>(coach));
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
