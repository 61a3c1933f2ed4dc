#pragma once
// What a layer tells the supervisor when data or code goes wrong. FaultReports are values: a
// layer never stops the cycle to report, it appends and carries on.
#include <cstdint>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/core/stamp.h"

namespace coulomb {

enum class LayerId : std::uint8_t { Gate, Transfer, Predict, WorldModel, Decision, Count };
constexpr int kLayerCount = static_cast<int>(LayerId::Count);

enum class Channel : std::uint8_t { None, Vision, Encoders, Referee, Intranet, Motors, Kicker, Count };
constexpr int kChannelCount = static_cast<int>(Channel::Count);

enum class FaultKind : std::uint8_t {
  NotANumber,
  Infinite,
  OutOfRange,
  ImpossibleJump,
  PredictionDiscrepancy,
  CorruptDatagram,
  CorruptCommand,
  Overflow,
  Exception,
  MissedHeartbeat,
  OutOfSequence,  // a device datagram duplicated, overtaken on the way, or older than its deadline
  Count
};
constexpr int kFaultKindCount = static_cast<int>(FaultKind::Count);

struct FaultReport {
  Stamp stamp{};
  LayerId reporter{LayerId::Transfer};
  Channel channel{Channel::None};
  FaultKind kind{FaultKind::OutOfRange};
  std::int16_t slot{-1};  // world object slot the fault concerns, -1 if none
  double value{0.0};      // the offending value (distance, discrepancy, ...)
};

using FaultReports = BoundedVector<FaultReport, 48>;

}  // namespace coulomb
