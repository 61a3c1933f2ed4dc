#include "coulomb/gate/device_wire.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>
#include <limits>

namespace coulomb {
namespace {

VisionFrame two_objects() {
  VisionFrame f;
  f.objects.push_back({VisionId::Ball, 2.5, -30.25});
  f.objects.push_back({VisionId::OpGoalLeft, 8.125, 179.0});
  return f;
}

ActuatorCommand a_command() {
  ActuatorCommand c;
  c.wheel_speeds = {1.25, -0.5, 3.0};
  c.kick = true;
  c.kick_power = 0.75;
  c.kick_elevation_deg = 30.0;
  c.handler_on = false;
  return c;
}

std::optional<DecodedDevice> decode(const DeviceDatagram& d, const char** why = nullptr) {
  return decode_device(d.bytes.data(), d.size, why);
}

TEST(DeviceWire, VisionFramesRoundTripBitForBit) {
  const VisionFrame sent = two_objects();
  const auto got = decode(encode_device(sent, 41, Stamp{123456789}));
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->kind, DeviceKind::Vision);
  EXPECT_EQ(got->sequence, 41u);
  EXPECT_EQ(got->stamp, Stamp{123456789});
  const auto& objects = std::get<VisionFrame>(got->payload).objects;
  ASSERT_EQ(objects.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(objects[i].id, sent.objects[i].id);
    EXPECT_EQ(objects[i].distance, sent.objects[i].distance);
    EXPECT_EQ(objects[i].angle, sent.objects[i].angle);
  }
}

TEST(DeviceWire, EncoderAndActuatorDatagramsRoundTrip) {
  EncoderFrame e;
  e.wheel_speeds = {0.1, 0.2, -0.3};
  e.ball_in_handler = true;
  e.kicker_ready = false;
  const auto enc = decode(encode_device(e, 7, Stamp{5}));
  ASSERT_TRUE(enc.has_value());
  const auto& got_e = std::get<EncoderFrame>(enc->payload);
  EXPECT_EQ(got_e.wheel_speeds, e.wheel_speeds);
  EXPECT_TRUE(got_e.ball_in_handler);
  EXPECT_FALSE(got_e.kicker_ready);

  const ActuatorCommand c = a_command();
  const auto act = decode(encode_device(c, 8, Stamp{6}));
  ASSERT_TRUE(act.has_value());
  const auto& got_c = std::get<ActuatorCommand>(act->payload);
  EXPECT_EQ(got_c.wheel_speeds, c.wheel_speeds);
  EXPECT_TRUE(got_c.kick);
  EXPECT_EQ(got_c.kick_power, 0.75);
  EXPECT_EQ(got_c.kick_elevation_deg, 30.0);
  EXPECT_FALSE(got_c.handler_on);
  EXPECT_EQ(got_c.stamp, Stamp{6});
}

TEST(DeviceWire, ACycleTickIsAHeaderWithItsStampAndNothingElse) {
  const DeviceDatagram d = encode_device(CycleTick{}, 9, Stamp{1234567});
  EXPECT_EQ(d.size, kDeviceHeaderBytes);
  const auto got = decode_device(d.bytes.data(), d.size);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->kind, DeviceKind::CycleTick);
  EXPECT_EQ(got->sequence, 9u);
  EXPECT_EQ(got->stamp, Stamp{1234567});
  std::array<std::uint8_t, kDeviceHeaderBytes + 1> longer{};
  std::copy_n(d.bytes.begin(), d.size, longer.begin());
  longer[20] = 1;  // a payload byte a tick cannot have
  EXPECT_FALSE(decode_device(longer.data(), longer.size()).has_value());
}

TEST(DeviceWire, AFullFrameFitsAndEveryCutOfItIsRefused) {
  VisionFrame full;
  for (std::size_t i = 0; i < kMaxVisionObjects; ++i) full.objects.push_back({VisionId::Obstacle, 1.0 + static_cast<double>(i), 0.0});
  const DeviceDatagram d = encode_device(full, 1, Stamp{});
  EXPECT_EQ(d.size, kMaxDeviceDatagramBytes);
  ASSERT_TRUE(decode(d).has_value());
  for (std::size_t n = 0; n < d.size; ++n)
    EXPECT_FALSE(decode_device(d.bytes.data(), n).has_value()) << "a datagram cut to " << n << " bytes was taken";
  std::array<std::uint8_t, kMaxDeviceDatagramBytes + 1> longer{};
  std::memcpy(longer.data(), d.bytes.data(), d.size);
  EXPECT_FALSE(decode_device(longer.data(), longer.size()).has_value());
}

