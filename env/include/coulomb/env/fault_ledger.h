#pragma once
// Follows every fault injected into a match through the Exception Handler (thesis fig. 6.1):
// whether the robot's supervisor saw it, what it restarted, and how many cycles passed until
// the robot was healthy again. Observe the match after every step.
//
// An event (fault report, exception, missed heartbeat, restart, escalation) of a robot belongs
// to the injected window of that robot it falls in, or up to kFaultGrace after it; others are
// the background (noise the agents report without an injected fault). A window is detected by
// an event that answers its kind (fault_detected_by): the sensors' noise makes fault reports
// every second, so any report in the window would detect everything by chance. Healthy: the
// robot has power, every layer's call succeeded this cycle and its camera sees something.
#include <array>
#include <cstdint>
#include <vector>

#include "coulomb/env/match.h"

namespace coulomb {

constexpr double kFaultGrace = 1.0;  // s after a window in which the handler's events still count for it

// What a minute of a match held, per robot-team total: the rows of fig. 6.1.
enum class LedgerCount : std::uint8_t { Faults, Exceptions, MissedHeartbeats, LayerRestarts, StackRestarts, Count };
constexpr int kLedgerCounts = static_cast<int>(LedgerCount::Count);
const char* ledger_count_name(LedgerCount c);

// Whether `event` is the handler answering a fault of `window`'s kind: a restart, escalation or
// missed heartbeat for any; for a camera loss nothing more, for corrupt frames a NaN, infinite
// or out-of-range report, for a motor fault a report on the motors or encoders, for an
// intranet loss one on the intranet, for an exception an exception in its layer.
bool fault_detected_by(const FaultWindow& window, const Event& event);

struct FaultOutcome {
  FaultWindow window;  // its robot: one robot (a window on `all` is one outcome per robot)
  bool detected{false};    // the robot's handler recorded an event in it that answers its kind
  bool recovered{false};   // healthy again after it, before the match ended
  // Cycles from the first cycle after the window (an exception: the cycle it is thrown in) to
  // the first healthy one, by the match's own clock (Match::cycle_time); -1: never healthy.
  std::int64_t recovery_cycles{-1};
  std::size_t events_in_window{0};  // every handler event of the robot in it (noise too)
  std::size_t events{0};            // of them: those that answer its kind (fault_detected_by)
  std::size_t layer_restarts{0}, stack_restarts{0};
  std::array<std::size_t, kLayerCount> restarts_by_layer{};
};

class FaultLedger {
 public:
  explicit FaultLedger(const MatchConfig& config);
  void observe(const Match& match);

  const std::vector<FaultOutcome>& outcomes() const { return outcomes_; }
  // Events that fell in no injected window, per kind.
  const std::array<std::size_t, kLedgerCounts>& background() const { return background_; }
  // The background's fault reports by kind: the noise a detection must stand out from.
  const std::array<std::size_t, kFaultKindCount>& background_faults() const { return background_faults_; }
  // Per minute of the match clock, every event by kind (injected or not).
  const std::vector<std::array<std::size_t, kLedgerCounts>>& per_minute() const { return per_minute_; }

 private:
  void count(const Event& e, int robot, double t);

  std::vector<FaultOutcome> outcomes_;
  std::vector<int> robot_of_;       // per outcome
  std::vector<double> end_of_;      // per outcome: when recovery is measured from
  std::vector<std::int64_t> start_cycle_;  // per outcome: the first cycle at or after end_of_ (-1: not yet)
  std::int64_t cycle_{0};          // cycles observed
  std::array<const AgentStack*, kRobots> stack_{};  // the stack last seen: a new one (power on) starts its log again
  std::array<std::size_t, kRobots> seen_{};          // its events already counted
  std::array<std::size_t, kLedgerCounts> background_{};
  std::array<std::size_t, kFaultKindCount> background_faults_{};
  std::vector<std::array<std::size_t, kLedgerCounts>> per_minute_;
};

}  // namespace coulomb
