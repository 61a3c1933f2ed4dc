#include "coulomb/env/match.h"

#include <stdlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/number_text.h"
#include "coulomb/core/splitmix.h"
#include "coulomb/env/mjcf.h"
#include "coulomb/env/replay_log.h"
#include "coulomb/env/scene_localization.h"
#include "coulomb/protocol/names.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

// The fault types as --fault names them.
constexpr std::array<std::pair<const char*, FaultType>, 6> kFaultNames{{{"camera-loss", FaultType::CameraLoss},
                                                                       {"corrupt-vision", FaultType::CorruptVision},
                                                                       {"motor-fault", FaultType::MotorFault},
                                                                       {"intranet-loss", FaultType::IntranetLoss},
                                                                       {"exception", FaultType::LayerException},
                                                                       {"power-failure", FaultType::PowerFailure}}};

}  // namespace

std::string fault_text(const FaultWindow& w) {
  const auto named = std::find_if(kFaultNames.begin(), kFaultNames.end(), [&](const auto& n) { return w.type == n.second; });
  std::string text = std::string(named->first) + ":" +
                     (w.robot < 0 ? std::string("all") : robot_name(team_of(w.robot), w.robot % kPlayersPerTeam)) + ":";
  if (w.type == FaultType::LayerException) text += std::string(to_string(w.layer)) + ":";
  return text + exact_number_text(w.from) + "-" + exact_number_text(w.to);
}

FaultWindow parse_fault(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
  auto bad = [&](const std::string& why) {
    return std::invalid_argument("fault '" + text + "': " + why +
                                 " (form: camera-loss|corrupt-vision|motor-fault|intranet-loss|power-failure:ROBOT:FROM-TO or "
                                 "exception:ROBOT:LAYER:FROM-TO; ROBOT m1..m5, c1..c5 or all)");
  };
  if (parts.size() < 3) throw bad("too few fields");
  FaultWindow f;
  const std::string& type = parts[0];
  const auto named = std::find_if(kFaultNames.begin(), kFaultNames.end(), [&](const auto& n) { return type == n.first; });
  if (named == kFaultNames.end()) throw bad("unknown fault type '" + type + "'");
  f.type = named->second;
  const std::string& robot = parts[1];
  if (robot == "all") {
    f.robot = -1;
  } else {
    if (robot.size() != 2 || (robot[0] != 'm' && robot[0] != 'c') || robot[1] < '1' || robot[1] > '5')
      throw bad("unknown robot '" + robot + "'");
    f.robot = (robot[0] == 'm' ? 0 : kPlayersPerTeam) + (robot[1] - '1');
  }
  std::size_t window = 2;
  if (f.type == FaultType::LayerException) {
    if (parts.size() != 4) throw bad("an exception needs a layer");
    const auto layer = from_string<LayerId>(parts[2]);
    if (!layer) throw bad("unknown layer '" + parts[2] + "' (Gate, Transfer, Predict, WorldModel, Decision)");
    f.layer = *layer;
    window = 3;
  } else if (parts.size() != 3) {
    throw bad("too many fields");
  }
  const std::string& times = parts[window];
  const auto dash = times.find('-');
  if (dash == std::string::npos) throw bad("the window must be FROM-TO in seconds");
  const std::string from = times.substr(0, dash), to = times.substr(dash + 1);
  char* end = nullptr;
  f.from = std::strtod(from.c_str(), &end);
  if (from.empty() || *end != '\0') throw bad("bad start time");
  f.to = std::strtod(to.c_str(), &end);
  if (to.empty() || *end != '\0' || !(f.to >= f.from) || f.from < 0) throw bad("bad window");
  return f;
}

namespace {
// One stack's handler counts added to its team's.
void add_stack_counts(const AgentStack& a, TeamStats& s) {
  s.faults += a.events().count(EventKind::Fault);
  for (int k = 0; k < kFaultKindCount; ++k) s.faults_by_kind[static_cast<std::size_t>(k)] += a.events().faults(static_cast<FaultKind>(k));
  for (int c = 0; c < kChannelCount; ++c) s.faults_by_channel[static_cast<std::size_t>(c)] += a.events().faults(static_cast<Channel>(c));
  for (int l = 0; l < kLayerCount; ++l) {
    const auto layer = static_cast<LayerId>(l);
    s.restarts += a.supervisor().restarts(layer);
    s.restarts_by_layer[static_cast<std::size_t>(l)] += a.supervisor().restarts(layer);
    s.exceptions_by_layer[static_cast<std::size_t>(l)] += a.events().count(EventKind::Exception, layer);
  }
  s.escalations += a.supervisor().escalations();
}

CoachModel coach_model(const SceneConfig& scene) {
  CoachModel m;
  m.field = FieldSize{scene.field.length / 2, scene.field.width / 2};
  return m;
}
}  // namespace

