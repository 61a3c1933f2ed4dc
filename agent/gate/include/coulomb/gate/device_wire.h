#pragma once
// The wire format between a robot's devices and its gate (UDP datagrams): the camera's
// vision frames and the wheel encoders in, the actuator commands out. Format version
// kDeviceWireVersion, documented in configs/README.md ("Device datagrams"):
//   [0..3] "CLDV"  [4..5] version  [6] kind  [7] 0  [8..11] sequence  [12..19] stamp (µs)
//   [20..21] payload length  [22..] payload, little-endian (i16, u16, u8, f64)
// Every number is finite, every enum known and every length exact; decode_device refuses
// anything else whole, so a defect is never half-used. A UDP packet holds one datagram or
// several back to back (packed_records.h), each delimited by its payload length: a board
// sends one at a time, a lockstep simulator a robot's cycle at once.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <variant>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/core/stamp.h"
#include "coulomb/gate/packed_records.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

constexpr std::uint16_t kDeviceWireVersion = 1;
constexpr std::size_t kDeviceHeaderBytes = 22;
constexpr std::size_t kVisionObjectBytes = 18;  // id i16, distance f64, angle f64
constexpr std::size_t kMaxDeviceDatagramBytes = kDeviceHeaderBytes + 2 + kMaxVisionObjects * kVisionObjectBytes;
// What any device may report or be told: beyond these a value is a defect, not a reading.
constexpr double kMaxWireWheelSpeed = 50.0;  // m/s at the rim
constexpr double kMaxWireDistance = 100.0;   // m
constexpr double kMaxWireAngle = 360.0;      // degrees
// Stamps are µs of the sender's clock, 0 .. about 31 years: differences never overflow.
constexpr std::int64_t kMaxWireStamp = 1'000'000'000'000'000;

constexpr RecordLayout kDeviceRecordLayout{kDeviceHeaderBytes, 20, 0};
static_assert(kDeviceRecordLayout.valid());
static_assert(kMaxDeviceDatagramBytes <= kMaxPacketBytes);
inline PackedRecords device_records(const std::uint8_t* data, std::size_t size) {
  return PackedRecords(kDeviceRecordLayout, data, size);
}

// CycleTick: a lockstep simulator's "this cycle's sensor datagrams have all been sent"
// (coulomb serve); a robot on its own clock never gets one.
enum class DeviceKind : std::uint8_t { Vision = 1, Encoders = 2, Actuators = 3, CycleTick = 4 };

struct VisionFrame {
  BoundedVector<VisionObject, kMaxVisionObjects> objects;
};

struct EncoderFrame {
  std::array<double, kWheelCount> wheel_speeds{};  // measured rim speeds, m/s
  bool ball_in_handler{false};
  bool kicker_ready{true};
};

struct CycleTick {};

struct DeviceDatagram {
  std::array<std::uint8_t, kMaxDeviceDatagramBytes> bytes{};
  std::uint16_t size{0};
};

DeviceDatagram encode_device(const VisionFrame& frame, std::uint32_t sequence, Stamp stamp);
DeviceDatagram encode_device(const EncoderFrame& frame, std::uint32_t sequence, Stamp stamp);
DeviceDatagram encode_device(const ActuatorCommand& command, std::uint32_t sequence, Stamp stamp);
DeviceDatagram encode_device(CycleTick tick, std::uint32_t sequence, Stamp stamp);

struct DecodedDevice {
  DeviceKind kind{DeviceKind::Vision};
  std::uint32_t sequence{0};
  Stamp stamp{};
  std::variant<VisionFrame, EncoderFrame, ActuatorCommand, CycleTick> payload;
};

// nullopt on any defect; `error` (if given) says which.
std::optional<DecodedDevice> decode_device(const std::uint8_t* data, std::size_t size, const char** error = nullptr);

// One stream's sequence numbers (one per kind: a robot has one camera and one encoder board):
// a datagram is taken only when it is newer than the last one taken, in serial-number order
// (RFC 1982), so a duplicate or one overtaken on the way is refused. A device that restarts
// counts from 0 again: the kResyncAfter-th datagram in a row behind the last one taken is
// taken, and the stream goes on from there.
class SequenceGuard {
 public:
  enum class Verdict { Accepted, Duplicate, OutOfOrder };
  static constexpr int kResyncAfter = 8;
  Verdict check(std::uint32_t sequence);
  void reset() { started_ = false; }

 private:
  bool started_{false};
  std::uint32_t last_{0};
  int behind_in_a_row_{0};
};

}  // namespace coulomb
