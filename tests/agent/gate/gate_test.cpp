#include "coulomb/gate/gate.h"

#include <gtest/gtest.h>

#include "coulomb/gate/gate_registry.h"
#include "coulomb/gate/scripted_gate.h"
#include "coulomb/gate/synthetic_camera.h"

namespace coulomb {
namespace {

TEST(ScriptedGate, PlaysBackFramesInOrderAndRecordsCommands) {
  ScriptedGate g = make_scripted_gate();
  RawPercepts a;
  a.vision_fresh = true;
  a.vision.push_back({VisionId::Ball, 1.0, 0.0});
  g.input->push(a);
  RawPercepts out;
  FaultReports faults;
  g.gate->read(Stamp::from_seconds(1.0), out, faults);
  EXPECT_TRUE(out.vision_fresh);
  EXPECT_EQ(out.vision.size(), 1u);
  EXPECT_EQ(out.stamp, Stamp::from_seconds(1.0));
  g.gate->read(Stamp::from_seconds(2.0), out, faults);  // nothing left: no fresh frame
  EXPECT_FALSE(out.vision_fresh);
  EXPECT_TRUE(out.vision.empty());
  EXPECT_TRUE(faults.empty());
  ActuatorCommand c;
  c.kick = true;
  g.gate->write(c);
  ASSERT_EQ(g.output->written().size(), 1u);
  EXPECT_TRUE(g.output->written()[0].kick);
}

TEST(ScriptedGate, AFailingDeviceThrowsAndReopensOnRestart) {
  ScriptedGate g = make_scripted_gate();
  g.gate->open();
  g.input->fail_next_reads(1);
  RawPercepts out;
  FaultReports faults;
  EXPECT_THROW(g.gate->read(Stamp{}, out, faults), std::runtime_error);
  g.gate->restart();
  EXPECT_EQ(g.input->opens(), 2);
  EXPECT_NO_THROW(g.gate->read(Stamp{}, out, faults));
}

TEST(GateRegistry, CreatesGatesByNameAndRejectsUnknownNames) {
  const GateRegistry registry = GateRegistry::with_builtin_gates();
  EXPECT_TRUE(registry.contains("scripted"));
  const auto gate = registry.create("scripted");
  EXPECT_EQ(gate->channel_names(), (std::vector<std::string>{"in:scripted", "out:recording"}));
  try {
    registry.create("can-bus");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown gate 'can-bus' (known: scripted)");
  }
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(SyntheticCamera, RendersAFullSceneEveryFrameAndStartsTheGameOnce) {
  BoundedVector<RawDatagram, 4> datagrams;
  datagrams.push_back(RawDatagram{});
  SyntheticCamera camera(datagrams);
  RawPercepts first, second;
  FaultReports faults;
  camera.read(Stamp{0}, first, faults);
  camera.read(Stamp::from_seconds(0.5), second, faults);
  EXPECT_TRUE(faults.empty());
  EXPECT_TRUE(first.vision_fresh);
  EXPECT_EQ(first.vision.size(), 23u);
  EXPECT_EQ(first.referee.size(), 2u);
  EXPECT_TRUE(second.referee.empty());
  EXPECT_NE(first.vision[0].distance, second.vision[0].distance);  // the ball moves
  ASSERT_EQ(first.datagrams.size(), 1u);
}

}  // namespace
}  // namespace coulomb