Match::Match(MatchConfig config)
    : config_(std::move(config)),
      match_seconds_(config_.minutes > 0 ? config_.minutes * 60.0 : 2 * config_.scene.half_minutes * 60.0),
      sim_(config_.scene),
      referee_(sim_.scene(), match_seconds_),
      intranet_rng_(splitmix64(config_.seed ^ 0x1a7e)),
      kicker_rng_(splitmix64(config_.seed ^ 0x6b1c)),
      stats_(StatsRules::from(sim_.scene())) {
  config_.home.color = TeamColor::Magenta;
  config_.away.color = TeamColor::Cyan;
  // Each team's base station as the robots run it (coulomb-robot --coach), its intranet the
  // match's: the referee's commands reach the players only through its relay, as in MSL.
  // Stations in other processes (config_.stations) stand in for these.
  for (int team = 0; team < 2 && !config_.stations; ++team) {
    const TeamFile& file = team == 0 ? config_.home : config_.away;
    CoachConfig station;
    station.team_name = file.name;
    auto gate = std::make_unique<Gate>();
    auto in = std::make_unique<SimIntranetInput>();
    auto out = std::make_unique<SimIntranetOutput>();
    station_in_[static_cast<std::size_t>(team)] = in.get();
    station_out_[static_cast<std::size_t>(team)] = out.get();
    gate->add_input(std::move(in));
    gate->add_output(std::move(out));
    const auto session = static_cast<std::uint32_t>(splitmix64(config_.seed ^ (0x5e55ULL + static_cast<std::uint64_t>(team))));
    stations_[static_cast<std::size_t>(team)] =
        std::make_unique<BaseStation>(station, file, coach_model(sim_.scene()).field, std::move(gate), session);
    stations_[static_cast<std::size_t>(team)]->open();
  }
  bool power_failures = false;
  for (const FaultWindow& f : config_.faults) power_failures = power_failures || f.type == FaultType::PowerFailure;
  if (power_failures && config_.remote)
    throw std::invalid_argument("robots in other processes take no power failure (cut their power yourself)");
  if (power_failures) {
    // The stacks a power cut destroys checkpoint to disk, as on a robot, in a folder of the
    // match's own: two matches never share a file.
    std::string pattern = (std::filesystem::temp_directory_path() / "coulomb-power-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a folder for the power-failure checkpoints");
    power_dir_.path = pattern;
  }
  inputs_.assign(kRobots, nullptr);
  outputs_.assign(kRobots, nullptr);
  stacks_.resize(kRobots);
  for (int r = 0; r < kRobots; ++r) {
    bodies_.emplace_back(sim_.scene(), r);
    stacks_[static_cast<std::size_t>(r)] = make_stack(r);
    sensor_rng_.emplace_back(splitmix64(config_.seed * 1000003ULL + static_cast<std::uint64_t>(r)));
  }
  if (config_.remote)
    for (const FaultWindow& f : config_.faults)
      if (f.type == FaultType::LayerException || f.type == FaultType::CorruptVision)
        throw std::invalid_argument(
            "robots in other processes take no exception or corrupt-vision faults (a corrupt frame is refused "
            "whole on the wire)");
  exception_fired_.assign(config_.faults.size(), 0);
  open_log();
}

