// DESIGN §7: no allocation in the per-cycle path after start-up. This binary counts every
// operator new, so it lives apart from the other stack tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

#include "coulomb/gate/gate.h"
#include "coulomb/protocol/names.h"
#include "coulomb/stack/agent_stack.h"
#include "coulomb/gate/synthetic_camera.h"
#include "coulomb/transfer/intranet.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace coulomb {
namespace {

class Sink : public OutputChannel {
 public:
  std::string name() const override { return "sink"; }
  void write(const ActuatorCommand& c) override { last = c; }
  ActuatorCommand last;
};

// Under every world model: the absolute localizers run in the cycle too.
class AgentStackAllocations : public ::testing::TestWithParam<Localization> {};

TEST_P(AgentStackAllocations, SteadyStateCyclesAllocateNothing) {
  const TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  auto gate = std::make_unique<Gate>();
  BoundedVector<RawDatagram, 4> coach;
  coach.push_back(encode_datagram(CoachDatagram{0, StrategyData{0}}));
  gate->add_input(std::make_unique<SyntheticCamera>(coach));
  gate->add_output(std::make_unique<Sink>());
  AgentConfig config;
  config.supervisor.checkpoint_interval = 1e9;  // checkpoints write text: keep them out of the window
  config.tree_poll_cycles = 5;                  // tree polling (a stat) is inside the window
  config.localization = GetParam();
  AgentStack stack(config, team, std::move(gate));
  std::int64_t cycle = 0;
  for (; cycle < 100; ++cycle) stack.cycle(Stamp{cycle * 33333});
  const long before = g_allocations.load();
  for (; cycle < 400; ++cycle) stack.cycle(Stamp{cycle * 33333});
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(stack.trace().motion.speed, 0.0);
  EXPECT_EQ(stack.events().count(EventKind::Restart), 0u);
  if (GetParam() != Localization::Arpl) EXPECT_TRUE(stack.world_pose()->valid);  // the localizer did its work
}

INSTANTIATE_TEST_SUITE_P(EveryWorldModel, AgentStackAllocations,
                         ::testing::Values(Localization::Arpl, Localization::TwoFlag, Localization::Trilateration,
                                           Localization::ParticleFilter),
                         [](const ::testing::TestParamInfo<Localization>& info) {
                           std::string name = to_string(info.param);
                           name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
                           return name;
                         });

}  // namespace
}  // namespace coulomb
