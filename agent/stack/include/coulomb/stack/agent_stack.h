#pragma once
// One robot's agent: the five layers wired into the control cycle of DESIGN §2, every call
// under the supervisor. The same stack runs on a robot (real gate) and in simulation
// (simulated gate), stepped by an explicit game clock.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "coulomb/decision/decision_layer.h"
#include "coulomb/decision/tree_reloader.h"
#include "coulomb/gate/gate.h"
#include "coulomb/params/team_file.h"
#include "coulomb/predict/predict_layer.h"
#include "coulomb/supervisor/checkpoint.h"
#include "coulomb/supervisor/event_log.h"
#include "coulomb/stack/drive_spec.h"
#include "coulomb/supervisor/supervisor.h"
#include "coulomb/transfer/transfer_layer.h"
#include "coulomb/world/world_model_layer.h"

namespace coulomb {

struct AgentConfig {
  DriveSpec drive;          // the robot: kinematics, motor profile, speed and kicker limits
  TransferConfig transfer;  // colour, player number, geometry and motors come from the team, here and `drive`
  PredictConfig predict;
  WorldModelConfig world;
  std::optional<Localization> localization;  // unset: the team file's <world-model>
  LowLevelModel low_level;  // speeds and kicker limits come from `drive`
  SupervisorConfig supervisor;
  Role role{Role::Player};
  std::uint8_t player_number{1};
  int tree_poll_cycles{30};     // check the tree file for changes once a second at 30 Hz
  std::string checkpoint_path;  // empty: checkpoints stay in memory; else resumed from at start
  // The player reports to its team over the intranet (World, BallOwning and DecisionVector
  // every cycle, Report every `health_report_cycles`): on a robot, and in the simulated match,
  // whose coach knows only what its players report.
  bool team_reports{false};
  int health_report_cycles{30};
};

// Everything one cycle produced: what `coulomb explain` prints and replay logs record.
struct CycleTrace {
  std::int64_t cycle{0};
  Stamp stamp{};
  ArplWorld world;
  TreeDecision decision;
  ChargeSet charges;
  FieldSet fields;
  PsiResult psi;
  MotionCommand motion;
  WheelSpeeds wheel_targets{};
  ActuatorCommand actuators;
  FaultReports faults;
  std::array<bool, kLayerCount> layer_ok{};
};

class AgentStack {
 public:
  // Loads the team's tree (ConfigError if it does not load) and opens the gate.
  AgentStack(const AgentConfig& config, TeamFile team, std::unique_ptr<Gate> gate);
  // A branch of `origin` (a branched match): every layer's state, θ, the supervisor's
  // counters, the event log and the newest checkpoint copied, on `gate` (opened here; the
  // caller copies its channels' state). Nothing is read from disk. A stack checkpointing to
  // a file is not branched (std::logic_error).
  AgentStack(const AgentStack& origin, std::unique_ptr<Gate> gate);

  const CycleTrace& cycle(Stamp now);
  const CycleTrace& trace() const { return trace_; }

  const TeamFile& team() const { return team_; }
  // Learners adjust θ between cycles (on a robot: from the cycle thread). ARPL bounds are
  // picked up at the next cycle.
  Theta& theta() { return team_.theta; }
  const DecisionTree& tree() const { return decision_.tree(); }
  // A learner picks the Local decision for some strategies (see LocalOverride).
  void set_local_override(const LocalOverride& o) { decision_.set_local_override(o); }
  const Supervisor& supervisor() const { return supervisor_; }  // running() is thread-safe
  const EventLog& events() const { return events_; }
  const ArplScale& arpl() const { return world_model_.scale(); }
  // The absolute world model's pose estimate; nullptr under ARPL, which has no pose.
  const PoseEstimate* world_pose() const { return world_model_.pose(); }
  // What the World Model layer was given last cycle: Transfer's observation, Predict's tracks.
  const Observation& observation() const { return transfer_.observation(); }
  const Prediction& prediction() const { return predict_.prediction(); }
  const TransferLayer& transfer() const { return transfer_; }
  const LowLevelModel& low_level() const { return decision_.model(); }

  // The watchdog saw `layer` overrun its cycle deadline (a hung driver call): log it and restart
  // the layer. Called on the cycle thread once the cycle has returned.
  // With no layer known (the overrun happened between layer calls) it is only logged.
  void report_overrun(std::optional<LayerId> layer, double seconds);

  // A robot stepped by a simulator (coulomb serve): its gate's lockstep clock gives each
  // cycle's stamp (Gate::wait_for_cycle). Between cycles only.
  bool stepped_by_clock() const { return gate_->has_cycle_clock(); }
  std::optional<Stamp> wait_for_cycle(double seconds) { return gate_->wait_for_cycle(seconds); }
  std::optional<std::uint16_t> listening_port(const std::string& channel) const { return gate_->listening_port(channel); }

  // Writes the checkpoint now and waits until it is on disk, as a robot shutting down does;
  // call it between cycles only.
  void checkpoint_now();
  // Commands the wheels to stand still and the kicker and handler off, through the gate's
  // outputs: the last command of a robot shutting down. Between cycles only.
  void stop_motors();

  // The next `count` calls into `layer` throw: fault injection for tests and experiments.
  void inject_exception(LayerId layer, int count) { injected_[static_cast<std::size_t>(layer)] += count; }

 private:
  void supervise_layers();
  void maybe_throw(LayerId layer);
  void poll_tree();
  TeamReport team_report(const CycleTrace& t) const;
  AgentCheckpoint make_checkpoint() const;
  void restore_layer(LayerId layer, bool with_ball);
  void restore(const AgentCheckpoint& checkpoint, bool with_ball);
  void save_checkpoint(Stamp now);
  void restart_stack();

  AgentConfig config_;
  TeamFile team_;
  std::unique_ptr<Gate> gate_;
  EventLog events_;
  Supervisor supervisor_;
  CheckpointStore checkpoints_;
  TreeReloader reloader_;
  TransferLayer transfer_;
  PredictLayer predict_;
  WorldModelLayer world_model_;
  DecisionLayer decision_;

  RawPercepts percepts_;
  Observation fallback_observation_;
  CycleTrace trace_;
  std::array<int, kLayerCount> injected_{};
  Stamp last_stamp_{};
  Stamp last_checkpoint_{};
  std::int64_t cycles_{0};
  std::uint64_t faults_seen_{0};  // every FaultReport of the cycles before: the Report datagram's count
};

}  // namespace coulomb
