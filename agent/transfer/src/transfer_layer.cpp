#include "coulomb/transfer/transfer_layer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

void report(FaultReports& faults, Stamp now, Channel channel, FaultKind kind, int slot, double value) {
  faults.push_back({now, LayerId::Transfer, channel, kind, static_cast<std::int16_t>(slot), value});
}

// Maps a VisionTunnel id onto the world's object kinds; index is the slot within the kind for
// markers with a fixed identity. Returns false for ids that carry no object.
bool classify(VisionId id, ObjectKind& kind, int& index) {
  index = 0;
  switch (id) {
    case VisionId::Ball: kind = ObjectKind::Ball; return true;
    case VisionId::TmPlayer: kind = ObjectKind::Teammate; return true;
    case VisionId::OpPlayer: kind = ObjectKind::Opponent; return true;
    case VisionId::TmGoalRight: kind = ObjectKind::OwnGoal; index = 0; return true;
    case VisionId::TmGoalLeft: kind = ObjectKind::OwnGoal; index = 1; return true;
    case VisionId::OpGoalRight: kind = ObjectKind::OppGoal; index = 0; return true;
    case VisionId::OpGoalLeft: kind = ObjectKind::OppGoal; index = 1; return true;
    case VisionId::TmOut: kind = ObjectKind::OwnGoalLine; return true;
    case VisionId::OpOut: kind = ObjectKind::OppGoalLine; return true;
    case VisionId::LeftOut: kind = ObjectKind::LeftLine; return true;
    case VisionId::RightOut: kind = ObjectKind::RightLine; return true;
    case VisionId::MidLine: kind = ObjectKind::MidLine; return true;
    case VisionId::TmRightCorner: kind = ObjectKind::Corner; index = 0; return true;
    case VisionId::TmLeftCorner: kind = ObjectKind::Corner; index = 1; return true;
    case VisionId::OpRightCorner: kind = ObjectKind::Corner; index = 2; return true;
    case VisionId::OpLeftCorner: kind = ObjectKind::Corner; index = 3; return true;
    case VisionId::TmLeftFlagPost: kind = ObjectKind::FlagPost; index = 0; return true;
    case VisionId::TmCenterFlagPost: kind = ObjectKind::FlagPost; index = 1; return true;
    case VisionId::TmRightFlagPost: kind = ObjectKind::FlagPost; index = 2; return true;
    case VisionId::OpLeftFlagPost: kind = ObjectKind::FlagPost; index = 3; return true;
    case VisionId::OpCenterFlagPost: kind = ObjectKind::FlagPost; index = 4; return true;
    case VisionId::OpRightFlagPost: kind = ObjectKind::FlagPost; index = 5; return true;
    case VisionId::Center: kind = ObjectKind::CenterMark; return true;
    case VisionId::CoachChair: kind = ObjectKind::CoachChair; return true;
    case VisionId::Obstacle: kind = ObjectKind::Obstacle; return true;
    case VisionId::ReturnMarker:
    case VisionId::Unknown: kind = ObjectKind::Unknown; return true;
    case VisionId::HalfTimeColor: return false;  // a colour message, not an object
  }
  return false;
}

bool known_vision_id(VisionId id) {
  ObjectKind k;
  int i;
  return classify(id, k, i) || id == VisionId::HalfTimeColor;
}

Vec2 median3(const std::array<Vec2, 3>& h) {
  auto med = [](double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); };
  return {med(h[0].x(), h[1].x(), h[2].x()), med(h[0].y(), h[1].y(), h[2].y())};
}

constexpr int kMaxMulti = 12;
constexpr int kMaxSlotsOfAKind = [] {
  int most = 0;
  for (int n : kSlotsPerKind) most = n > most ? n : most;
  return most;
}();

}  // namespace

TransferLayer::TransferLayer(const TransferConfig& config)
    : config_(config), kinematics_(config.geometry), profiler_(config.motors), referee_(config.color) {}

void TransferLayer::restart() {
  profiler_.reset();
  referee_.reset();
  memory_ = {};
  has_last_stamp_ = false;
  wheel_targets_ = {};
  observation_ = Observation{};
}

