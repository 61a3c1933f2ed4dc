#include "coulomb/gate/udp_channels.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace coulomb {
namespace {

// A device on loopback: sends to the robot's device port, or listens as the motor driver.
struct Device {
  UdpSocket socket = UdpSocket::bound({"127.0.0.1", 0});
  void send(const DeviceDatagram& d, std::uint16_t port) { socket.send_to({"127.0.0.1", port}, d.bytes.data(), d.size); }
  void send_bytes(const std::uint8_t* data, std::size_t n, std::uint16_t port) {
    socket.send_to({"127.0.0.1", port}, data, n);
  }
};

struct Robot {
  Robot() : input(UdpDeviceInput::Config{{"127.0.0.1", 0}, Stamp::from_seconds(0.1), 256}) { input.open(); }
  // Loopback queues a datagram within sendto; the pause only guards a loaded machine.
  static void settle() { usleep(20000); }
  void read(Stamp now) {
    percepts = RawPercepts{};
    faults.clear();
    input.read(now, percepts, faults);
  }
  int faults_of(FaultKind kind) const {
    int n = 0;
    for (const FaultReport& f : faults) n += f.kind == kind && f.reporter == LayerId::Gate ? 1 : 0;
    return n;
  }
  UdpDeviceInput input;
  RawPercepts percepts;
  FaultReports faults;
};

VisionFrame ball_at(double distance) {
  VisionFrame f;
  f.objects.push_back({VisionId::Ball, distance, 10.0});
  return f;
}

TEST(UdpDeviceInput, TakesTheNewestVisionFrameAndTheEncoders) {
  Robot robot;
  Device camera;
  const std::uint16_t port = robot.input.local_port();
  const Stamp now = Stamp::from_seconds(3.0);
  camera.send(encode_device(ball_at(2.0), 1, now), port);
  camera.send(encode_device(ball_at(1.5), 2, now), port);  // newer, same cycle: replaces it
  EncoderFrame e;
  e.wheel_speeds = {0.5, -0.5, 0.25};
  e.ball_in_handler = true;
  e.kicker_ready = false;
  camera.send(encode_device(e, 1, now), port);
  robot.settle();
  robot.read(now);
  EXPECT_TRUE(robot.faults.empty());
  ASSERT_TRUE(robot.percepts.vision_fresh);
  ASSERT_EQ(robot.percepts.vision.size(), 1u);
  EXPECT_EQ(robot.percepts.vision[0].distance, 1.5);
  EXPECT_TRUE(robot.percepts.encoders.fresh);
  EXPECT_EQ(robot.percepts.encoders.speeds[2], 0.25);
  EXPECT_TRUE(robot.percepts.ball_in_handler);
  EXPECT_EQ(robot.percepts.kicker, KickerStatus::Pending);
  robot.read(now);  // nothing new: no fresh frame, no fault
  EXPECT_FALSE(robot.percepts.vision_fresh);
  EXPECT_TRUE(robot.faults.empty());
}

TEST(UdpDeviceInput, DuplicatedReorderedAndLateFramesAreFaultsNeverUsed) {
  Robot robot;
  Device camera;
  const std::uint16_t port = robot.input.local_port();
  const Stamp now = Stamp::from_seconds(10.0);
  camera.send(encode_device(ball_at(2.0), 5, now), port);
  camera.send(encode_device(ball_at(9.0), 5, now), port);  // duplicate
  camera.send(encode_device(ball_at(8.0), 4, now), port);  // overtaken
  camera.send(encode_device(ball_at(7.0), 6, now - Stamp::from_seconds(0.5)), port);  // late
  robot.settle();
  robot.read(now);
  EXPECT_EQ(robot.faults_of(FaultKind::OutOfSequence), 3);
  ASSERT_EQ(robot.percepts.vision.size(), 1u);
  EXPECT_EQ(robot.percepts.vision[0].distance, 2.0);
  for (const FaultReport& f : robot.faults) EXPECT_EQ(f.channel, Channel::Vision);
}

TEST(UdpDeviceInput, GarbageTruncatedOversizedAndWrongVersionDatagramsAreCorruptDatagrams) {
  Robot robot;
  Device sender;
  const std::uint16_t port = robot.input.local_port();
  std::mt19937_64 rng(42);
  std::array<std::uint8_t, 2000> junk{};
  for (auto& b : junk) b = static_cast<std::uint8_t>(rng());
  int sent = 0;
  for (std::size_t n : {1u, 21u, 22u, 100u, 1176u, 1177u, 2000u}) {
    sender.send_bytes(junk.data(), n, port);
    ++sent;
  }
  DeviceDatagram good = encode_device(ball_at(1.0), 1, Stamp{});
  DeviceDatagram wrong_version = good;
  wrong_version.bytes[4] = 99;
  sender.send(wrong_version, port);
  ++sent;
  sender.send_bytes(good.bytes.data(), good.size - 1u, port);  // truncated
  ++sent;
  sender.send(encode_device(ActuatorCommand{}, 1, Stamp{}), port);  // a motor command to the camera port
  ++sent;
  robot.settle();
  robot.read(Stamp{});
  EXPECT_EQ(robot.faults_of(FaultKind::CorruptDatagram), sent);
  EXPECT_FALSE(robot.percepts.vision_fresh);
  EXPECT_FALSE(robot.percepts.encoders.fresh);
}

// Datagrams packed back to back in one UDP packet.
std::vector<std::uint8_t> packet_of(std::initializer_list<DeviceDatagram> datagrams) {
  std::vector<std::uint8_t> packet;
  for (const DeviceDatagram& d : datagrams) packet.insert(packet.end(), d.bytes.begin(), d.bytes.begin() + d.size);
  return packet;
}

TEST(UdpDeviceInput, APacketsDatagramsAreEachTakenAndABrokenTailIsOneFault) {
  Robot robot;
  Device board;
  EncoderFrame e;
  e.wheel_speeds = {0.5, 0.0, -0.5};
  std::vector<std::uint8_t> packet = packet_of({encode_device(ball_at(4.0), 1, Stamp{}), encode_device(e, 1, Stamp{})});
  const DeviceDatagram tail = encode_device(ball_at(5.0), 2, Stamp{});
  packet.insert(packet.end(), tail.bytes.begin(), tail.bytes.begin() + tail.size - 1);  // cut short
  board.send_bytes(packet.data(), packet.size(), robot.input.local_port());
  robot.settle();
  robot.read(Stamp{});
  ASSERT_TRUE(robot.percepts.vision_fresh);
  EXPECT_EQ(robot.percepts.vision[0].distance, 4.0);
  EXPECT_TRUE(robot.percepts.encoders.fresh);
  EXPECT_EQ(robot.percepts.encoders.speeds[2], -0.5);
  EXPECT_EQ(robot.faults_of(FaultKind::CorruptDatagram), 1);
  EXPECT_EQ(robot.faults.size(), 1u);
}

TEST(UdpDeviceInput, TheReadBudgetCountsDatagramsNotPackets) {
  UdpDeviceInput input(UdpDeviceInput::Config{{"127.0.0.1", 0}, Stamp::from_seconds(0.1), 2});
  input.open();
  Device camera;
  const auto packet = packet_of({encode_device(ball_at(1.0), 1, Stamp{}), encode_device(ball_at(2.0), 2, Stamp{}),
                                 encode_device(ball_at(3.0), 3, Stamp{}), encode_device(ball_at(4.0), 4, Stamp{})});
  camera.send_bytes(packet.data(), packet.size(), input.local_port());
  Robot::settle();
  RawPercepts p;
  FaultReports faults;
  input.read(Stamp{}, p, faults);
  ASSERT_TRUE(p.vision_fresh);
  EXPECT_EQ(p.vision[0].distance, 2.0);  // the second of the packet: the budget was two
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::Overflow);
}