Match::Match(const Match& origin, const BranchOptions& options)
    : config_(origin.config_),
      match_seconds_(origin.match_seconds_),
      sim_(origin.sim_),
      referee_(origin.referee_, sim_.scene()),
      lost_commands_(origin.lost_commands_),
      cycle_lost_(origin.cycle_lost_),
      sensor_rng_(origin.sensor_rng_),
      intranet_rng_(origin.intranet_rng_),
      kicker_rng_(origin.kicker_rng_),
      intranet_(origin.intranet_),
      reports_(origin.reports_),
      exception_fired_(origin.exception_fired_),
      last_touch_team_(origin.last_touch_team_),
      holder_(origin.holder_),
      last_holder_team_(origin.last_holder_team_),
      cycle_touch_(origin.cycle_touch_),
      cycle_kicker_(origin.cycle_kicker_),
      frame_(origin.frame_),
      stats_(origin.stats_),
      cycles_(origin.cycles_),
      cycle_time_(origin.cycle_time_),
      possession_(origin.possession_),
      kicks_(origin.kicks_),
      shots_(origin.shots_) {
  if (config_.remote || config_.stations)
    throw std::logic_error("a match with robots or base stations in other processes cannot be branched");
  if (!origin.power_dir_.path.empty()) throw std::logic_error("a match with power failures cannot be branched (its stacks checkpoint to disk)");
  config_.log_path = options.log_path;
  for (int team = 0; team < 2; ++team) {
    const auto t = static_cast<std::size_t>(team);
    auto gate = std::make_unique<Gate>();
    auto in = std::make_unique<SimIntranetInput>(*origin.station_in_[t]);
    auto out = std::make_unique<SimIntranetOutput>(*origin.station_out_[t]);
    station_in_[t] = in.get();
    station_out_[t] = out.get();
    gate->add_input(std::move(in));
    gate->add_output(std::move(out));
    const TeamFile& file = team == 0 ? config_.home : config_.away;
    CoachConfig station;
    station.team_name = file.name;
    stations_[t] = std::make_unique<BaseStation>(station, file, coach_model(sim_.scene()).field, std::move(gate), 0);
    stations_[t]->open();
    stations_[t]->continue_from(*origin.stations_[t]);
  }
  for (int r = 0; r < kRobots; ++r) {
    const auto i = static_cast<std::size_t>(r);
    bodies_.emplace_back(origin.bodies_[i], sim_.scene());
    auto gate = std::make_unique<Gate>();
    auto in = std::make_unique<SimInput>(*origin.inputs_[i]);
    auto out = std::make_unique<SimOutput>(*origin.outputs_[i]);
    SimInput* input = in.get();
    inputs_.push_back(input);
    outputs_.push_back(out.get());
    gate->add_input(std::move(in));
    gate->add_output(std::move(out));
    stacks_.push_back(std::make_unique<AgentStack>(*origin.stacks_[i], std::move(gate)));
    *input = *origin.inputs_[i];  // the stack opened its new gate: the channel's own count is the origin's
    traces_[i] = &stacks_[i]->trace();
  }
  if (options.noise_seed) {
    const std::uint64_t n = splitmix64(*options.noise_seed ^ 0xb7a2c4ULL);
    for (int r = 0; r < kRobots; ++r) sensor_rng_[static_cast<std::size_t>(r)].seed(splitmix64(n * 1000003ULL + static_cast<std::uint64_t>(r)));
    intranet_rng_.seed(splitmix64(n ^ 0x1a7e));
    kicker_rng_.seed(splitmix64(n ^ 0x6b1c));
  }
  open_log();
}

std::unique_ptr<Match> Match::branch(const BranchOptions& options) const {
  return std::unique_ptr<Match>(new Match(*this, options));
}

void Match::open_log() {
  if (config_.log_path.empty()) return;
  // A regular file (or none) is written beside and renamed into place; a FIFO or a device
  // is written through, never replaced (coulomb/core/atomic_write.h).
  const OutputPath out = resolve_output_path(config_.log_path);
  log_file_ = out.file;
  log_tmp_ = out.atomic ? out.file + ".partial" : std::string();
  log_.open(out.atomic ? log_tmp_ : log_file_, std::ios::binary | std::ios::trunc);
  if (!log_) throw std::runtime_error(config_.log_path + ": cannot create the replay log");
  write_log_header();
}

Match::~Match() {
  if (log_.is_open()) {  // a match that did not finish leaves no half-written log
    log_.close();
    if (!log_tmp_.empty()) std::remove(log_tmp_.c_str());
  }
}

Match::OwnedFolder::~OwnedFolder() {
  if (path.empty()) return;
  std::error_code ignored;
  std::filesystem::remove_all(path, ignored);
}

