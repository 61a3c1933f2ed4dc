#include "coulomb/stack/trace_wire.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

namespace coulomb {
namespace {

CycleTrace busy_trace() {
  CycleTrace t;
  t.stamp = Stamp{4'200'000};
  t.decision.strategy = 3;
  t.decision.local = 7;
  t.decision.atomic = AtomicDecision::MoveNKick;
  t.psi.reason = static_cast<PsiReason>(kPsiReasonCount - 1);
  t.actuators.kick = true;
  t.layer_ok = {true, false, true, true, false};
  t.fields[static_cast<int>(VectorType::Move)].vector = {0.1234567890123, -2.5};
  t.fields[static_cast<int>(VectorType::Kick)].vector = {-1e-9, 7.0};
  t.motion.decision_vector = {0.3, 0.4};
  t.motion.speed = 3.14159;
  for (int i = 0; i < 48; ++i) {
    FaultReport f;
    f.kind = FaultKind::OutOfSequence;
    f.channel = Channel::Intranet;
    t.faults.push_back(f);
  }
  for (std::int16_t n = 0; n < 48; ++n) t.decision.path.push_back(static_cast<std::int16_t>(n * 5 - 20));
  return t;
}

TEST(TraceWire, WhatTheReplayLogRecordsRoundTripsBitForBit) {
  const CycleTrace t = busy_trace();
  const TraceDatagram d = encode_trace(t, 4);
  EXPECT_EQ(d.size, kMaxTraceBytes);  // every list full: the longest trace fits
  const char* why = nullptr;
  const auto got = decode_trace(d.bytes.data(), d.size, &why);
  ASSERT_TRUE(got.has_value()) << why;
  EXPECT_EQ(got->kind, TraceKind::Trace);
  EXPECT_EQ(got->player, 4);
  EXPECT_EQ(got->stamp, t.stamp);
  const CycleTrace& r = got->trace;
  EXPECT_EQ(r.decision.strategy, 3);
  EXPECT_EQ(r.decision.local, 7);
  EXPECT_EQ(r.decision.atomic, AtomicDecision::MoveNKick);
  EXPECT_EQ(r.psi.reason, t.psi.reason);
  EXPECT_TRUE(r.actuators.kick);
  EXPECT_EQ(r.layer_ok, t.layer_ok);
  for (int v = 0; v < kVectorTypeCount; ++v) {
    EXPECT_EQ(r.fields[v].vector.x(), t.fields[v].vector.x());
    EXPECT_EQ(r.fields[v].vector.y(), t.fields[v].vector.y());
  }
  EXPECT_EQ(r.motion.decision_vector.x(), 0.3);
  EXPECT_EQ(r.motion.speed, 3.14159);
  ASSERT_EQ(r.faults.size(), 48u);
  EXPECT_EQ(r.faults[47].kind, FaultKind::OutOfSequence);
  EXPECT_EQ(r.faults[47].channel, Channel::Intranet);
  ASSERT_EQ(r.decision.path.size(), 48u);
  EXPECT_EQ(r.decision.path[0], -20);
  EXPECT_EQ(r.decision.path[47], 215);
}

TEST(TraceWire, AHelloSaysWhereTheRobotListens) {
  const TraceDatagram d = encode_hello(5, Stamp{}, {40001, 40002});
  EXPECT_EQ(d.size, 20);
  const auto got = decode_trace(d.bytes.data(), d.size);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->kind, TraceKind::Hello);
  EXPECT_EQ(got->player, 5);
  EXPECT_EQ(got->ports, (RobotPorts{40001, 40002}));
  const TraceDatagram deaf = encode_hello(5, Stamp{}, {40001, 0});  // no intranet: still a hello
  EXPECT_TRUE(decode_trace(deaf.bytes.data(), deaf.size).has_value());
  const TraceDatagram nowhere = encode_hello(5, Stamp{}, {0, 40002});
  EXPECT_FALSE(decode_trace(nowhere.bytes.data(), nowhere.size).has_value());
}

TEST(TraceWire, EveryCutAndEachDefectIsRefusedWhole) {
  const TraceDatagram d = encode_trace(busy_trace(), 2);
  for (std::size_t n = 0; n < d.size; ++n)
    EXPECT_FALSE(decode_trace(d.bytes.data(), n).has_value()) << "a trace cut to " << n << " bytes was taken";
  auto changed = [&](std::size_t at, std::uint8_t value) {
    TraceDatagram bad = d;
    bad.bytes[at] = value;
    return decode_trace(bad.bytes.data(), bad.size).has_value();
  };
  EXPECT_FALSE(changed(0, 'X'));   // magic
  EXPECT_FALSE(changed(4, 9));     // version
  EXPECT_FALSE(changed(6, 3));     // kind
  EXPECT_FALSE(changed(7, 6));     // player
  EXPECT_FALSE(changed(7, 0));
  EXPECT_FALSE(changed(15, 0x80)); // a negative stamp
  EXPECT_FALSE(changed(20, static_cast<std::uint8_t>(AtomicDecision::Count)));
  EXPECT_FALSE(changed(21, static_cast<std::uint8_t>(PsiReason::Count)));
  EXPECT_FALSE(changed(22, 2));    // kick is a flag
  EXPECT_FALSE(changed(23, 1u << kLayerCount));
  EXPECT_FALSE(changed(24 + 7 * 8, 49));  // more faults than a cycle holds
  // A field vector that is not a number.
  TraceDatagram nan = d;
  const double q = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(nan.bytes.data() + 24, &q, sizeof q);
  EXPECT_FALSE(decode_trace(nan.bytes.data(), nan.size).has_value());
  std::array<std::uint8_t, kMaxTraceBytes + 1> longer{};
  std::copy_n(d.bytes.begin(), d.size, longer.begin());
  EXPECT_FALSE(decode_trace(longer.data(), longer.size()).has_value());
}

}  // namespace
}  // namespace coulomb