// Each defect, written into a valid datagram at a known offset, is refused with its reason.
TEST(DeviceWire, EachDefectIsRefusedWhole) {
  const DeviceDatagram good = encode_device(two_objects(), 1, Stamp{});
  auto refused_with = [&](auto mutate) {
    DeviceDatagram d = good;
    mutate(d);
    const char* why = nullptr;
    EXPECT_FALSE(decode(d, &why).has_value());
    return std::string(why == nullptr ? "" : why);
  };
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[0] = 'X'; }), "bad magic");
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[4] = 2; }), "device wire version mismatch");
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[6] = 9; }), "unknown device datagram kind");
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[7] = 1; }), "reserved byte not zero");
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[19] = 0x80; }), "stamp out of range");  // negative
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[18] = 0x7f; }), "stamp out of range");  // past 10^15 µs
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[20] += 1; }), "payload length does not match the datagram");
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[22] = 3; }), "vision payload length does not match its count");
  EXPECT_EQ(refused_with([](DeviceDatagram& d) { d.bytes[24] = 77; }), "unknown vision object id");
  // The first object's distance: NaN, infinite, negative.
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), -1.0}) {
    EXPECT_EQ(refused_with([&](DeviceDatagram& d) { std::memcpy(&d.bytes[26], &bad, sizeof bad); }),
              "a value out of range, not finite, or not a flag");
  }
  ActuatorCommand c = a_command();
  c.kick_power = 1.5;
  EXPECT_FALSE(decode(encode_device(c, 1, Stamp{})).has_value());
  c = a_command();
  c.wheel_speeds[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(decode(encode_device(c, 1, Stamp{})).has_value());
  DeviceDatagram flag = encode_device(a_command(), 1, Stamp{});
  flag.bytes[kDeviceHeaderBytes + 24] = 2;  // the kick flag is 0 or 1
  EXPECT_FALSE(decode(flag).has_value());
  EXPECT_FALSE(decode_device(nullptr, 40).has_value());
}

// The fuzz seeds are written by hand from configs/README.md's table: the format the README
// documents is the format the code reads.
TEST(DeviceWire, TheDocumentedLayoutIsWhatDecodes) {
  for (const char* name : {"vision", "encoders", "actuators"}) {
    const std::string path = std::string(COULOMB_SOURCE_DIR) + "/tests/fuzz/corpus/device_datagram/" + name + ".bin";
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path;
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const char* why = nullptr;
    const auto d = decode_device(bytes.data(), bytes.size(), &why);
    ASSERT_TRUE(d.has_value()) << path << ": " << (why ? why : "");
    EXPECT_EQ(d->stamp, Stamp::from_seconds(3.0));
    if (d->kind == DeviceKind::Vision) {
      const auto& objects = std::get<VisionFrame>(d->payload).objects;
      ASSERT_EQ(objects.size(), 2u);
      EXPECT_EQ(objects[0].id, VisionId::Ball);
      EXPECT_EQ(objects[1].id, VisionId::OpGoalLeft);
      EXPECT_EQ(objects[1].angle, 170.0);
    } else if (d->kind == DeviceKind::Actuators) {
      EXPECT_EQ(std::get<ActuatorCommand>(d->payload).kick_elevation_deg, 20.0);
    } else {
      EXPECT_TRUE(std::get<EncoderFrame>(d->payload).ball_in_handler);
    }
  }
}

TEST(SequenceGuard, TakesOnlyNewerDatagramsAcrossTheWrap) {
  SequenceGuard g;
  using V = SequenceGuard::Verdict;
  EXPECT_EQ(g.check(10), V::Accepted);
  EXPECT_EQ(g.check(10), V::Duplicate);
  EXPECT_EQ(g.check(12), V::Accepted);
  EXPECT_EQ(g.check(11), V::OutOfOrder);  // overtaken on the way
  EXPECT_EQ(g.check(0xfffffff0u), V::OutOfOrder);
  SequenceGuard wrap;
  EXPECT_EQ(wrap.check(0xfffffffeu), V::Accepted);
  EXPECT_EQ(wrap.check(0xffffffffu), V::Accepted);
  EXPECT_EQ(wrap.check(0u), V::Accepted);
  EXPECT_EQ(wrap.check(0xffffffffu), V::OutOfOrder);
}

TEST(SequenceGuard, ADeviceThatRestartsFromZeroIsTakenAgainAfterAFewDatagrams) {
  SequenceGuard g;
  EXPECT_EQ(g.check(5000), SequenceGuard::Verdict::Accepted);
  std::uint32_t s = 0;
  for (int i = 1; i < SequenceGuard::kResyncAfter; ++i) EXPECT_EQ(g.check(s++), SequenceGuard::Verdict::OutOfOrder);
  EXPECT_EQ(g.check(s++), SequenceGuard::Verdict::Accepted);
  EXPECT_EQ(g.check(s++), SequenceGuard::Verdict::Accepted);
}

}  // namespace
}  // namespace coulomb