std::unique_ptr<AgentStack> Match::make_stack(int r) {
  auto gate = std::make_unique<Gate>();
  auto in = std::make_unique<SimInput>();
  auto out = std::make_unique<SimOutput>();
  inputs_[static_cast<std::size_t>(r)] = in.get();
  outputs_[static_cast<std::size_t>(r)] = out.get();
  gate->add_input(std::move(in));
  gate->add_output(std::move(out));
  AgentConfig agent = config_.agent;
  agent.drive = sim_.scene().robot.drive;  // the agent commands the robot the scene simulates
  agent.world.restart_seconds = sim_.scene().restart_seconds;  // the rules the referee plays by
  agent.world.localization = scene_localization(sim_.scene(), agent.world.localization.method);
  agent.world.localization.seed = splitmix64(config_.seed ^ (0x10ca1ULL + static_cast<std::uint64_t>(r)));
  agent.player_number = static_cast<std::uint8_t>(r % kPlayersPerTeam + 1);
  agent.role = r % kPlayersPerTeam == 0 ? Role::Goalie : Role::Player;
  agent.predict.cycle_period = sim_.scene().control_period();
  agent.tree_poll_cycles = 0;  // a tree file edited during a match must not change it
  agent.team_reports = true;   // its coach knows only what the players tell it
  for (const FaultWindow& f : config_.faults)
    if (f.type == FaultType::PowerFailure && (f.robot < 0 || f.robot == r))
      agent.checkpoint_path = power_dir_.path + "/robot" + std::to_string(r) + ".checkpoint";
  auto stack = std::make_unique<AgentStack>(agent, team_of(r) == 0 ? config_.home : config_.away, std::move(gate));
  traces_[static_cast<std::size_t>(r)] = config_.remote ? &remote_traces_[static_cast<std::size_t>(r)] : &stack->trace();
  return stack;
}

void Match::retire(int r) { add_stack_counts(*stacks_[static_cast<std::size_t>(r)], retired_[static_cast<std::size_t>(team_of(r))]); }

void Match::switch_power(double t) {
  if (power_dir_.path.empty()) return;
  for (int r = 0; r < kRobots; ++r) {
    const bool cut = fault_active(FaultType::PowerFailure, r, t);
    auto& stack = stacks_[static_cast<std::size_t>(r)];
    if (cut && stack) {  // the stack is gone at once; its newest checkpoint is on disk (the store finishes that write)
      retire(r);
      ++retired_[static_cast<std::size_t>(team_of(r))].power_failures;
      stack.reset();
      inputs_[static_cast<std::size_t>(r)] = nullptr;
      outputs_[static_cast<std::size_t>(r)] = nullptr;
      traces_[static_cast<std::size_t>(r)] = &dead_trace_;
      if (holder_ == r) {
        bodies_[static_cast<std::size_t>(r)].release();
        holder_ = -1;
      }
    } else if (!cut && !stack) {  // power back: the robot boots and resumes from its checkpoint file
      stack = make_stack(r);
      if (stack->events().count(EventKind::CheckpointRestored) > 0) ++retired_[static_cast<std::size_t>(team_of(r))].checkpoint_restores;
    }
  }
}

bool Match::fault_active(FaultType type, int robot, double t) const {
  for (const FaultWindow& f : config_.faults)
    if (f.type == type && (f.robot < 0 || f.robot == robot) && t >= f.from && t < f.to) return true;
  return false;
}

int Match::possessor() const {
  const Vec2 b = sim_.ball_position();
  int best = -1;
  double nearest = 0.45;
  for (int r = 0; r < kRobots; ++r) {
    const Pose2 p = sim_.robot_pose(r);
    const double d = (Vec2(p.x, p.y) - b).norm();
    if (d < nearest) {
      nearest = d;
      best = r;
    }
  }
  return best;
}

void Match::sense(int r, double t) {
  RawPercepts& p = inputs_[static_cast<std::size_t>(r)]->next();
  p = kNoPercepts;
  std::mt19937_64& rng = sensor_rng_[static_cast<std::size_t>(r)];
  const TeamFrame frame = referee_.frame(team_of(r));
  if (!fault_active(FaultType::CameraLoss, r, t)) {
    sense_vision(sim_, sim_.scene(), frame, r, rng, p);
    if (fault_active(FaultType::CorruptVision, r, t))
      for (VisionObject& v : p.vision)
        if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < 0.3)
          v.distance = std::numeric_limits<double>::quiet_NaN();
  }
  p.encoders.fresh = true;
  p.encoders.speeds = bodies_[static_cast<std::size_t>(r)].encoders(sim_, rng);
  p.ball_in_handler = bodies_[static_cast<std::size_t>(r)].holding();
  p.kicker = bodies_[static_cast<std::size_t>(r)].kicker_ready(t) ? KickerStatus::Ready : KickerStatus::Pending;
}

