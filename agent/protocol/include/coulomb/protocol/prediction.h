#pragma once
// Predict -> World Model / Decision: every object's filtered state now and n steps ahead.
#include <array>
#include <cstdint>

#include "coulomb/core/angle.h"
#include "coulomb/core/stamp.h"
#include "coulomb/protocol/object_kind.h"
#include "coulomb/protocol/version.h"

namespace coulomb {

enum class TrackSource : std::uint8_t {
  None,       // never seen, or lost for longer than the track lifetime
  Measured,   // this cycle's measurement, accepted
  Replaced,   // this cycle's measurement was rejected: mean of last valid and predicted
  Predicted,  // not seen this cycle: coasting on the filter
  Count
};
constexpr int kTrackSourceCount = static_cast<int>(TrackSource::Count);

struct TrackedObject {
  TrackSource source{TrackSource::None};
  Polar now{};        // best estimate for this cycle
  Polar ahead{};      // predicted n steps ahead
  Vec2 velocity{0.0, 0.0};  // object's world velocity expressed in the agent frame, m/s
  double age{0.0};    // seconds since the last accepted measurement
  double noise_factor{0.0};  // running mean of normalised discrepancy; 0 = clean
};

struct Prediction {
  std::uint16_t version{kProtocolVersion};
  Stamp stamp{};
  int steps_ahead{0};
  std::array<TrackedObject, kSlotCount> objects{};
  double noise_factor{0.0};  // worst of the point objects' factors
};

}  // namespace coulomb