const Observation& TransferLayer::parse(const RawPercepts& raw, FaultReports& faults) {
  Observation& obs = observation_;
  const double dt = has_last_stamp_ ? std::clamp((raw.stamp - last_stamp_).seconds(), 0.0, 0.25) : 0.0;
  last_stamp_ = raw.stamp;
  has_last_stamp_ = true;
  obs.stamp = raw.stamp;
  obs.vision_fresh = raw.vision_fresh;
  relocated_ = false;
  obs.status.ball_in_handler = raw.ball_in_handler;
  obs.status.kicker_ready = raw.kicker == KickerStatus::Ready;
  if (raw.version != kProtocolVersion) {
    report(faults, raw.stamp, Channel::None, FaultKind::OutOfRange, -1, raw.version);
    for (auto& o : obs.objects) o.seen = false;
    return obs;
  }
  parse_encoders(raw, faults);
  ego_compensate(dt);
  if (raw.vision_fresh) {
    parse_vision(raw, dt, faults);
  } else {
    for (auto& o : obs.objects) o.seen = false;
  }
  for (RefereeCommand c : raw.referee) {
    if (static_cast<int>(c) >= static_cast<int>(RefereeCommand::Count)) {
      report(faults, raw.stamp, Channel::Referee, FaultKind::OutOfRange, -1, static_cast<double>(c));
      continue;
    }
    referee_.apply(c);
  }
  parse_datagrams(raw, faults);
  obs.game = referee_.state();
  obs.relocated = relocated_;
  return obs;
}

void TransferLayer::parse_encoders(const RawPercepts& raw, FaultReports& faults) {
  Odometry& odo = observation_.odometry;
  odo = Odometry{};
  if (!raw.encoders.fresh) return;
  for (double w : raw.encoders.speeds) {
    if (std::isnan(w)) return report(faults, raw.stamp, Channel::Encoders, FaultKind::NotANumber, -1, w);
    if (std::isinf(w)) return report(faults, raw.stamp, Channel::Encoders, FaultKind::Infinite, -1, w);
    if (std::abs(w) > 1.5 * config_.motors.max_wheel_speed)
      return report(faults, raw.stamp, Channel::Encoders, FaultKind::OutOfRange, -1, w);
  }
  const BodyTwist t = kinematics_.forward(raw.encoders.speeds);
  odo = {true, t.vx, t.vy, t.omega};
}

void TransferLayer::ego_compensate(double dt) {
  const Odometry& odo = observation_.odometry;
  if (!odo.valid || dt <= 0.0) return;
  // The agent moved by v*dt and turned by omega*dt: old agent-frame points move the other way.
  const double turn = -odo.omega * dt;
  const double c = std::cos(turn), s = std::sin(turn);
  const Vec2 shift(odo.vx * dt, odo.vy * dt);
  auto move = [&](Vec2& p) {
    const Vec2 q = p - shift;
    p = Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y());
  };
  for (SlotMemory& m : memory_) {
    if (!m.valid) continue;
    move(m.last);
    for (int i = 0; i < m.history_size; ++i) move(m.history[i]);
  }
}