void Match::update_handlers() {
  // A placed ball is the referee's until Start: no handler takes it.
  if (!referee_.playing()) return;
  // A held ball escapes when its robot turns too fast or an opponent's handler reaches it.
  if (holder_ >= 0) {
    RobotBody& h = bodies_[static_cast<std::size_t>(holder_)];
    bool lost = !h.holding() || std::abs(sim_.robot_yaw_rate(holder_)) > sim_.scene().robot.handler_max_turn_rate ||
                h.mouth_gap(sim_) > kBlockedBallGap;
    for (int r = 0; r < kRobots && !lost; ++r) {
      if (team_of(r) == team_of(holder_) || !bodies_[static_cast<std::size_t>(r)].handler_on()) continue;
      const Pose2 p = sim_.robot_pose(r);
      if ((Vec2(p.x, p.y) - sim_.ball_position()).norm() < sim_.scene().robot.handler_steal_distance &&
          bodies_[static_cast<std::size_t>(r)].ball_in_mouth(sim_))
        lost = true;
    }
    if (lost) {
      h.release();
      holder_ = -1;
    }
  }
  if (holder_ < 0) {
    int catcher = -1, catchers = 0;
    for (int r = 0; r < kRobots; ++r) {
      RobotBody& b = bodies_[static_cast<std::size_t>(r)];
      if (b.handler_on() && b.ball_in_mouth(sim_)) {
        catcher = r;
        ++catchers;
      }
    }
    if (catchers == 1) {  // two robots on the ball: nobody holds it
      bodies_[static_cast<std::size_t>(catcher)].grab();
      holder_ = catcher;
    }
  }
}

void Match::act(double dt) {
  const double t = sim_.time();
  // Kicks in one cycle are resolved with the teams taking turns to go first, so a same-cycle
  // duel favours neither colour.
  const int first = cycles_ % 2 == 0 ? 0 : kPlayersPerTeam;
  for (int k = 0; k < kRobots; ++k) {
    const int r = (first + k) % kRobots;
    RobotBody& body = bodies_[static_cast<std::size_t>(r)];
    // A robot without power drives nothing: its wheels coast, its kicker and handler are off.
    ActuatorCommand cmd = outputs_[static_cast<std::size_t>(r)] != nullptr ? outputs_[static_cast<std::size_t>(r)]->last() : ActuatorCommand{};
    if (fault_active(FaultType::MotorFault, r, t)) cmd.wheel_speeds = {};  // the driver is dead
    if (!referee_.playing()) cmd.kick = false;  // no kicking before Start
    body.apply(cmd, sim_, dt);
    if (body.try_kick(cmd, sim_, kicker_rng_)) {
      if (holder_ == r) holder_ = -1;
      last_touch_team_ = team_of(r);
      cycle_kicker_ = r;
      ++kicks_[static_cast<std::size_t>(team_of(r))];
      // A shot: the ball's path crosses the opponent goal line between the posts.
      const TeamFrame frame = referee_.frame(team_of(r));
      const Vec2 b = frame.to_team(sim_.ball_position()), v = frame.to_team(sim_.ball_velocity());
      const double L = sim_.scene().field.length / 2;
      if (v.x() > 0.0) {
        const double y = b.y() + v.y() * (L - b.x()) / v.x();
        if (std::abs(y) < sim_.scene().field.goal_width / 2) ++shots_[static_cast<std::size_t>(team_of(r))];
      }
    }
  }
  update_handlers();
}

