#include "coulomb/supervisor/event_log.h"

#include <cmath>
#include <cstdio>

#include "coulomb/protocol/names.h"

namespace coulomb {

const char* to_string(EventKind kind) {
  static constexpr std::array<const char*, static_cast<std::size_t>(EventKind::Count)> names{
      "Fault",      "Exception",          "MissedHeartbeat", "Restart",     "Escalation",
      "CheckpointSaved", "CheckpointRestored", "TreeReloaded", "TreeRejected"};
  const auto i = static_cast<std::size_t>(kind);
  return i < names.size() ? names[i] : "?";
}

void EventLog::record(Event event) {
  ++counts_[static_cast<std::size_t>(event.kind)];
  ++by_layer_[static_cast<std::size_t>(event.kind)][static_cast<std::size_t>(event.layer)];
  if (event.kind == EventKind::Fault) {
    ++faults_by_kind_[static_cast<std::size_t>(event.fault)];
    ++faults_by_channel_[static_cast<std::size_t>(event.channel)];
  }
  ++total_;
  if (capacity_ == 0) return;
  if (events_.size() == capacity_) events_.pop_front();
  events_.push_back(std::move(event));
}

std::size_t EventLog::count(EventKind kind, LayerId layer) const {
  return by_layer_[static_cast<std::size_t>(kind)][static_cast<std::size_t>(layer)];
}

std::string EventLog::to_json_line(const Event& e) {
  std::string detail;
  for (char c : e.detail) {
    if (c == '"' || c == '\\') detail += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      detail += ' ';
      continue;
    }
    detail += c;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "{\"cycle\":%lld,\"t\":%.6f,\"event\":\"%s\",\"layer\":\"%s\",\"channel\":\"%s\",\"fault\":\"%s\","
                "\"slot\":%d,\"value\":",
                static_cast<long long>(e.cycle), e.stamp.seconds(), to_string(e.kind), to_string(e.layer),
                to_string(e.channel), to_string(e.fault), e.slot);
  char value[40] = "null";  // JSON has no NaN or Infinity
  if (std::isfinite(e.value)) std::snprintf(value, sizeof value, "%.17g", e.value);
  return std::string(buf) + value + ",\"detail\":\"" + detail + "\"}";
}

}  // namespace coulomb
