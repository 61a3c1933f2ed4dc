#pragma once
// Gate -> Transfer: everything the input channels delivered since the last cycle, unparsed.
#include <array>
#include <cstdint>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/core/stamp.h"
#include "coulomb/protocol/referee.h"
#include "coulomb/protocol/version.h"
#include "coulomb/protocol/vision_object.h"

namespace coulomb {

constexpr int kWheelCount = 3;
constexpr std::size_t kMaxVisionObjects = 64;
constexpr std::size_t kMaxDatagramBytes = 96;

struct WheelEncoders {
  bool fresh{false};
  std::array<double, kWheelCount> speeds{};  // measured wheel rim speeds, m/s
};

struct RawDatagram {
  std::array<std::uint8_t, kMaxDatagramBytes> bytes{};
  std::uint16_t size{0};
};

enum class KickerStatus : std::uint8_t { Ready, Pending };

struct RawPercepts {
  std::uint16_t version{kProtocolVersion};
  Stamp stamp{};
  bool vision_fresh{false};  // a new camera frame arrived: the gate's heartbeat
  BoundedVector<VisionObject, kMaxVisionObjects> vision;
  WheelEncoders encoders;
  BoundedVector<RefereeCommand, 4> referee;
  // Intranet datagrams: the coach's (up to five kinds) and four from each of four teammates.
  BoundedVector<RawDatagram, 24> datagrams;
  bool ball_in_handler{false};
  KickerStatus kicker{KickerStatus::Ready};
};

// An empty frame to reset one from: `p = kNoPercepts` copies its scalars and empty lists,
// where `p = RawPercepts{}` would first zero a temporary's 4 KiB of buffers.
inline const RawPercepts kNoPercepts{};

}  // namespace coulomb