bool Match::step() {
  if (referee_.ended()) return false;
  cycle_lost_ = 0;
  cycle_stations_lost_ = 0;
  const double t = sim_.time();
  cycle_time_ = t;
  const Stamp now = Stamp::from_seconds(t);
  RefereeCommands issued;
  // The referee judges the cycle that just ran: its touches (a kick is a touch too).
  const int touched = cycle_touch_ >= 0 ? cycle_touch_ : cycle_kicker_;
  cycle_touch_ = -1;
  cycle_kicker_ = -1;
  RefereeCalls calls;
  referee_.update(sim_, {last_touch_team_, touched, holder_}, issued, calls);
  if (referee_.ended()) {
    record_frame(issued, calls);
    write_log_cycle();
    end_log();
    return false;
  }
  if (!referee_.playing() && holder_ >= 0) {
    bodies_[static_cast<std::size_t>(holder_)].release();
    holder_ = -1;
  }
  switch_power(t);

  const int nearest = possessor();
  const int possessing = holder_ >= 0 ? holder_ : nearest;
  if (possessing >= 0 && referee_.playing()) possession_[static_cast<std::size_t>(team_of(possessing))] += sim_.scene().control_period();
  // Each base station hears the reports that have reached it and the referee's new commands,
  // then speaks to its players; both ways over the intranet's latency and loss.
  if (config_.stations) {
    for (auto& r : station_reports_) r.clear();
    while (!reports_.empty() && reports_.front().deliver_at <= t + 1e-9) {
      station_reports_[static_cast<std::size_t>(team_of(reports_.front().robot))].push_back(reports_.front().datagram);
      reports_.pop_front();
    }
    config_.stations->begin(now, station_reports_, issued);
    if (!stations_beside_robots()) finish_stations(t);
  } else {
    while (!reports_.empty() && reports_.front().deliver_at <= t + 1e-9) {
      station_in_[static_cast<std::size_t>(team_of(reports_.front().robot))]->deliver(reports_.front().datagram);
      reports_.pop_front();
    }
    for (int team = 0; team < 2; ++team) {
      BaseStation& station = *stations_[static_cast<std::size_t>(team)];
      for (RefereeCommand c : issued) station.relay(c, now);
      station.cycle(now);
      std::vector<RawDatagram>& sent = station_out_[static_cast<std::size_t>(team)]->sent();
      speak_to_players(team, sent, t);
      sent.clear();
    }
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  for (int r = 0; r < kRobots; ++r) {
    if (!config_.remote && robot_down(r)) continue;  // no power: no camera, no stack
    sense(r, t);
    RawPercepts& p = inputs_[static_cast<std::size_t>(r)]->next();
    for (const Pending& m : intranet_)
      if (m.robot == r && m.deliver_at <= t + 1e-9) p.datagrams.push_back(m.datagram);
    for (std::size_t i = 0; i < config_.faults.size(); ++i) {
      const FaultWindow& f = config_.faults[i];
      // An exception window throws once in each robot it names, `all` as much as `m1`: a
      // layer that keeps failing is written as several windows.
      const std::uint16_t bit = static_cast<std::uint16_t>(1u << r);
      if (f.type == FaultType::LayerException && (exception_fired_[i] & bit) == 0 && (f.robot < 0 || f.robot == r) &&
          t >= f.from && t < f.to) {
        stacks_[static_cast<std::size_t>(r)]->inject_exception(f.layer, 1);
        exception_fired_[i] |= bit;
      }
    }
    if (!config_.remote) stacks_[static_cast<std::size_t>(r)]->cycle(now);
  }
  if (config_.remote) {
    std::array<const RawPercepts*, kRobots> percepts{};
    for (int r = 0; r < kRobots; ++r) percepts[static_cast<std::size_t>(r)] = &inputs_[static_cast<std::size_t>(r)]->next();
    config_.remote->exchange(now, percepts, remote_);
    for (int r = 0; r < kRobots; ++r) take_remote_cycle(r);
  }
  // Before the robots' reports draw on the intranet generator, as the stations' own do.
  if (config_.stations && stations_beside_robots()) finish_stations(t);
  for (int r = 0; r < kRobots; ++r) {
    if (outputs_[static_cast<std::size_t>(r)] == nullptr) continue;
    for (const RawDatagram& report : outputs_[static_cast<std::size_t>(r)]->take_intranet()) {
      const bool lost = unit(intranet_rng_) < config_.scene.intranet_loss || fault_active(FaultType::IntranetLoss, r, t);
      if (!lost) reports_.push_back({t + config_.scene.intranet_latency, r, report});
    }
  }
  while (!intranet_.empty() && intranet_.front().deliver_at <= t + 1e-9) intranet_.pop_front();
  // The queue is in send order and every message has the same latency, so the delivered ones
  // are exactly the front of the queue.

  const double dt = sim_.scene().control_period();
  act(dt);
  for (int k = 0; k < sim_.scene().physics.control_steps; ++k) {
    if (holder_ >= 0) bodies_[static_cast<std::size_t>(holder_)].hold_ball(sim_);
    else if (sim_.ball_force() != Vec2(0.0, 0.0)) sim_.set_ball_force({0.0, 0.0});  // a released ball rolls free
    sim_.step();
    const int touch = holder_ >= 0 ? holder_ : sim_.robot_touching_ball(last_touch_team_);
    if (touch >= 0) {
      last_touch_team_ = team_of(touch);
      cycle_touch_ = touch;
    }
  }
  if (holder_ >= 0) last_holder_team_ = team_of(holder_);
  ++cycles_;
  record_frame(issued, calls);
  write_log_cycle();
  return true;
}

bool Match::stations_beside_robots() const { return config_.scene.intranet_latency > 1e-9; }

void Match::finish_stations(double t) {
  config_.stations->finish(station_cycles_);
  for (int team = 0; team < 2; ++team) {
    const StationCycle& c = station_cycles_[static_cast<std::size_t>(team)];
    if (!c.answered) {  // its datagrams of the cycle are lost with it (RemoteStations drops them)
      ++lost_station_cycles_[static_cast<std::size_t>(team)];
      cycle_stations_lost_ = static_cast<std::uint8_t>(cycle_stations_lost_ | (1u << team));
    }
    speak_to_players(team, c.sent, t);
  }
}

// The station's datagrams onto the intranet, each copy lost or not on its own; target 0
// addresses every player of the team.
void Match::speak_to_players(int team, const std::vector<RawDatagram>& sent, double t) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const RawDatagram& m : sent) {
    const int target = datagram_player(m);
    const int first = target <= 0 ? 0 : target - 1;
    const int last = target <= 0 ? kPlayersPerTeam - 1 : first;
    for (int p = first; p <= last && p < kPlayersPerTeam; ++p) {
      const int robot = team * kPlayersPerTeam + p;
      const bool lost = unit(intranet_rng_) < config_.scene.intranet_loss || fault_active(FaultType::IntranetLoss, robot, t);
      if (!lost) intranet_.push_back({t + config_.scene.intranet_latency, robot, m});
    }
  }
}

