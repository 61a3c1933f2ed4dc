#include "coulomb/coach/station_clock.h"

#include <gtest/gtest.h>

#include <vector>

namespace coulomb {
namespace {

StationClockMessage round_trip(const StationClockMessage& m) {
  const StationClockDatagram d = encode_station_clock(m);
  const char* error = nullptr;
  const auto back = decode_station_clock(d.bytes.data(), d.size, &error);
  EXPECT_TRUE(back.has_value()) << (error ? error : "");
  return back.value_or(StationClockMessage{});
}

TEST(StationClockWire, EachKindReadsBackAsItWasWritten) {
  StationClockMessage hello;
  hello.kind = StationClockKind::Hello;
  hello.clock_port = 7001;
  hello.intranet_port = 7002;
  hello.refbox_port = 45000;
  const StationClockMessage h = round_trip(hello);
  EXPECT_EQ(h.kind, StationClockKind::Hello);
  EXPECT_EQ(h.clock_port, 7001);
  EXPECT_EQ(h.intranet_port, 7002);
  EXPECT_EQ(h.refbox_port, 45000);

  StationClockMessage tick;
  tick.kind = StationClockKind::Tick;
  tick.stamp = Stamp::from_seconds(12.5);
  tick.box_messages = 70000;
  const StationClockMessage t = round_trip(tick);
  EXPECT_EQ(t.kind, StationClockKind::Tick);
  EXPECT_EQ(t.stamp, tick.stamp);
  EXPECT_EQ(t.box_messages, 70000u);

  StationClockMessage done;
  done.kind = StationClockKind::Done;
  done.stamp = Stamp::from_seconds(3.0);
  done.datagrams = 9;
  const StationClockMessage d = round_trip(done);
  EXPECT_EQ(d.kind, StationClockKind::Done);
  EXPECT_EQ(d.stamp, done.stamp);
  EXPECT_EQ(d.datagrams, 9);
}

TEST(StationClockWire, EveryCutFlipAndWrongFieldIsRefusedWhole) {
  StationClockMessage hello;
  hello.kind = StationClockKind::Hello;
  hello.clock_port = 1;
  hello.intranet_port = 2;
  const StationClockDatagram d = encode_station_clock(hello);
  for (std::size_t n = 0; n < d.size; ++n) EXPECT_FALSE(decode_station_clock(d.bytes.data(), n).has_value()) << n;
  std::vector<std::uint8_t> longer(d.bytes.begin(), d.bytes.begin() + d.size);
  longer.push_back(0);
  EXPECT_FALSE(decode_station_clock(longer.data(), longer.size()).has_value());
  const auto refused = [&](std::size_t at, std::uint8_t value) {
    StationClockDatagram bad = d;
    bad.bytes[at] = value;
    return !decode_station_clock(bad.bytes.data(), bad.size).has_value();
  };
  EXPECT_TRUE(refused(0, 'X'));   // magic
  EXPECT_TRUE(refused(4, 2));     // version
  EXPECT_TRUE(refused(6, 4));     // kind
  EXPECT_TRUE(refused(6, 2));     // a tick's kind on a hello's length
  EXPECT_TRUE(refused(7, 1));     // reserved
  EXPECT_TRUE(refused(15, 0x80)); // a negative stamp
  hello.intranet_port = 0;        // a station that cannot be spoken to
  const StationClockDatagram deaf = encode_station_clock(hello);
  EXPECT_FALSE(decode_station_clock(deaf.bytes.data(), deaf.size).has_value());
}

TEST(StationClock, TheStationSaysHelloTakesTicksAndRefusesTheRest) {
  UdpSocket serve = UdpSocket::bound({"127.0.0.1", 0});
  StationClock clock({{"127.0.0.1", serve.local_port()}, {"127.0.0.1", 0}});
  clock.hello(7002, 0);
  ASSERT_TRUE(serve.wait_readable(1.0));
  std::array<std::uint8_t, 64> buffer{};
  bool truncated = false;
  const auto n = serve.receive(buffer.data(), buffer.size(), truncated);
  ASSERT_TRUE(n.has_value());
  const auto hello = decode_station_clock(buffer.data(), *n);
  ASSERT_TRUE(hello.has_value());
  ASSERT_NE(hello->clock_port, 0);
  const UdpEndpoint station{"127.0.0.1", hello->clock_port};

  EXPECT_FALSE(clock.wait_for_tick(0.01).has_value());
  const std::uint8_t junk[3] = {1, 2, 3};
  serve.send_to(station, junk, sizeof junk);
  StationClockMessage tick;
  tick.kind = StationClockKind::Tick;
  tick.stamp = Stamp::from_seconds(1.0 / 30.0);
  tick.box_messages = 4;
  const StationClockDatagram t = encode_station_clock(tick);
  serve.send_to(station, t.bytes.data(), t.size);
  const auto got = clock.wait_for_tick(1.0);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->stamp, tick.stamp);
  EXPECT_EQ(got->box_messages, 4u);
  EXPECT_EQ(clock.refused(), 1u);
}

}  // namespace
}  // namespace coulomb
