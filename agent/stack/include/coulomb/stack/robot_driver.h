#pragma once
// The robot's driver of an AgentStack (DESIGN §2): the control cycle runs in its own thread at
// a fixed period on the monotonic clock, and a watchdog thread watches it. A cycle that
// overruns its deadline (a driver call that hangs) trips the watchdog: `on_trip` runs at once
// on the watchdog thread (wire it to a motor emergency stop that does not go through the hung
// stack), and when the cycle finally returns, the layer that hung is logged and restarted.
// In simulation the stack is stepped synchronously instead, so matches stay deterministic.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "coulomb/stack/agent_stack.h"

namespace coulomb {

struct RobotDriverConfig {
  double period{1.0 / 30.0};     // s between cycle starts
  double watchdog_timeout{0.2};  // s a cycle may take before the watchdog trips
};

class RobotDriver {
 public:
  using Trip = std::function<void(std::optional<LayerId> hung_layer)>;
  // Runs on the cycle thread after every cycle, the stack at rest (a robot telling its
  // simulator what it decided, coulomb serve --realtime).
  using AfterCycle = std::function<void(const AgentStack& stack)>;

  RobotDriver(AgentStack& stack, const RobotDriverConfig& config, Trip on_trip = {}, AfterCycle after_cycle = {});
  ~RobotDriver();
  RobotDriver(const RobotDriver&) = delete;
  RobotDriver& operator=(const RobotDriver&) = delete;

  void start();
  void stop();  // waits for the running cycle to return

  std::size_t cycles() const { return cycles_.load(); }
  std::size_t trips() const { return trips_.load(); }
  std::size_t escaped_exceptions() const { return escaped_.load(); }

 private:
  using Clock = std::chrono::steady_clock;
  void cycle_loop();
  void watchdog_loop();
  Stamp now() const;

  AgentStack& stack_;
  RobotDriverConfig config_;
  Trip on_trip_;
  AfterCycle after_cycle_;
  Clock::time_point epoch_;
  std::thread cycle_thread_, watchdog_thread_;
  std::atomic<bool> running_{false};
  std::atomic<std::int64_t> cycle_started_us_{-1};  // -1: between cycles
  std::atomic<std::size_t> cycles_{0}, trips_{0}, escaped_{0};
  std::optional<LayerId> tripped_layer_;  // written by the watchdog under mutex_
  bool tripped_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace coulomb