TEST(UdpDeviceInput, InLockstepAPacketIsACycleUpToItsTickAndWhatFollowsTheTickIsRefused) {
  UdpDeviceInput input(UdpDeviceInput::Config{{"127.0.0.1", 0}, Stamp::from_seconds(0.1), 256, true});
  input.open();
  Device simulator;
  const Stamp now = Stamp::from_seconds(2.0);
  EncoderFrame e;
  e.wheel_speeds = {0.1, 0.2, 0.3};
  const auto packet = packet_of({encode_device(e, 0, now), encode_device(ball_at(2.5), 0, now), encode_device(CycleTick{}, 0, now),
                                 encode_device(ball_at(9.0), 1, now)});
  simulator.send_bytes(packet.data(), packet.size(), input.local_port());
  const std::optional<Stamp> tick = input.wait_for_cycle(1.0);
  ASSERT_TRUE(tick.has_value());
  EXPECT_EQ(*tick, now);
  RawPercepts p;
  FaultReports faults;
  input.read(*tick, p, faults);
  ASSERT_EQ(p.vision.size(), 1u);
  EXPECT_EQ(p.vision[0].distance, 2.5);
  EXPECT_EQ(p.encoders.speeds[1], 0.2);
  ASSERT_EQ(faults.size(), 1u);  // the frame packed after the tick
  EXPECT_EQ(faults[0].kind, FaultKind::CorruptDatagram);
  EXPECT_FALSE(input.wait_for_cycle(0.01).has_value());  // and it was not kept for a cycle
}

