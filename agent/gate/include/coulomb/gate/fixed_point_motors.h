#pragma once
// A second motor and kicker driver (thesis ch. 6: the motor driver was swapped in two hours
// instead of eight days, because only the Gate layer knows the device's protocol). Many MSL
// motor boards take a short fixed-point frame with a checksum rather than coulomb's own device
// datagrams (device_wire.h). This is such a frame, 14 bytes, big-endian:
//   [0] 0xA5  [1] 0x5A  [2] payload length 10  [3] sequence (u8, wraps)
//   [4..9] three wheel rim speeds, i16, mm/s (clamped to ±32767)
//   [10] kick power, 0..255 of full   [11] kick elevation, whole degrees 0..90
//   [12] flags: bit 0 handler on, bit 1 kick now   [13] XOR of bytes 2..12
// Chosen in the robot file by one line, <output channel="udp-motors-fixed" motors="ip:port"/>;
// nothing outside this header, its source and the registry's one line knows it exists.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "coulomb/gate/gate.h"
#include "coulomb/gate/udp_channels.h"

namespace coulomb {

class ChannelRegistry;

constexpr std::size_t kFixedMotorFrameBytes = 14;
using FixedMotorFrame = std::array<std::uint8_t, kFixedMotorFrameBytes>;

FixedMotorFrame encode_fixed_motor_frame(const ActuatorCommand& command, std::uint8_t sequence);

// What a motor board reads back from a frame; nullopt for a frame with a wrong sync, length,
// size, checksum or elevation: the board ignores it whole.
struct FixedMotorReading {
  std::uint8_t sequence{0};
  std::array<double, kWheelCount> wheel_speeds{};  // m/s
  double kick_power{0.0};                          // 0..1
  double kick_elevation_deg{0.0};
  bool handler_on{false};
  bool kick{false};
};
std::optional<FixedMotorReading> decode_fixed_motor_frame(const std::uint8_t* data, std::size_t size);

class UdpFixedMotorOutput : public OutputChannel {
 public:
  struct Config {
    UdpEndpoint local;  // the port it sends from (0: any)
    UdpEndpoint motors;
  };
  explicit UdpFixedMotorOutput(Config config) : config_(std::move(config)) {}
  std::string name() const override { return "udp-motors-fixed"; }
  void open() override;
  void write(const ActuatorCommand& command) override;

 private:
  Config config_;
  std::optional<UdpSocket> socket_;
  std::uint8_t sequence_{0};
};

// Adds "udp-motors-fixed" (options: motors, local) to the registry's outputs.
void add_fixed_point_motors(ChannelRegistry& registry);

}  // namespace coulomb