void Match::take_remote_cycle(int r) {
  const RemoteCycle& c = remote_[static_cast<std::size_t>(r)];
  SimOutput& out = *outputs_[static_cast<std::size_t>(r)];
  // A robot that did not write its motors this cycle leaves its last command standing, as an
  // in-process stack whose gate wrote nothing does.
  ActuatorCommand command = c.answered && c.commanded ? c.command : out.last();
  command.intranet = c.answered ? c.command.intranet : decltype(command.intranet){};
  if (!c.answered) {
    command.kick = false;  // a lost command kicks nothing
    ++lost_commands_[static_cast<std::size_t>(r)];
    cycle_lost_ = static_cast<std::uint16_t>(cycle_lost_ | (1u << r));
  } else {
    remote_traces_[static_cast<std::size_t>(r)] = c.trace;
    const auto team = static_cast<std::size_t>(team_of(r));
    remote_faults_[team] += c.trace.faults.size();
    for (const FaultReport& f : c.trace.faults) {
      ++remote_faults_by_kind_[team][static_cast<std::size_t>(f.kind)];
      ++remote_faults_by_channel_[team][static_cast<std::size_t>(f.channel)];
    }
  }
  out.write(command);
}

MatchResult Match::run() {
  while (step()) {
  }
  return result();
}