TEST(UdpDeviceInput, AFloodIsDrainedABoundedNumberPerCycle) {
  UdpDeviceInput input(UdpDeviceInput::Config{{"127.0.0.1", 0}, Stamp::from_seconds(0.1), 8});
  input.open();
  Device camera;
  const std::uint16_t port = input.local_port();
  for (std::uint32_t s = 1; s <= 20; ++s) camera.send(encode_device(ball_at(1.0 + s), s, Stamp{}), port);
  RawPercepts p;
  FaultReports faults;
  Robot::settle();
  input.read(Stamp{}, p, faults);
  ASSERT_TRUE(p.vision_fresh);
  EXPECT_EQ(p.vision[0].distance, 9.0);  // the eighth: the rest wait for the next cycles
  p = RawPercepts{};
  input.read(Stamp{}, p, faults);
  EXPECT_EQ(p.vision[0].distance, 17.0);
  EXPECT_TRUE(faults.empty());
}

TEST(UdpDeviceInput, InLockstepACycleIsWhatCameBeforeItsTickAndRunsOnTheTicksClock) {
  UdpDeviceInput input(UdpDeviceInput::Config{{"127.0.0.1", 0}, Stamp::from_seconds(0.1), 256, true});
  input.open();
  ASSERT_TRUE(input.is_cycle_clock());
  Device simulator;
  const std::uint16_t port = input.local_port();
  EXPECT_FALSE(input.wait_for_cycle(0.01).has_value());  // no tick yet
  const Stamp first = Stamp::from_seconds(0.5), second = Stamp::from_seconds(0.5 + 1.0 / 30.0);
  EncoderFrame e;
  e.wheel_speeds = {0.1, 0.2, 0.3};
  simulator.send(encode_device(e, 0, first), port);
  simulator.send(encode_device(ball_at(2.0), 0, first), port);
  simulator.send(encode_device(CycleTick{}, 0, first), port);
  simulator.send(encode_device(ball_at(3.0), 1, second), port);  // the next cycle's
  simulator.send(encode_device(CycleTick{}, 1, second), port);
  const std::optional<Stamp> tick = input.wait_for_cycle(1.0);
  ASSERT_TRUE(tick.has_value());
  EXPECT_EQ(*tick, first);
  RawPercepts p;
  FaultReports faults;
  input.read(*tick, p, faults);
  EXPECT_TRUE(faults.empty());
  ASSERT_TRUE(p.vision_fresh);
  ASSERT_EQ(p.vision.size(), 1u);
  EXPECT_EQ(p.vision[0].distance, 2.0);  // not the next cycle's frame, already in the socket
  EXPECT_TRUE(p.encoders.fresh);
  EXPECT_EQ(p.encoders.speeds[2], 0.3);
  const std::optional<Stamp> next = input.wait_for_cycle(1.0);
  ASSERT_TRUE(next.has_value());
  EXPECT_EQ(*next, second);
  p = RawPercepts{};
  input.read(*next, p, faults);
  ASSERT_EQ(p.vision.size(), 1u);
  EXPECT_EQ(p.vision[0].distance, 3.0);
  EXPECT_FALSE(p.encoders.fresh);  // none came in that cycle
}

