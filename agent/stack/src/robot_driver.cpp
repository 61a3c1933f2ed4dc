#include "coulomb/stack/robot_driver.h"

namespace coulomb {

RobotDriver::RobotDriver(AgentStack& stack, const RobotDriverConfig& config, Trip on_trip, AfterCycle after_cycle)
    : stack_(stack), config_(config), on_trip_(std::move(on_trip)), after_cycle_(std::move(after_cycle)),
      epoch_(Clock::now()) {}

RobotDriver::~RobotDriver() { stop(); }

Stamp RobotDriver::now() const {
  return Stamp{std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - epoch_).count()};
}

void RobotDriver::start() {
  if (running_.exchange(true)) return;
  cycle_thread_ = std::thread([this] { cycle_loop(); });
  watchdog_thread_ = std::thread([this] { watchdog_loop(); });
}

void RobotDriver::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);  // under the lock: no waiter can miss the wake-up
    if (!running_.exchange(false)) return;
  }
  wake_.notify_all();
  if (cycle_thread_.joinable()) cycle_thread_.join();
  if (watchdog_thread_.joinable()) watchdog_thread_.join();
}

void RobotDriver::cycle_loop() {
  const auto period = std::chrono::microseconds(static_cast<std::int64_t>(config_.period * 1e6));
  auto next = Clock::now();
  while (running_.load()) {
    const Stamp start = now();
    cycle_started_us_.store(start.micros);
    try {
      stack_.cycle(start);
    } catch (...) {
      // The supervisor catches every layer's exceptions; one escaping it is a bug, but the
      // robot keeps cycling rather than losing its control loop.
      ++escaped_;
    }
    const Stamp end = now();
    ++cycles_;
    std::optional<LayerId> hung;
    bool tripped = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      cycle_started_us_.store(-1);
      std::swap(tripped, tripped_);
      hung = tripped_layer_;
      tripped_layer_.reset();
    }
    // Only this thread touches the stack: the restart happens here, after the cycle returned.
    if (tripped) stack_.report_overrun(hung, (end - start).seconds());
    if (after_cycle_) {
      try {
        after_cycle_(stack_);
      } catch (...) {
        ++escaped_;  // a report that could not be sent costs the report, not the control loop
      }
    }
    next += period;
    const auto now_time = Clock::now();
    if (next < now_time) next = now_time;  // overran: start the next cycle at once, don't burst
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_until(lock, next, [this] { return !running_.load(); });
  }
}

void RobotDriver::watchdog_loop() {
  const auto tick = std::chrono::microseconds(static_cast<std::int64_t>(config_.watchdog_timeout * 1e6 / 4));
  std::int64_t tripped_for = -1;  // the cycle already reported
  while (running_.load()) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, tick, [this] { return !running_.load(); });
    }
    const std::int64_t started = cycle_started_us_.load();
    if (started < 0 || started == tripped_for) continue;
    if ((now() - Stamp{started}).seconds() <= config_.watchdog_timeout) continue;
    tripped_for = started;
    const std::optional<LayerId> layer = stack_.supervisor().running();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (cycle_started_us_.load() != started) continue;  // that cycle returned meanwhile
      tripped_ = true;
      tripped_layer_ = layer;
    }
    ++trips_;
    if (on_trip_) on_trip_(layer);
  }
}

}  // namespace coulomb