void TransferLayer::parse_vision(const RawPercepts& raw, double dt, FaultReports& faults) {
  Observation& obs = observation_;
  for (auto& o : obs.objects) o.seen = false;
  const Stamp now = raw.stamp;

  // Gather valid detections by kind. Goal posts are kept apart to form the goal centre.
  std::array<Vec2, 2> own_posts{}, opp_posts{};
  std::array<bool, 2> own_seen{}, opp_seen{};
  std::array<Vec2, kMaxMulti> multi[4];
  int multi_count[4] = {0, 0, 0, 0};
  const ObjectKind multi_kinds[4] = {ObjectKind::Teammate, ObjectKind::Opponent, ObjectKind::Obstacle, ObjectKind::Unknown};
  std::array<bool, kSlotCount> single_seen{};
  std::array<Vec2, kSlotCount> single_pos{};

  for (const VisionObject& v : raw.vision) {
    ObjectKind kind = ObjectKind::Unknown;
    int index = 0;
    if (!known_vision_id(v.id)) {
      report(faults, now, Channel::Vision, FaultKind::OutOfRange, -1, static_cast<double>(v.id));
      continue;
    }
    if (!classify(v.id, kind, index)) continue;
    // Goal posts share their goal's slot; robots report against their kind's first slot.
    const int fault_slot = slot_of(kind, kind == ObjectKind::OwnGoal || kind == ObjectKind::OppGoal ? 0 : std::min(index, slot_count(kind) - 1));
    if (std::isnan(v.distance) || std::isnan(v.angle)) {
      report(faults, now, Channel::Vision, FaultKind::NotANumber, fault_slot, v.distance);
      continue;
    }
    if (std::isinf(v.distance) || std::isinf(v.angle)) {
      report(faults, now, Channel::Vision, FaultKind::Infinite, fault_slot, v.distance);
      continue;
    }
    if (v.distance < 0.0 || v.distance > config_.max_vision_range || std::abs(v.angle) > 360.0) {
      report(faults, now, Channel::Vision, FaultKind::OutOfRange, fault_slot, v.distance);
      continue;
    }
    const Vec2 p = polar_to_vec(v.distance, normalize_deg(v.angle));
    if (kind == ObjectKind::OwnGoal || kind == ObjectKind::OppGoal) {
      auto& posts = kind == ObjectKind::OwnGoal ? own_posts : opp_posts;
      auto& seen = kind == ObjectKind::OwnGoal ? own_seen : opp_seen;
      if (!seen[index]) posts[index] = p;
      seen[index] = true;
      continue;
    }
    bool is_multi = false;
    for (int m = 0; m < 4; ++m) {
      if (kind != multi_kinds[m]) continue;
      is_multi = true;
      if (multi_count[m] < kMaxMulti) multi[m][multi_count[m]++] = p;
      else report(faults, now, Channel::Vision, FaultKind::Overflow, slot_of(kind, 0), multi_count[m]);
    }
    if (is_multi) continue;
    const int slot = slot_of(kind, index);
    // A second detection of a single object: keep the one nearer to where it was.
    if (single_seen[slot]) {
      const Vec2 ref = memory_[slot].valid ? memory_[slot].last : Vec2(0.0, 0.0);
      if ((p - ref).norm() >= (single_pos[slot] - ref).norm()) continue;
    }
    single_seen[slot] = true;
    single_pos[slot] = p;
  }
  // The goal is the midpoint of its posts. With one post hidden the centre is unknown this
  // frame (a post alone is a goal width/2 off): Predict coasts rather than jump.
  auto goal = [&](ObjectKind kind, const std::array<Vec2, 2>& posts, const std::array<bool, 2>& seen) {
    if (!seen[0] || !seen[1]) return;
    const int slot = slot_of(kind, 0);
    single_seen[slot] = true;
    single_pos[slot] = 0.5 * (posts[0] + posts[1]);
  };
  goal(ObjectKind::OwnGoal, own_posts, own_seen);
  goal(ObjectKind::OppGoal, opp_posts, opp_seen);

  // Landmarks cannot move. When most of them jump together, it is the agent that was moved
  // (picked up and put down: a "kidnapping"): one fault, and every memory starts afresh.
  int landmarks = 0, jumped = 0;
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const ObjectKind kind = kind_of_slot(slot);
    if (!single_seen[slot] || kind == ObjectKind::Ball || !memory_[slot].valid) continue;
    ++landmarks;
    jumped += (single_pos[slot] - memory_[slot].last).norm() > config_.jump_margin + config_.jump_margin_per_m * single_pos[slot].norm();
  }
  if (jumped >= 3 && 2 * jumped >= landmarks) {
    report(faults, now, Channel::Vision, FaultKind::ImpossibleJump, -1, jumped);
    memory_ = {};
    relocated_ = true;
  }
  for (int slot = 0; slot < kSlotCount; ++slot) {
    if (!single_seen[slot]) continue;
    const ObjectKind kind = kind_of_slot(slot);
    const double max_speed = kind == ObjectKind::Ball ? config_.max_ball_speed : 0.0;
    accept_single(slot, single_pos[slot], now, max_speed, dt, faults);
  }
  for (int m = 0; m < 4; ++m) associate(multi_kinds[m], multi[m].data(), multi_count[m], now, faults);
  for (SlotMemory& mem : memory_)
    if (mem.valid && (now - mem.stamp).seconds() > config_.memory_lifetime) mem = SlotMemory{};
}