TEST(UdpDeviceInput, InLockstepADatagramReadAsTheWaitRunsOutIsKeptForItsCycle) {
  // The robot waits for its tick in short slices; a frame already in the socket when a slice
  // ends (a wait of 0 s: ended before it began) belongs to the cycle its tick starts next.
  UdpDeviceInput input(UdpDeviceInput::Config{{"127.0.0.1", 0}, Stamp::from_seconds(0.1), 256, true});
  input.open();
  Device simulator;
  const std::uint16_t port = input.local_port();
  const Stamp now = Stamp::from_seconds(0.5);
  EncoderFrame e;
  e.wheel_speeds = {0.1, 0.2, 0.3};
  simulator.send(encode_device(e, 0, now), port);
  simulator.send(encode_device(ball_at(2.0), 0, now), port);
  Robot::settle();
  EXPECT_FALSE(input.wait_for_cycle(0.0).has_value());  // no tick yet: the frame it read is held
  EXPECT_FALSE(input.wait_for_cycle(0.0).has_value());  // and the next
  simulator.send(encode_device(CycleTick{}, 0, now), port);
  const std::optional<Stamp> tick = input.wait_for_cycle(1.0);
  ASSERT_EQ(tick, std::optional<Stamp>(now));
  RawPercepts p;
  FaultReports faults;
  input.read(*tick, p, faults);
  EXPECT_TRUE(faults.empty());
  EXPECT_TRUE(p.encoders.fresh);
  EXPECT_EQ(p.encoders.speeds[2], 0.3);
  ASSERT_EQ(p.vision.size(), 1u);
  EXPECT_EQ(p.vision[0].distance, 2.0);
}

TEST(UdpDeviceInput, ARestartedInputListensWhereTheKernelFirstPutIt) {
  Robot robot;  // listen 127.0.0.1:0
  const std::uint16_t port = robot.input.local_port();
  robot.input.open();  // what the supervisor's Gate restart does
  EXPECT_EQ(robot.input.local_port(), port);  // its devices (or its simulator) still reach it
  Device camera;
  camera.send(encode_device(ball_at(2.0), 0, Stamp{}), port);
  robot.settle();
  robot.read(Stamp{});
  EXPECT_EQ(robot.percepts.vision.size(), 1u);
}

TEST(UdpDeviceInput, OnItsOwnClockARobotIgnoresCycleTicks) {
  Robot robot;
  Device simulator;
  EXPECT_FALSE(robot.input.is_cycle_clock());
  EXPECT_FALSE(robot.input.wait_for_cycle(0.0).has_value());
  simulator.send(encode_device(CycleTick{}, 0, Stamp::from_seconds(1.0)), robot.input.local_port());
  simulator.send(encode_device(ball_at(2.0), 0, Stamp::from_seconds(1.0)), robot.input.local_port());
  robot.settle();
  robot.read(Stamp::from_seconds(1.0));
  EXPECT_TRUE(robot.faults.empty());
  EXPECT_EQ(robot.percepts.vision.size(), 1u);
}

TEST(UdpActuatorOutput, SendsEachCommandInSequenceToTheMotorDriver) {
  UdpSocket driver = UdpSocket::bound({"127.0.0.1", 0});
  UdpActuatorOutput out(UdpActuatorOutput::Config{{"127.0.0.1", 0}, {"127.0.0.1", driver.local_port()}});
  out.open();
  ActuatorCommand c;
  c.stamp = Stamp::from_seconds(1.0);
  c.wheel_speeds = {1.0, 2.0, -3.0};
  c.handler_on = true;
  out.write(c);
  c.kick = true;
  c.kick_power = 0.5;
  out.write(c);
  Robot::settle();
  std::array<std::uint8_t, kMaxDeviceDatagramBytes> buffer{};
  for (std::uint32_t expected = 0; expected < 2; ++expected) {
    bool truncated = false;
    const auto n = driver.receive(buffer.data(), buffer.size(), truncated);
    ASSERT_TRUE(n.has_value());
    const auto d = decode_device(buffer.data(), *n);
    ASSERT_TRUE(d.has_value());
    EXPECT_EQ(d->sequence, expected);
    EXPECT_EQ(d->stamp, Stamp::from_seconds(1.0));
    const auto& got = std::get<ActuatorCommand>(d->payload);
    EXPECT_EQ(got.wheel_speeds, c.wheel_speeds);
    EXPECT_TRUE(got.handler_on);
    EXPECT_EQ(got.kick, expected == 1);
  }
}

