#pragma once
// The Exception Handler (thesis §2, fig. 2.1): every layer call runs under it. It catches
// exceptions, receives FaultReports, watches a heartbeat per layer, restarts only the failed
// layer (and the layers whose state depends on it), and escalates to a whole-stack restart
// from the last checkpoint after more than max_restarts restarts within restart_window —
// Erlang's one-for-one / rest-for-one with restart intensity. Time is the game clock passed
// in, so a simulated match stays deterministic.
#include <array>
#include <atomic>
#include <deque>
#include <exception>
#include <functional>
#include <optional>
#include <vector>

#include "coulomb/protocol/fault_report.h"
#include "coulomb/supervisor/event_log.h"

namespace coulomb {

struct SupervisorConfig {
  int max_restarts{5};          // more restarts than this ...
  double restart_window{10.0};  // ... within this many seconds: restart the whole stack
  std::array<double, kLayerCount> heartbeat_timeout{{0.5, 0.5, 0.5, 0.5, 0.5}};  // s; <= 0 disables
  int fault_limit{15};          // more faults than this from one channel ...
  double fault_window{1.0};     // ... within this many seconds: restart the layer behind it
  double checkpoint_interval{1.0};  // s between checkpoints of the last recorded state
};

class Supervisor {
 public:
  using Action = std::function<void()>;

  Supervisor(const SupervisorConfig& config, EventLog& log);

  // `dependants` restart with the layer (rest-for-one): their state is built on its state.
  void add_layer(LayerId layer, Action restart, std::vector<LayerId> dependants = {});
  // Restarts every layer and restores the last checkpoint.
  void set_stack_restart(Action restart_stack) { restart_stack_ = std::move(restart_stack); }

  void begin_cycle(std::int64_t cycle, Stamp now);
  // Runs one layer call; an exception is logged, the layer restarted, and false returned so
  // the caller uses the layer's fallback output this cycle.
  template <typename Body>
  bool run(LayerId layer, Body&& body) {
    running_.store(static_cast<int>(layer), std::memory_order_relaxed);
    bool ok = false;
    try {
      body();
      ok = true;
    } catch (const std::exception& e) {
      on_exception(layer, e.what());
    } catch (...) {
      on_exception(layer, "unknown exception");
    }
    running_.store(kNotRunning, std::memory_order_relaxed);
    return ok;
  }
  // The layer inside run() right now, for a watchdog on another thread; nullopt between calls.
  std::optional<LayerId> running() const {
    const int layer = running_.load(std::memory_order_relaxed);
    if (layer == kNotRunning) return std::nullopt;
    return static_cast<LayerId>(layer);
  }
  void beat(LayerId layer) {
    last_beat_[static_cast<std::size_t>(layer)] = now_;
    missed_streak_[static_cast<std::size_t>(layer)] = 0;
  }
  void report(const FaultReports& faults);
  // Heartbeat checks; call once at the end of every cycle.
  void end_cycle();

  std::size_t restarts(LayerId layer) const { return restarts_[static_cast<std::size_t>(layer)]; }
  std::size_t escalations() const { return escalations_; }
  const SupervisorConfig& config() const { return config_; }

  // Restarts one layer as if it had failed (fault injection, operator command).
  void restart(LayerId layer, const std::string& why);

  // A branched match: this supervisor goes on from `other`'s counters, clocks and streaks,
  // keeping its own log and restart actions (they act on its own stack). Between cycles only.
  void continue_from(const Supervisor& other);

 private:
  void on_exception(LayerId layer, const std::string& what);
  void escalate(const std::string& why);
  bool attempt(LayerId layer);  // runs a restart action; false (logged) if it threw
  static LayerId layer_behind(Channel channel);

  static constexpr int kNotRunning = -1;

  SupervisorConfig config_;
  EventLog& log_;
  std::atomic<int> running_{kNotRunning};
  std::array<Action, kLayerCount> restart_{};
  std::array<std::vector<LayerId>, kLayerCount> dependants_{};
  Action restart_stack_;
  std::array<Stamp, kLayerCount> last_beat_{};
  std::array<std::size_t, kLayerCount> restarts_{};
  std::array<int, kLayerCount> missed_streak_{};  // heartbeat restarts since the last beat
  std::deque<Stamp> recent_restarts_;
  std::array<std::deque<Stamp>, 8> recent_faults_{};  // by Channel
  std::array<Stamp, 8> last_flood_restart_{{Stamp{-1000000000}, Stamp{-1000000000}, Stamp{-1000000000}, Stamp{-1000000000},
                                            Stamp{-1000000000}, Stamp{-1000000000}, Stamp{-1000000000}, Stamp{-1000000000}}};
  std::size_t escalations_{0};
  bool escalating_{false};
  std::int64_t cycle_{0};
  Stamp now_{};
  bool started_{false};
};

}  // namespace coulomb
