#include "coulomb/env/fault_ledger.h"

#include <cmath>

namespace coulomb {

const char* ledger_count_name(LedgerCount c) {
  switch (c) {
    case LedgerCount::Faults: return "faults";
    case LedgerCount::Exceptions: return "exceptions";
    case LedgerCount::MissedHeartbeats: return "missed_heartbeats";
    case LedgerCount::LayerRestarts: return "layer_restarts";
    case LedgerCount::StackRestarts: return "stack_restarts";
    case LedgerCount::Count: break;
  }
  return "?";
}

FaultLedger::FaultLedger(const MatchConfig& config) {
  for (const FaultWindow& w : config.faults) {
    for (int r = 0; r < kRobots; ++r) {
      if (w.robot >= 0 && w.robot != r) continue;
      FaultOutcome o;
      o.window = w;
      o.window.robot = r;
      outcomes_.push_back(o);
      robot_of_.push_back(r);
      // An exception is one event at the window's first cycle: recovery counts from there.
      end_of_.push_back(w.type == FaultType::LayerException ? w.from : w.to);
      start_cycle_.push_back(-1);
    }
  }
}

namespace {
int ledger_index(EventKind kind) {
  switch (kind) {
    case EventKind::Fault: return static_cast<int>(LedgerCount::Faults);
    case EventKind::Exception: return static_cast<int>(LedgerCount::Exceptions);
    case EventKind::MissedHeartbeat: return static_cast<int>(LedgerCount::MissedHeartbeats);
    case EventKind::Restart: return static_cast<int>(LedgerCount::LayerRestarts);
    case EventKind::Escalation: return static_cast<int>(LedgerCount::StackRestarts);
    default: return -1;  // checkpoints and tree reloads are no errors
  }
}
}  // namespace

bool fault_detected_by(const FaultWindow& w, const Event& e) {
  if (e.kind == EventKind::Restart || e.kind == EventKind::Escalation || e.kind == EventKind::MissedHeartbeat) return true;
  switch (w.type) {
    case FaultType::CameraLoss: return false;
    case FaultType::CorruptVision:
      return e.kind == EventKind::Fault &&
             (e.fault == FaultKind::NotANumber || e.fault == FaultKind::Infinite || e.fault == FaultKind::OutOfRange);
    case FaultType::MotorFault:
      return e.kind == EventKind::Fault && (e.channel == Channel::Motors || e.channel == Channel::Encoders);
    case FaultType::IntranetLoss: return e.kind == EventKind::Fault && e.channel == Channel::Intranet;
    case FaultType::LayerException: return e.kind == EventKind::Exception && e.layer == w.layer;
    case FaultType::PowerFailure: return e.kind == EventKind::CheckpointRestored;
  }
  return false;
}

void FaultLedger::count(const Event& e, int robot, double t) {
  const int k = ledger_index(e.kind);
  if (k < 0) return;
  const auto minute = static_cast<std::size_t>(std::max(0.0, std::floor(t / 60.0)));
  if (per_minute_.size() <= minute) per_minute_.resize(minute + 1);
  ++per_minute_[minute][static_cast<std::size_t>(k)];
  bool attributed = false;
  for (std::size_t i = 0; i < outcomes_.size(); ++i) {
    FaultOutcome& o = outcomes_[i];
    if (robot_of_[i] != robot || t < o.window.from - 1e-9 || t >= o.window.to + kFaultGrace) continue;
    attributed = true;
    ++o.events_in_window;
    if (fault_detected_by(o.window, e)) {
      o.detected = true;
      ++o.events;
    }
    if (e.kind == EventKind::Restart) {
      ++o.layer_restarts;
      ++o.restarts_by_layer[static_cast<std::size_t>(e.layer)];
    }
    if (e.kind == EventKind::Escalation) ++o.stack_restarts;
  }
  if (!attributed) {
    ++background_[static_cast<std::size_t>(k)];
    if (e.kind == EventKind::Fault) ++background_faults_[static_cast<std::size_t>(e.fault)];
  }
}

void FaultLedger::observe(const Match& match) {
  // The cycle just played, judged as the match judged its faults: t >= from, t < to.
  const double now = match.cycle_time();
  for (std::size_t k = 0; k < outcomes_.size(); ++k)
    if (start_cycle_[k] < 0 && now >= end_of_[k]) start_cycle_[k] = cycle_;
  for (int r = 0; r < kRobots; ++r) {
    const auto i = static_cast<std::size_t>(r);
    if (match.robot_down(r)) {
      stack_[i] = nullptr;
      continue;  // no power: not healthy, and no log to read
    }
    const AgentStack& a = match.agent(r);
    if (&a != stack_[i]) {  // booted again: a new log
      if (stack_[i] == nullptr && a.events().count(EventKind::CheckpointRestored) > 0)
        for (std::size_t k = 0; k < outcomes_.size(); ++k)  // the power cut it resumed from
          if (robot_of_[k] == r && outcomes_[k].window.type == FaultType::PowerFailure && outcomes_[k].window.to <= now &&
              !outcomes_[k].detected) {
            outcomes_[k].detected = true;
            ++outcomes_[k].events;  // the restore is the event that answers it
          }
      stack_[i] = &a;
      seen_[i] = 0;
    }
    if (a.events().total() < seen_[i]) seen_[i] = 0;  // a new log at the old one's address
    const std::deque<Event>& events = a.events().events();
    const std::size_t fresh = a.events().total() - seen_[i];
    const std::size_t first = fresh >= events.size() ? 0 : events.size() - fresh;  // older ones left the log unread
    for (std::size_t k = first; k < events.size(); ++k) count(events[k], r, events[k].stamp.seconds());
    seen_[i] = a.events().total();

    const CycleTrace& trace = a.trace();
    bool healthy = true;
    for (const bool ok : trace.layer_ok) healthy = healthy && ok;
    bool sees = false;
    for (const ArplObject& o : trace.world.objects) sees = sees || o.visible;
    healthy = healthy && sees;
    for (std::size_t k = 0; k < outcomes_.size(); ++k) {
      FaultOutcome& o = outcomes_[k];
      if (robot_of_[k] != r || o.recovered || !healthy || start_cycle_[k] < 0) continue;
      o.recovered = true;
      o.recovery_cycles = cycle_ - start_cycle_[k];
    }
  }
  ++cycle_;
}

}  // namespace coulomb