void TransferLayer::accept_single(int slot, const Vec2& p, Stamp now, double max_speed, double dt,
                                  FaultReports& faults) {
  SlotMemory& m = memory_[slot];
  const bool odometry = observation_.odometry.valid;
  if (m.valid && odometry) {
    const double gap = std::max(dt, (now - m.stamp).seconds());
    // The agent's own motion is compensated by odometry; what remains is the object's own
    // motion, the odometry's slip and measurement noise.
    const double allowed = (max_speed + config_.odometry_slip * config_.max_robot_speed) * gap + config_.jump_margin +
                           config_.jump_margin_per_m * p.norm();
    const double jump = (p - m.last).norm();
    if (jump > allowed && m.rejections < config_.jump_reject_limit) {
      ++m.rejections;
      report(faults, now, Channel::Vision, FaultKind::ImpossibleJump, slot, jump);
      return;
    }
    if (jump > allowed) m.history_size = 0;  // it really moved: restart the filter there
  }
  m.valid = true;
  m.rejections = 0;
  m.last = p;
  m.stamp = now;
  const int window = std::clamp(config_.median_window, 1, 3);
  if (m.history_size == 3) {
    m.history[0] = m.history[1];
    m.history[1] = m.history[2];
    m.history[2] = p;
  } else {
    m.history[m.history_size++] = p;
  }
  const Vec2 filtered = window == 3 && m.history_size == 3 ? median3(m.history) : p;
  observation_.objects[slot] = ObservedObject::at(filtered);
}

void TransferLayer::associate(ObjectKind kind, const Vec2* detections, int count, Stamp now, FaultReports& faults) {
  const int first = first_slot(kind);
  const int last = first + slot_count(kind);
  std::array<bool, kMaxMulti> detection_used{};
  std::array<int, kSlotCount> detection_of_slot;
  detection_of_slot.fill(-1);
  // Every (detection, remembered slot) distance once: the greedy passes only compare them
  // (they ran the square roots once per pass, a third of this layer's time in a match).
  std::array<std::array<double, kMaxSlotsOfAKind>, kMaxMulti> distance;
  for (int d = 0; d < count; ++d)
    for (int s = first; s < last; ++s)
      distance[d][s - first] = memory_[s].valid ? (detections[d] - memory_[s].last).norm()
                                                : std::numeric_limits<double>::infinity();
  // Greedy nearest-neighbour: repeatedly join the closest remaining (detection, slot) pair
  // within the gate.
  for (;;) {
    double best = config_.association_gate;
    int best_d = -1, best_s = -1;
    for (int d = 0; d < count; ++d) {
      if (detection_used[d]) continue;
      for (int s = first; s < last; ++s) {
        if (detection_of_slot[s] >= 0) continue;
        const double dist = distance[d][s - first];
        if (dist < best) {
          best = dist;
          best_d = d;
          best_s = s;
        }
      }
    }
    if (best_d < 0) break;
    detection_used[best_d] = true;
    detection_of_slot[best_s] = best_d;
  }
  // New detections take free slots: never-used first, then the stalest unmatched one.
  for (int d = 0; d < count; ++d) {
    if (detection_used[d]) continue;
    int chosen = -1;
    for (int s = first; s < last; ++s) {
      if (detection_of_slot[s] >= 0) continue;
      if (chosen < 0 || (memory_[chosen].valid && (!memory_[s].valid || memory_[s].stamp < memory_[chosen].stamp)))
        chosen = s;
    }
    if (chosen < 0) {
      report(faults, now, Channel::Vision, FaultKind::Overflow, first, count);
      break;
    }
    detection_of_slot[chosen] = d;
  }
  for (int s = first; s < last; ++s) {
    const int d = detection_of_slot[s];
    if (d < 0) continue;
    SlotMemory& m = memory_[s];
    m.valid = true;
    m.last = detections[d];
    m.stamp = now;
    m.history_size = 0;
    observation_.objects[s] = ObservedObject::at(detections[d]);
  }
}

