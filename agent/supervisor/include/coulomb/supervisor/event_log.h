#pragma once
// Structured events of the Exception Handler: every fault, exception, restart, escalation,
// checkpoint and tree reload, with the cycle and game time it happened at.
#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "coulomb/core/stamp.h"
#include "coulomb/protocol/fault_report.h"

namespace coulomb {

enum class EventKind : std::uint8_t {
  Fault,
  Exception,
  MissedHeartbeat,
  Restart,
  Escalation,
  CheckpointSaved,
  CheckpointRestored,
  TreeReloaded,
  TreeRejected,
  Count
};
const char* to_string(EventKind kind);

struct Event {
  std::int64_t cycle{0};
  Stamp stamp{};
  EventKind kind{EventKind::Fault};
  LayerId layer{LayerId::Gate};
  Channel channel{Channel::None};
  FaultKind fault{FaultKind::Exception};
  std::int16_t slot{-1};
  double value{0.0};
  std::string detail;
};

class EventLog {
 public:
  // Keeps the newest `capacity` events; counts every one ever recorded.
  explicit EventLog(std::size_t capacity = 4096) : capacity_(capacity) {}

  void record(Event event);
  const std::deque<Event>& events() const { return events_; }  // oldest first
  std::size_t count(EventKind kind) const { return counts_[static_cast<std::size_t>(kind)]; }
  std::size_t count(EventKind kind, LayerId layer) const;
  // Fault events by what was wrong and by the channel it came in on.
  std::size_t faults(FaultKind kind) const { return faults_by_kind_[static_cast<std::size_t>(kind)]; }
  std::size_t faults(Channel channel) const { return faults_by_channel_[static_cast<std::size_t>(channel)]; }
  std::size_t total() const { return total_; }
  // One JSON object per line, for logs and replays.
  static std::string to_json_line(const Event& event);

 private:
  std::size_t capacity_;
  std::deque<Event> events_;
  std::array<std::size_t, static_cast<std::size_t>(EventKind::Count)> counts_{};
  std::array<std::array<std::size_t, kLayerCount>, static_cast<std::size_t>(EventKind::Count)> by_layer_{};
  std::array<std::size_t, kFaultKindCount> faults_by_kind_{};
  std::array<std::size_t, kChannelCount> faults_by_channel_{};
  std::size_t total_{0};
};

}  // namespace coulomb