MatchResult Match::result() const {
  MatchResult m;
  m.seconds = sim_.time();
  m.cycles = cycles_;
  m.dropped_balls = referee_.stats().dropped_balls;
  m.play = stats_.result();
  m.remote = config_.remote != nullptr;
  for (int team = 0; team < 2; ++team) {
    TeamStats& s = m.teams[static_cast<std::size_t>(team)];
    s = retired_[static_cast<std::size_t>(team)];  // the counts of its stacks a power cut destroyed
    s.name = (team == 0 ? config_.home : config_.away).name;
    s.goals = referee_.stats().goals[static_cast<std::size_t>(team)];
    s.possession = possession_[static_cast<std::size_t>(team)];
    s.kicks = kicks_[static_cast<std::size_t>(team)];
    s.shots = shots_[static_cast<std::size_t>(team)];
    s.set_pieces = referee_.stats().set_pieces[static_cast<std::size_t>(team)];
    for (int p = 0; p < kPlayersPerTeam; ++p) s.lost_commands += lost_commands_[static_cast<std::size_t>(team * kPlayersPerTeam + p)];
    s.lost_station_cycles = lost_station_cycles_[static_cast<std::size_t>(team)];
    if (config_.remote) {  // what the robots' traces said; their restarts stay in their own logs
      s.faults = remote_faults_[static_cast<std::size_t>(team)];
      s.faults_by_kind = remote_faults_by_kind_[static_cast<std::size_t>(team)];
      s.faults_by_channel = remote_faults_by_channel_[static_cast<std::size_t>(team)];
      continue;
    }
    for (int p = 0; p < kPlayersPerTeam; ++p)
      if (const auto& stack = stacks_[static_cast<std::size_t>(team * kPlayersPerTeam + p)]) add_stack_counts(*stack, s);  // none: without power at the end
  }
  return m;
}

void Match::write_log_header() {
  ReplayHeader h;
  h.scene = config_.scene.name;
  h.seed = config_.seed;
  h.seconds = match_seconds_;
  h.control_period = config_.scene.control_period();
  h.field = config_.scene.field;
  h.restart_distance = config_.scene.min_distance;
  h.carry_limit = config_.scene.carry_limit;
  h.robot_radius = config_.scene.robot.radius;
  h.ball_radius = config_.scene.ball.radius;
  for (int team = 0; team < 2; ++team) {
    const AgentStack& a = *stacks_[static_cast<std::size_t>(team * kPlayersPerTeam)];
    ReplayTeam& t = h.teams[static_cast<std::size_t>(team)];
    t.name = a.team().name;
    t.color = team == 0 ? "Magenta" : "Cyan";
    for (std::size_t n = 0; n < a.tree().nodes().size(); ++n) t.tree.push_back(a.tree().label(static_cast<int>(n)));
    t.locals = a.team().theta.locals();
  }
  log_ << replay_header_line(h);
}

void Match::end_log() {
  if (!log_.is_open()) return;
  log_.close();
  if (!log_) throw std::runtime_error(config_.log_path + ": cannot write the replay log");
  // Committed like every other file coulomb writes: fsync, rename, fsync of the folder.
  if (!log_tmp_.empty()) commit_streamed_file(log_tmp_, log_file_);
}

void Match::record_frame(const RefereeCommands& issued, const RefereeCalls& calls) {
  PlayFrame& f = frame_;
  f = PlayFrame{};
  f.t = sim_.time();
  const Vec2 b = sim_.ball_position(), bv = sim_.ball_velocity();
  f.ball = {b.x(), b.y(), sim_.ball_height(), bv.x(), bv.y(), sim_.ball_vertical_velocity()};
  f.score = referee_.stats().goals;
  f.half = referee_.half();
  f.playing = referee_.playing();
  f.last_command = referee_.last_command();
  for (RefereeCommand c : issued) f.issued.push_back(c);
  for (const RefereeCall& c : calls) f.calls.push_back(c);
  f.lost = cycle_lost_;
  f.stations_lost = cycle_stations_lost_;
  f.holder = holder_;
  f.touch = cycle_touch_;
  f.kicker = cycle_kicker_;
  f.contacts = sim_.robot_contact_pairs();
  for (int r = 0; r < kRobots; ++r) {
    const Pose2 p = sim_.robot_pose(r);
    const Vec2 v = sim_.robot_velocity_world(r);
    RobotFrame& rf = f.robots[static_cast<std::size_t>(r)];
    rf = {p.x, p.y, p.yaw, v.x(), v.y(), traces_[static_cast<std::size_t>(r)]->motion.speed};
  }
  quantize(f);
  stats_.add(f);
}

void Match::write_log_cycle() {
  if (!log_.is_open()) return;
  line_.clear();
  append_replay_record(frame_, traces_, line_);
  log_ << line_;
}

}  // namespace coulomb
