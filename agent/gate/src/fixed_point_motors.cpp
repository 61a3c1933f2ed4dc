#include "coulomb/gate/fixed_point_motors.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coulomb/gate/channel_registry.h"

namespace coulomb {
namespace {

constexpr std::uint8_t kSync0 = 0xA5, kSync1 = 0x5A, kPayloadBytes = 10;
constexpr double kMaxElevation = 90.0;

std::uint8_t checksum(const std::uint8_t* frame) {
  std::uint8_t x = 0;
  for (std::size_t i = 2; i < kFixedMotorFrameBytes - 1; ++i) x ^= frame[i];
  return x;
}

// NaN (a defect upstream) becomes 0: a motor board must never be told a speed it cannot parse.
long rounded_within(double v, double scale, long low, long high) {
  if (!std::isfinite(v)) return 0;
  return std::clamp(std::lround(std::clamp(v * scale, static_cast<double>(low), static_cast<double>(high))), low, high);
}

}  // namespace

FixedMotorFrame encode_fixed_motor_frame(const ActuatorCommand& command, std::uint8_t sequence) {
  FixedMotorFrame f{};
  f[0] = kSync0;
  f[1] = kSync1;
  f[2] = kPayloadBytes;
  f[3] = sequence;
  for (int w = 0; w < kWheelCount; ++w) {
    const auto mm = static_cast<std::int16_t>(rounded_within(command.wheel_speeds[static_cast<std::size_t>(w)], 1000.0, -32767, 32767));
    const auto bits = static_cast<std::uint16_t>(mm);
    f[4 + 2 * static_cast<std::size_t>(w)] = static_cast<std::uint8_t>(bits >> 8);
    f[5 + 2 * static_cast<std::size_t>(w)] = static_cast<std::uint8_t>(bits & 0xFF);
  }
  f[10] = static_cast<std::uint8_t>(rounded_within(command.kick_power, 255.0, 0, 255));
  f[11] = static_cast<std::uint8_t>(rounded_within(command.kick_elevation_deg, 1.0, 0, static_cast<long>(kMaxElevation)));
  f[12] = static_cast<std::uint8_t>((command.handler_on ? 1 : 0) | (command.kick ? 2 : 0));
  f[13] = checksum(f.data());
  return f;
}

std::optional<FixedMotorReading> decode_fixed_motor_frame(const std::uint8_t* data, std::size_t size) {
  if (size != kFixedMotorFrameBytes || data[0] != kSync0 || data[1] != kSync1 || data[2] != kPayloadBytes) return std::nullopt;
  if (checksum(data) != data[13] || data[11] > kMaxElevation || (data[12] & ~0x03) != 0) return std::nullopt;
  FixedMotorReading r;
  r.sequence = data[3];
  for (int w = 0; w < kWheelCount; ++w) {
    const auto bits = static_cast<std::uint16_t>((data[4 + 2 * w] << 8) | data[5 + 2 * w]);
    r.wheel_speeds[static_cast<std::size_t>(w)] = static_cast<std::int16_t>(bits) / 1000.0;
  }
  r.kick_power = data[10] / 255.0;
  r.kick_elevation_deg = data[11];
  r.handler_on = (data[12] & 1) != 0;
  r.kick = (data[12] & 2) != 0;
  return r;
}

void UdpFixedMotorOutput::open() {
  socket_.reset();
  socket_.emplace(UdpSocket::bound(config_.local));
}

void UdpFixedMotorOutput::write(const ActuatorCommand& command) {
  if (!socket_) open();
  const FixedMotorFrame f = encode_fixed_motor_frame(command, sequence_++);
  socket_->send_to(config_.motors, f.data(), f.size());
}

void add_fixed_point_motors(ChannelRegistry& registry) {
  registry.add_output("udp-motors-fixed", [](const ChannelOptions& o) -> std::unique_ptr<OutputChannel> {
    UdpFixedMotorOutput::Config c;
    c.local = parse_endpoint(o.text_or("local", "0.0.0.0:0"));
    c.motors = parse_endpoint(o.text("motors"));
    if (c.motors.port == 0) throw std::invalid_argument("option 'motors' needs a port (not 0)");
    return std::make_unique<UdpFixedMotorOutput>(c);
  });
}

}  // namespace coulomb