void TransferLayer::parse_datagrams(const RawPercepts& raw, FaultReports& faults) {
  IntranetNews& news = observation_.intranet;
  news = IntranetNews{};
  for (const RawDatagram& d : raw.datagrams) {
    const char* why = "";
    const auto decoded = decode_datagram(d, &why);
    if (!decoded) {
      // Well-formed datagrams of types this agent does not use (GUI, calibration, ...) are
      // ignored; only corrupt ones are faults.
      if (std::strncmp(why, "unsupported", 11) != 0)
        report(faults, raw.stamp, Channel::Intranet, FaultKind::CorruptDatagram, -1, d.size);
      continue;
    }
    if (const auto* player = std::get_if<PlayerDatagram>(&decoded->value)) {
      if (player->player_number == config_.player_number) continue;  // our own broadcast
      if (const auto* owning = std::get_if<BallOwningData>(&player->payload))
        news.teammate_owns_ball = news.teammate_owns_ball || owning->owning;
      continue;
    }
    const auto& coach = std::get<CoachDatagram>(decoded->value);
    if (coach.target_player != 0 && coach.target_player != config_.player_number) continue;
    if (const auto* p = std::get_if<StrategyData>(&coach.payload)) news.strategy = p->strategy;
    else if (const auto* b = std::get_if<BravityCoeffData>(&coach.payload)) news.bravity = *b;
    else if (const auto* v = std::get_if<VirtualPointData>(&coach.payload)) news.virtual_point = *v;
    else if (const auto* w = std::get_if<CoachWorldData>(&coach.payload)) news.coach_world = *w;
    else if (const auto* r = std::get_if<RefereeCommandData>(&coach.payload)) {
      // Commands that went by while no relay reached this player: the game state may be stale.
      if (const int lost = referee_.apply_relayed(*r); lost > 0)
        report(faults, raw.stamp, Channel::Intranet, FaultKind::OutOfSequence, -1, static_cast<double>(lost));
    }
  }
}

ActuatorCommand TransferLayer::encode(const MotionCommand& command, double dt, FaultReports& faults) {
  ActuatorCommand out;
  out.stamp = command.stamp;
  const double values[] = {command.velocity.x(), command.velocity.y(), command.omega, command.kick_power,
                          command.kick_elevation_deg};
  bool corrupt = command.version != kProtocolVersion;
  for (double v : values) corrupt = corrupt || !std::isfinite(v);
  if (corrupt) {
    // A corrupt command never reaches the motors: stop as fast as the profile allows.
    report(faults, command.stamp, Channel::Motors, FaultKind::CorruptCommand, -1, 0.0);
    wheel_targets_ = {};
    out.wheel_speeds = profiler_.step(wheel_targets_, dt, true);
    return out;
  }
  double power = command.kick_power;
  if (power < 0.0 || power > 1.0) {
    report(faults, command.stamp, Channel::Kicker, FaultKind::OutOfRange, -1, power);
    power = std::clamp(power, 0.0, 1.0);
  }
  double elevation = command.kick_elevation_deg;
  if (elevation < 0.0 || elevation >= 90.0) {
    report(faults, command.stamp, Channel::Kicker, FaultKind::OutOfRange, -1, elevation);
    elevation = std::clamp(elevation, 0.0, 89.0);
  }
  wheel_targets_ = limit_speed(kinematics_.inverse({command.velocity.x(), command.velocity.y(), command.omega}),
                               config_.motors.max_wheel_speed);
  out.wheel_speeds = profiler_.step(wheel_targets_, dt, command.emergency);
  out.kick = command.kick;
  out.kick_power = command.kick ? power : 0.0;
  out.kick_elevation_deg = command.kick ? elevation : 0.0;
  out.handler_on = command.handler_on;
  return out;
}

void TransferLayer::report_to_team(const TeamReport& report, ActuatorCommand& out) const {
  out.intranet.clear();
  const std::uint8_t me = config_.player_number;
  out.intranet.push_back(encode_datagram(PlayerDatagram{me, report.world}, report.sender));
  out.intranet.push_back(encode_datagram(PlayerDatagram{me, report.owning}, report.sender));
  out.intranet.push_back(encode_datagram(PlayerDatagram{me, report.decision}, report.sender));
  if (report.health) out.intranet.push_back(encode_datagram(PlayerDatagram{me, *report.health}, report.sender));
}

}  // namespace coulomb
