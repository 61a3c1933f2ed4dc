#include "coulomb/stack/agent_stack.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "coulomb/protocol/names.h"
#include "coulomb/world/ball_owner.h"

namespace coulomb {
namespace {

TransferConfig transfer_config(const AgentConfig& c, const TeamFile& team) {
  TransferConfig t = c.transfer;
  t.color = team.color;
  t.player_number = c.player_number;
  t.geometry = c.drive.geometry;
  t.motors = c.drive.motors;
  return t;
}

WorldModelConfig world_config(const AgentConfig& c, const TeamFile& team) {
  WorldModelConfig w = c.world;
  w.player_number = c.player_number;
  // The team chooses how its world is placed; a robot's own config may say otherwise.
  w.localization.method = c.localization.value_or(team.localization);
  // Each robot's particle filter draws from its own generator.
  w.localization.seed = c.world.localization.seed * 1000003ULL + c.player_number;
  w.absolute.ball_lifetime = c.predict.ball_lifetime;
  w.absolute.robot_lifetime = c.predict.robot_lifetime;
  w.absolute.ahead_seconds = c.predict.steps_ahead * c.predict.cycle_period;
  return w;
}

}  // namespace

AgentStack::AgentStack(const AgentConfig& config, TeamFile team, std::unique_ptr<Gate> gate)
    : config_(config),
      team_(std::move(team)),
      gate_(std::move(gate)),
      supervisor_(config.supervisor, events_),
      checkpoints_(config.checkpoint_path),
      reloader_(team_.tree_path, config.tree_poll_cycles),
      transfer_(transfer_config(config, team_)),
      predict_(config.predict),
      world_model_(world_config(config, team_), ArplScale(team_.theta.arpl(ArplParam::Tangent), team_.theta.arpl(ArplParam::Farthest)),
                   config.role, 0, static_cast<int>(team_.theta.strategies().size())),
      decision_(reloader_.load_initial(team_.theta), team_.theta, low_level_for(config.drive, config.low_level)) {
  if (!gate_) throw std::invalid_argument("AgentStack needs a gate");
  gate_->open();
  supervise_layers();
  // A robot that rebooted resumes from the last recorded state on disk, if it is intact.
  if (!config_.checkpoint_path.empty()) {
    std::string error;
    if (const auto saved = checkpoints_.load(&error)) {
      restore(*saved, true);
      events_.record({0, Stamp{}, EventKind::CheckpointRestored, LayerId::Gate, Channel::None, FaultKind::Exception, -1,
                      0.0, "resumed from " + config_.checkpoint_path});
    }
  }
}

AgentStack::AgentStack(const AgentStack& origin, std::unique_ptr<Gate> gate)
    : config_(origin.config_),
      team_(origin.team_),
      gate_(std::move(gate)),
      events_(origin.events_),
      supervisor_(origin.config_.supervisor, events_),
      checkpoints_(),
      reloader_(origin.reloader_),
      transfer_(origin.transfer_),
      predict_(origin.predict_),
      world_model_(origin.world_model_),
      decision_(origin.decision_, team_.theta),
      percepts_(origin.percepts_),
      fallback_observation_(origin.fallback_observation_),
      trace_(origin.trace_),
      injected_(origin.injected_),
      last_stamp_(origin.last_stamp_),
      last_checkpoint_(origin.last_checkpoint_),
      cycles_(origin.cycles_),
      faults_seen_(origin.faults_seen_) {
  if (!gate_) throw std::invalid_argument("AgentStack needs a gate");
  checkpoints_.continue_from(origin.checkpoints_);
  gate_->open();
  supervise_layers();
  supervisor_.continue_from(origin.supervisor_);
}

void AgentStack::supervise_layers() {
  supervisor_.add_layer(LayerId::Gate, [this] { gate_->restart(); });
  // Predict's tracks are keyed by Transfer's slot assignment: they restart together.
  supervisor_.add_layer(LayerId::Transfer, [this] { restore_layer(LayerId::Transfer, false); }, {LayerId::Predict});
  supervisor_.add_layer(LayerId::Predict, [this] { restore_layer(LayerId::Predict, false); });
  supervisor_.add_layer(LayerId::WorldModel, [this] { restore_layer(LayerId::WorldModel, false); });
  supervisor_.add_layer(LayerId::Decision, [this] { restore_layer(LayerId::Decision, false); });
  supervisor_.set_stack_restart([this] { restart_stack(); });
}

void AgentStack::maybe_throw(LayerId layer) {
  int& pending = injected_[static_cast<std::size_t>(layer)];
  if (pending > 0) {
    --pending;
    throw std::runtime_error(std::string("injected fault in ") + to_string(layer));
  }
}

void AgentStack::poll_tree() {
  switch (reloader_.poll(team_.theta)) {
    case TreeReloader::Outcome::Unchanged: return;
    case TreeReloader::Outcome::Reloaded:
      decision_.set_tree(reloader_.tree());
      events_.record({cycles_, trace_.stamp, EventKind::TreeReloaded, LayerId::Decision, Channel::None,
                      FaultKind::Exception, -1, 0.0, reloader_.path()});
      return;
    case TreeReloader::Outcome::Rejected:
      events_.record({cycles_, trace_.stamp, EventKind::TreeRejected, LayerId::Decision, Channel::None,
                      FaultKind::Exception, -1, 0.0, reloader_.last_error()});
      return;
  }
}

const CycleTrace& AgentStack::cycle(Stamp now) {
  const double dt = cycles_ == 0 ? config_.predict.cycle_period : (now - last_stamp_).seconds();
  last_stamp_ = now;
  CycleTrace& t = trace_;
  t.cycle = cycles_;
  t.stamp = now;
  t.faults.clear();
  t.layer_ok.fill(false);
  supervisor_.begin_cycle(cycles_, now);
  poll_tree();  // at the cycle boundary: never mid-decision
  const double tangent = team_.theta.arpl(ArplParam::Tangent), farthest = team_.theta.arpl(ArplParam::Farthest);
  if (tangent != world_model_.scale().tangent() || farthest != world_model_.scale().farthest())
    world_model_.set_scale(ArplScale(tangent, farthest));

  bool& gate_ok = t.layer_ok[static_cast<int>(LayerId::Gate)];
  gate_ok = supervisor_.run(LayerId::Gate, [&] {
    maybe_throw(LayerId::Gate);
    gate_->read(now, percepts_, t.faults);
  });
  if (!gate_ok) {
    percepts_ = kNoPercepts;
    percepts_.stamp = now;
  } else if (percepts_.vision_fresh) {
    supervisor_.beat(LayerId::Gate);  // a camera that sends no frames is a dead gate
  }

  const Observation* observation = &fallback_observation_;
  if ((t.layer_ok[static_cast<int>(LayerId::Transfer)] = supervisor_.run(LayerId::Transfer, [&] {
         maybe_throw(LayerId::Transfer);
         observation = &transfer_.parse(percepts_, t.faults);
       }))) {
    supervisor_.beat(LayerId::Transfer);
  } else {
    fallback_observation_ = Observation{};
    fallback_observation_.stamp = now;
    fallback_observation_.game = transfer_.game();
  }

  const Prediction* prediction = &predict_.prediction();
  if ((t.layer_ok[static_cast<int>(LayerId::Predict)] = supervisor_.run(LayerId::Predict, [&] {
         maybe_throw(LayerId::Predict);
         prediction = &predict_.update(*observation, t.faults);
       })))
    supervisor_.beat(LayerId::Predict);

  bool world_ok = supervisor_.run(LayerId::WorldModel, [&] {
    maybe_throw(LayerId::WorldModel);
    t.world = world_model_.update(*observation, *prediction);
  });
  if (!world_ok) t.world.stamp = now;  // keep the last world: better than none

  bool decision_ok = supervisor_.run(LayerId::Decision, [&] {
    maybe_throw(LayerId::Decision);
    t.decision = decision_.high(t.world, t.faults);
    world_model_.set_virtual_point(t.world, t.decision.virtual_point);
    t.charges = decision_.charges(t.decision, world_model_.coach().bravity);
  });
  world_ok = world_ok && supervisor_.run(LayerId::WorldModel, [&] { world_model_.fields(t.world, t.charges, t.fields); });
  t.layer_ok[static_cast<int>(LayerId::WorldModel)] = world_ok;
  if (world_ok) supervisor_.beat(LayerId::WorldModel);
  if (!world_ok) {
    for (Field& f : t.fields) {
      f.vector.setZero();
      f.terms.clear();
    }
  }
  decision_ok = decision_ok && supervisor_.run(LayerId::Decision, [&] {
                  t.motion = decision_.low(t.decision, t.fields, t.world);
                  t.psi = decision_.psi();
                });
  t.layer_ok[static_cast<int>(LayerId::Decision)] = decision_ok;
  if (decision_ok) {
    supervisor_.beat(LayerId::Decision);
  } else {
    t.motion = MotionCommand{};  // safe fallback: stop with the emergency profile
    t.motion.stamp = now;
    t.motion.emergency = true;
    t.decision.atomic = AtomicDecision::Stop;
  }

  const bool encode_ok = supervisor_.run(LayerId::Transfer, [&] {
    t.actuators = transfer_.encode(t.motion, dt, t.faults);
    t.wheel_targets = transfer_.last_wheel_targets();
    if (config_.team_reports) transfer_.report_to_team(team_report(t), t.actuators);
  });
  if (!encode_ok) t.actuators = ActuatorCommand{};
  t.layer_ok[static_cast<int>(LayerId::Transfer)] = t.layer_ok[static_cast<int>(LayerId::Transfer)] && encode_ok;
  t.layer_ok[static_cast<int>(LayerId::Gate)] =
      supervisor_.run(LayerId::Gate, [&] { gate_->write(t.actuators); }) && gate_ok;

  supervisor_.report(t.faults);
  faults_seen_ += t.faults.size();  // the next Report counts them
  supervisor_.end_cycle();
  if (cycles_ == 0 || (now - last_checkpoint_).seconds() >= config_.supervisor.checkpoint_interval) save_checkpoint(now);
  ++cycles_;
  return t;
}

TeamReport AgentStack::team_report(const CycleTrace& t) const {
  TeamReport r;
  r.sender = config_.role == Role::Goalie ? AgentType::Goalie : AgentType::Player;
  const ArplObject& ball = t.world.object(ObjectKind::Ball);
  r.world.ball_seen = ball.visible;
  if (ball.visible) r.world.ball = Polar{ball.distance, ball.angle};
  constexpr std::array<ObjectKind, kReportedLineCount> kLines{ObjectKind::OwnGoalLine, ObjectKind::OppGoalLine,
                                                              ObjectKind::LeftLine, ObjectKind::RightLine};
  for (int i = 0; i < kReportedLineCount; ++i) {
    const ArplObject& line = t.world.object(kLines[static_cast<std::size_t>(i)]);
    // A line farther than the wire's bound is no use for placing the robot: not sent.
    LineSighting& out = r.world.lines[static_cast<std::size_t>(i)];
    out.seen = line.known() && line.distance <= kMaxCoachDistance;
    if (out.seen) {
      out.beyond = line.beyond;
      out.nearest = Polar{line.distance, line.angle};
    }
  }
  // The owner by this robot's own eyes, and its claim to the ball from them alone: the coach
  // fuses these, and must not hear its own word back (a claim that echoed the coach's "Me"
  // would hold the ball for the robot long after it lost it).
  r.world.owner = decide_ball_owner(t.world, false, nullptr, config_.world.owner);
  r.owning.owning = r.world.owner == BallOwner::Me;
  r.decision.local = static_cast<std::uint16_t>(std::clamp(t.decision.local, 0, 0xffff));
  // The wire bounds a polar's length (kMaxCoachDistance); |F_T| near an object exceeds it
  // (charge / r², r >= 0.2 m), and is sent as that bound.
  r.decision.decision_vector =
      Polar{std::min(t.motion.decision_vector.norm(), kMaxCoachDistance), vec_angle_deg(t.motion.decision_vector)};
  if (config_.health_report_cycles > 0 && cycles_ % config_.health_report_cycles == 0) {
    std::size_t restarts = 0;
    for (int l = 0; l < kLayerCount; ++l) restarts += supervisor_.restarts(static_cast<LayerId>(l));
    // The wire has 16 bits for each: a count beyond them reads as its largest value.
    r.health = ReportData{static_cast<std::uint16_t>(std::min<std::uint64_t>(faults_seen_, 0xffff)),
                          static_cast<std::uint16_t>(std::min<std::size_t>(restarts, 0xffff))};
  }
  return r;
}

void AgentStack::stop_motors() {
  ActuatorCommand still;
  still.stamp = trace_.stamp;
  supervisor_.run(LayerId::Gate, [&] { gate_->write(still); });
}

void AgentStack::checkpoint_now() {
  save_checkpoint(trace_.stamp);
  try {
    checkpoints_.flush();
  } catch (const std::exception& e) {
    events_.record({cycles_, trace_.stamp, EventKind::Exception, LayerId::Gate, Channel::None, FaultKind::Exception, -1,
                    0.0, std::string("checkpoint not written: ") + e.what()});
  }
}

void AgentStack::save_checkpoint(Stamp now) {
  last_checkpoint_ = now;
  try {
    checkpoints_.save(make_checkpoint());
    events_.record({cycles_, now, EventKind::CheckpointSaved, LayerId::Gate, Channel::None, FaultKind::Exception, -1,
                    0.0, checkpoints_.path()});
  } catch (const std::exception& e) {
    // A full disk must not stop the robot: the in-memory checkpoint is still taken.
    events_.record({cycles_, now, EventKind::Exception, LayerId::Gate, Channel::None, FaultKind::Exception, -1, 0.0,
                    std::string("checkpoint not written: ") + e.what()});
  }
}

void AgentStack::report_overrun(std::optional<LayerId> layer, double seconds) {
  events_.record({cycles_, trace_.stamp, EventKind::MissedHeartbeat, layer.value_or(LayerId::Gate), Channel::None,
                  FaultKind::MissedHeartbeat, -1, seconds,
                  layer ? "watchdog: cycle overran its deadline" : "watchdog: cycle overran outside any layer"});
  if (layer) supervisor_.restart(*layer, "watchdog: overran by " + std::to_string(seconds) + " s");
}

AgentCheckpoint AgentStack::make_checkpoint() const {
  AgentCheckpoint c;
  c.cycle = cycles_;
  c.stamp = trace_.stamp;
  c.game = transfer_.game();
  const CoachMemory& coach = world_model_.coach();
  c.coach_strategy = coach.strategy;
  c.bravity = coach.bravity;
  c.virtual_point = coach.virtual_point;
  const ArplObject& ball = trace_.world.object(ObjectKind::Ball);
  c.ball_known = ball.known();
  c.ball = {ball.distance, ball.angle};
  c.strategy = trace_.decision.strategy;
  c.local = trace_.decision.local;
  c.atomic = trace_.decision.atomic;
  return c;
}

// A single layer restarts fresh and takes back its part of the last recorded state. The ball
// is restored only with the whole stack: a lone Predict restart sees the ball again within a
// frame, and a checkpointed ball up to a second old would only mislead it.
void AgentStack::restore_layer(LayerId layer, bool with_ball) {
  switch (layer) {
    case LayerId::Transfer: transfer_.restart(); break;
    case LayerId::Predict: predict_.restart(); break;
    case LayerId::WorldModel: world_model_.restart(); break;
    case LayerId::Decision: decision_.restart(); break;
    case LayerId::Gate:
    case LayerId::Count: break;
  }
  const std::optional<AgentCheckpoint> saved = checkpoints_.load();
  if (!saved) return;
  switch (layer) {
    case LayerId::Transfer: transfer_.restore_game(saved->game); break;
    case LayerId::Predict:
      if (with_ball && saved->ball_known) predict_.restore_ball(saved->ball, trace_.stamp);
      break;
    case LayerId::WorldModel: {
      CoachMemory memory;
      memory.strategy = saved->coach_strategy;
      memory.bravity = saved->bravity;
      memory.virtual_point = saved->virtual_point;
      world_model_.restore(memory);
      break;
    }
    default: break;
  }
}

void AgentStack::restore(const AgentCheckpoint& saved, bool with_ball) {
  transfer_.restore_game(saved.game);
  CoachMemory memory;
  memory.strategy = saved.coach_strategy;
  memory.bravity = saved.bravity;
  memory.virtual_point = saved.virtual_point;
  world_model_.restore(memory);
  if (with_ball && saved.ball_known) predict_.restore_ball(saved.ball, trace_.stamp);
}

void AgentStack::restart_stack() {
  gate_->restart();
  for (LayerId layer : {LayerId::Transfer, LayerId::Predict, LayerId::WorldModel, LayerId::Decision})
    restore_layer(layer, true);
  std::string error;
  const bool restored = checkpoints_.load(&error).has_value();
  events_.record({cycles_, trace_.stamp, EventKind::CheckpointRestored, LayerId::Gate, Channel::None,
                  FaultKind::Exception, -1, 0.0, restored ? "whole stack restarted from checkpoint" : error});
}

}  // namespace coulomb
