#pragma once
// The Transfer layer (thesis §2.2, §5.2): parses raw percepts into the standard Observation,
// filters noise, refuses what cannot be true (NaN, Inf, out of range, impossible jumps, corrupt
// datagrams) with a FaultReport, and encodes motion commands into wheel speeds.
#include <array>

#include "coulomb/core/angle.h"
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/fault_report.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/protocol/observation.h"
#include "coulomb/protocol/raw_percepts.h"
#include "coulomb/transfer/omni_wheel.h"
#include "coulomb/transfer/referee_state.h"

namespace coulomb {

struct TransferConfig {
  TeamColor color{TeamColor::Magenta};
  std::uint8_t player_number{1};
  OmniGeometry geometry;
  MotorProfile motors;
  double max_vision_range{25.0};   // m: beyond an MSL hall's diagonal nothing can be seen
  double max_ball_speed{12.0};     // m/s: jump test for the ball
  double max_robot_speed{4.5};     // m/s: jump test for robots (MSL robots reach about 4)
  double jump_margin{0.4};         // m of measurement noise tolerated on top ...
  double jump_margin_per_m{0.15};  // ... plus this per metre of distance (omni-vision noise grows with it)
  double odometry_slip{0.25};      // fraction of max_robot_speed odometry may be off (wheel slip)
  int jump_reject_limit{3};        // after this many rejections in a row the object really moved
  int median_window{3};            // vision median filter length for single objects (1 = off)
  double association_gate{1.2};    // m: a robot detection farther than this from a slot is new
  double memory_lifetime{0.5};     // s: slot history older than this is forgotten
};

class TransferLayer {
 public:
  explicit TransferLayer(const TransferConfig& config);

  const Observation& parse(const RawPercepts& raw, FaultReports& faults);
  ActuatorCommand encode(const MotionCommand& command, double dt, FaultReports& faults);
  // The player's report to its team, as intranet datagrams in `out.intranet` (replacing any).
  void report_to_team(const TeamReport& report, ActuatorCommand& out) const;

  const GameState& game() const { return referee_.state(); }
  const Observation& observation() const { return observation_; }  // the last parse's
  void restore_game(const GameState& game) { referee_.restore(game); }
  const WheelSpeeds& last_wheel_targets() const { return wheel_targets_; }
  const OmniKinematics& kinematics() const { return kinematics_; }
  const TransferConfig& config() const { return config_; }
  void restart();

 private:
  struct SlotMemory {
    bool valid{false};
    Vec2 last{0.0, 0.0};  // last accepted raw position, agent frame (ego-compensated)
    Stamp stamp{};
    int rejections{0};
    std::array<Vec2, 3> history{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
    int history_size{0};
  };

  void parse_encoders(const RawPercepts& raw, FaultReports& faults);
  void ego_compensate(double dt);
  void parse_vision(const RawPercepts& raw, double dt, FaultReports& faults);
  void accept_single(int slot, const Vec2& p, Stamp now, double max_speed, double dt, FaultReports& faults);
  void associate(ObjectKind kind, const Vec2* detections, int count, Stamp now, FaultReports& faults);
  void parse_datagrams(const RawPercepts& raw, FaultReports& faults);

  TransferConfig config_;
  OmniKinematics kinematics_;
  WheelProfiler profiler_;
  RefereeState referee_;
  std::array<SlotMemory, kSlotCount> memory_{};
  Stamp last_stamp_{};
  bool has_last_stamp_{false};
  bool relocated_{false};
  WheelSpeeds wheel_targets_{};
  Observation observation_;
};

}  // namespace coulomb
