#include "coulomb/supervisor/supervisor.h"

#include <algorithm>

#include "coulomb/protocol/names.h"

namespace coulomb {

Supervisor::Supervisor(const SupervisorConfig& config, EventLog& log) : config_(config), log_(log) {}

void Supervisor::add_layer(LayerId layer, Action restart, std::vector<LayerId> dependants) {
  restart_[static_cast<std::size_t>(layer)] = std::move(restart);
  dependants_[static_cast<std::size_t>(layer)] = std::move(dependants);
}

void Supervisor::begin_cycle(std::int64_t cycle, Stamp now) {
  cycle_ = cycle;
  now_ = now;
  if (!started_) {
    last_beat_.fill(now);  // every layer gets one timeout of grace at start
    started_ = true;
  }
}

LayerId Supervisor::layer_behind(Channel channel) {
  // Commands are produced by the Decision layer; everything else comes in through the Gate.
  return channel == Channel::Motors || channel == Channel::Kicker ? LayerId::Decision : LayerId::Gate;
}

void Supervisor::report(const FaultReports& faults) {
  for (const FaultReport& f : faults) {
    log_.record({cycle_, f.stamp, EventKind::Fault, f.reporter, f.channel, f.kind, f.slot, f.value, ""});
    // Only input-channel data (Transfer, Predict) and commands indict a device; what the
    // Decision layer reports about the data it was given is logged, not acted on.
    if (f.channel == Channel::None || f.reporter == LayerId::Decision) continue;
    // The team intranet is a shared network: refused datagrams there are other hosts' (or a
    // forger's), which no Gate restart stops, and acting on them would let anyone who can
    // reach the port restart the robot. They are logged and counted, not acted on.
    if (f.channel == Channel::Intranet) continue;
    auto& recent = recent_faults_[static_cast<std::size_t>(f.channel)];
    recent.push_back(now_);
    while (!recent.empty() && (now_ - recent.front()).seconds() > config_.fault_window) recent.pop_front();
    // One flood restarts the device once: faults during the next window are its aftermath.
    Stamp& last = last_flood_restart_[static_cast<std::size_t>(f.channel)];
    if (static_cast<int>(recent.size()) > config_.fault_limit && (now_ - last).seconds() > config_.fault_window) {
      recent.clear();
      last = now_;
      restart(layer_behind(f.channel), std::string("too many faults on channel ") + to_string(f.channel));
    }
  }
}

void Supervisor::end_cycle() {
  for (int i = 0; i < kLayerCount; ++i) {
    const auto index = static_cast<std::size_t>(i);
    // A restart that did not bring the heartbeat back is retried with a doubling wait: an
    // unplugged camera is retried, not escalated into a whole-stack restart that cannot fix it.
    const double timeout = config_.heartbeat_timeout[index] * static_cast<double>(1 << std::min(missed_streak_[index], 4));
    if (timeout <= 0.0 || (now_ - last_beat_[index]).seconds() <= timeout) continue;
    const auto layer = static_cast<LayerId>(i);
    log_.record({cycle_, now_, EventKind::MissedHeartbeat, layer, Channel::None, FaultKind::MissedHeartbeat, -1,
                 (now_ - last_beat_[index]).seconds(), "no heartbeat"});
    ++missed_streak_[index];
    restart(layer, "missed heartbeat");
  }
}

void Supervisor::on_exception(LayerId layer, const std::string& what) {
  log_.record({cycle_, now_, EventKind::Exception, layer, Channel::None, FaultKind::Exception, -1, 0.0, what});
  restart(layer, "exception: " + what);
}

void Supervisor::restart(LayerId layer, const std::string& why) {
  const auto i = static_cast<std::size_t>(layer);
  ++restarts_[i];
  log_.record({cycle_, now_, EventKind::Restart, layer, Channel::None, FaultKind::Exception, -1, 0.0, why});
  bool restarted = attempt(layer);
  last_beat_[i] = now_;
  for (LayerId d : dependants_[i]) {
    const auto j = static_cast<std::size_t>(d);
    log_.record({cycle_, now_, EventKind::Restart, d, Channel::None, FaultKind::Exception, -1, 0.0,
                 std::string("depends on ") + to_string(layer)});
    restarted = attempt(d) && restarted;
    last_beat_[j] = now_;
  }
  recent_restarts_.push_back(now_);
  while (!recent_restarts_.empty() && (now_ - recent_restarts_.front()).seconds() > config_.restart_window)
    recent_restarts_.pop_front();
  if (!restarted) {
    escalate(std::string("restart of ") + to_string(layer) + " failed");
  } else if (static_cast<int>(recent_restarts_.size()) > config_.max_restarts) {
    escalate(std::to_string(recent_restarts_.size()) + " restarts within " + std::to_string(config_.restart_window) + " s");
  }
}

bool Supervisor::attempt(LayerId layer) {
  const auto i = static_cast<std::size_t>(layer);
  if (!restart_[i]) return true;
  try {
    restart_[i]();
    return true;
  } catch (const std::exception& e) {
    log_.record({cycle_, now_, EventKind::Exception, layer, Channel::None, FaultKind::Exception, -1, 0.0,
                 std::string("restart failed: ") + e.what()});
  } catch (...) {
    log_.record({cycle_, now_, EventKind::Exception, layer, Channel::None, FaultKind::Exception, -1, 0.0,
                 "restart failed: unknown exception"});
  }
  return false;
}

void Supervisor::escalate(const std::string& why) {
  ++escalations_;
  recent_restarts_.clear();
  log_.record({cycle_, now_, EventKind::Escalation, LayerId::Gate, Channel::None, FaultKind::Exception, -1, 0.0, why});
  if (escalating_) return;  // a failure inside the stack restart must not recurse
  escalating_ = true;
  try {
    if (restart_stack_) restart_stack_();
  } catch (const std::exception& e) {
    log_.record({cycle_, now_, EventKind::Exception, LayerId::Gate, Channel::None, FaultKind::Exception, -1, 0.0,
                 std::string("stack restart failed: ") + e.what()});
  } catch (...) {
    log_.record({cycle_, now_, EventKind::Exception, LayerId::Gate, Channel::None, FaultKind::Exception, -1, 0.0,
                 "stack restart failed: unknown exception"});
  }
  escalating_ = false;
  last_beat_.fill(now_);
}

void Supervisor::continue_from(const Supervisor& other) {
  last_beat_ = other.last_beat_;
  restarts_ = other.restarts_;
  missed_streak_ = other.missed_streak_;
  recent_restarts_ = other.recent_restarts_;
  recent_faults_ = other.recent_faults_;
  last_flood_restart_ = other.last_flood_restart_;
  escalations_ = other.escalations_;
  escalating_ = other.escalating_;
  cycle_ = other.cycle_;
  now_ = other.now_;
  started_ = other.started_;
}

}  // namespace coulomb