TEST(UdpSendBatch, HandsEveryQueuedDatagramToTheKernelInOrderAndEmpties) {
  UdpSocket a = UdpSocket::bound({"127.0.0.1", 0}), b = UdpSocket::bound({"127.0.0.1", 0});
  UdpSocket sender = UdpSocket::bound({"127.0.0.1", 0});
  UdpSendBatch batch;
  // More than one sendmmsg call takes (64), to two receivers, of growing sizes.
  for (std::uint8_t i = 0; i < 150; ++i) {
    std::vector<std::uint8_t> d(1u + i, i);
    batch.add({"127.0.0.1", (i % 3 == 0 ? b : a).local_port()}, d.data(), d.size());
  }
  EXPECT_EQ(batch.size(), 150u);
  EXPECT_EQ(batch.flush(sender, 1.0), 0u);
  EXPECT_EQ(batch.size(), 0u);
  std::array<std::uint8_t, 256> buffer{};
  bool truncated = false;
  for (std::uint8_t i = 0; i < 150; ++i) {
    UdpSocket& to = i % 3 == 0 ? b : a;
    ASSERT_TRUE(to.wait_readable(1.0)) << int(i);
    const auto n = to.receive(buffer.data(), buffer.size(), truncated);
    ASSERT_TRUE(n.has_value());
    EXPECT_EQ(*n, 1u + i);
    EXPECT_EQ(buffer[0], i);
  }
  EXPECT_EQ(batch.flush(sender, 1.0), 0u);  // nothing queued: nothing sent
  EXPECT_FALSE(a.receive(buffer.data(), buffer.size(), truncated).has_value());
  const std::vector<std::uint8_t> huge(UdpSendBatch::kMaxDatagramBytes + 1, 0);
  EXPECT_THROW(batch.add({"127.0.0.1", a.local_port()}, huge.data(), huge.size()), std::invalid_argument);
  EXPECT_THROW(batch.add({"localhost", a.local_port()}, huge.data(), 1), std::invalid_argument);
  EXPECT_EQ(batch.size(), 0u);
}

TEST(UdpReceiveBatch, ReadsWhatWaitsInOneCallAndSaysWhatWasTooLong) {
  UdpSocket to = UdpSocket::bound({"127.0.0.1", 0}), from = UdpSocket::bound({"127.0.0.1", 0});
  UdpReceiveBatch rx;
  EXPECT_EQ(rx.receive(to), 0u);  // none waits: no wait
  for (std::uint8_t i = 0; i < 70; ++i) {
    const std::vector<std::uint8_t> d(10u + i, i);
    from.send_to({"127.0.0.1", to.local_port()}, d.data(), d.size());
  }
  const std::vector<std::uint8_t> huge(UdpReceiveBatch::kMaxDatagramBytes + 100, 7);
  from.send_to({"127.0.0.1", to.local_port()}, huge.data(), huge.size());
  ASSERT_TRUE(to.wait_readable(1.0));
  usleep(20000);  // loopback queues within sendto; the pause only guards a loaded machine
  ASSERT_EQ(rx.receive(to), UdpReceiveBatch::kMaxDatagrams);  // at most a batch
  for (std::size_t i = 0; i < rx.size(); ++i) {
    EXPECT_EQ(rx.length(i), 10u + i);
    EXPECT_EQ(rx.data(i)[0], i);
    EXPECT_FALSE(rx.truncated(i));
  }
  ASSERT_EQ(rx.receive(to, 3), 3u);  // the rest, a few at a time
  EXPECT_EQ(rx.data(0)[0], 64);
  ASSERT_EQ(rx.receive(to), 4u);
  EXPECT_EQ(rx.data(2)[0], 69);
  EXPECT_TRUE(rx.truncated(3));
  EXPECT_EQ(rx.length(3), UdpReceiveBatch::kMaxDatagramBytes);
  EXPECT_EQ(rx.receive(to), 0u);
  EXPECT_EQ(rx.size(), 0u);
}

TEST(UdpEndpoint, ParsesDottedQuadsAndPortsOnly) {
  const UdpEndpoint e = parse_endpoint("192.168.1.20:28098");
  EXPECT_EQ(e.address, "192.168.1.20");
  EXPECT_EQ(e.port, 28098);
  for (const char* bad : {"", ":5000", "127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "127.0.0.1:-1", "robot:5000",
                          "127.0.0.1:5x", "1.2.3.4.5:1", "127.0.0.1:0000001"})
    EXPECT_THROW(parse_endpoint(bad), std::invalid_argument) << bad;
}

}  // namespace
}  // namespace coulomb
