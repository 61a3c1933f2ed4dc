#include "coulomb/coach/base_station.h"

#include <cmath>
#include <stdexcept>

#include "coulomb/transfer/intranet.h"

namespace coulomb {

// After the relay's first seconds the newest commands go out this often: a robot that was
// down then still learns the game's state once it is back.
constexpr double kRelayRepeatSeconds = 1.0;

BaseStation::BaseStation(CoachConfig config, const TeamFile& team, FieldSize field, std::unique_ptr<Gate> gate,
                         std::uint32_t session)
    : config_(std::move(config)),
      color_(config_.color.value_or(team.color)),
      coach_(team.theta, CoachModel{field}),
      strategy_names_(team.theta.strategies()),
      gate_(std::move(gate)) {
  recent_.session = session;
  if (config_.refbox) {
    RefboxClient::Config c;
    c.box = *config_.refbox;
    c.retry_max = Stamp::from_seconds(config_.refbox_retry_max);
    refbox_ = std::make_unique<RefboxClient>(c);
  }
}

void BaseStation::open() { gate_->open(); }

void BaseStation::keep_referee_link(Stamp now) {
  if (refbox_) refbox_->hold(now);
}

bool BaseStation::await_referee(std::uint32_t messages, Stamp now, double seconds) {
  return !refbox_ || refbox_->wait_for_messages(messages, now, seconds);
}

void BaseStation::continue_from(const BaseStation& other) {
  if (refbox_ || other.refbox_) throw std::logic_error("a base station linked to a referee box cannot be branched");
  color_ = other.color_;
  coach_ = other.coach_;
  strategy_names_ = other.strategy_names_;
  heard_ = other.heard_;
  faults_ = other.faults_;
  messages_ = other.messages_;
  out_ = other.out_;
  recent_ = other.recent_;
  serial_ = other.serial_;
  last_relayed_ = other.last_relayed_;
  last_repeat_ = other.last_repeat_;
  next_worldstate_ = other.next_worldstate_;
  stats_ = other.stats_;
}

void BaseStation::cycle(Stamp now) {
  ++stats_.cycles;
  heard_ = kNoPercepts;
  faults_.clear();
  gate_->read(now, heard_, faults_);
  stats_.faults += faults_.size();
  for (const RawDatagram& d : heard_.datagrams) {
    if (coach_.receive(d, now)) ++stats_.reports;
    else ++stats_.refused;
  }

  if (refbox_) {
    messages_.clear();
    refbox_->poll(now, messages_);
    // The box names teams by address; the relay names them by the colour the players take
    // themselves for (their team file's).
    for (const RefboxMessage& m : messages_) {
      if (const auto c = to_referee_command(m, color_, config_.team_address)) relay(*c, now);
      else ++stats_.not_relayed;
    }
  }

  out_.clear();
  coach_.decide(now, out_);
  if (last_relayed_) {
    const bool burst = (now - *last_relayed_).seconds() <= config_.relay_seconds;
    if (burst || !last_repeat_ || (now - *last_repeat_).seconds() >= kRelayRepeatSeconds) {
      out_.push_back(CoachDatagram{0, recent_});
      last_repeat_ = now;
    }
  }
  send(out_);

  if (refbox_ && refbox_->connected() && (!next_worldstate_ || now >= *next_worldstate_)) {
    refbox_->send_worldstate(worldstate());
    // On a fixed grid (a cycle's jitter must not stretch the period); after a gap, from now.
    const Stamp period = Stamp::from_seconds(config_.worldstate_period);
    next_worldstate_ = next_worldstate_ ? *next_worldstate_ + period : now + period;
    if (*next_worldstate_ <= now) next_worldstate_ = now + period;
  }
}

void BaseStation::relay(RefereeCommand command, Stamp now) {
  if (recent_.recent.full()) {
    for (std::size_t i = 1; i < recent_.recent.size(); ++i) recent_.recent[i - 1] = recent_.recent[i];
    recent_.recent.truncate(recent_.recent.size() - 1);
  }
  recent_.recent.push_back(command);
  recent_.serial = ++serial_;
  last_relayed_ = now;
  ++stats_.relayed;
}

// The output channels take a player's worth of datagrams per write (kMaxTeamDatagrams).
void BaseStation::send(const std::vector<CoachDatagram>& datagrams) {
  ActuatorCommand batch;
  for (std::size_t i = 0; i < datagrams.size(); ++i) {
    batch.intranet.push_back(encode_datagram(datagrams[i]));
    if (batch.intranet.full() || i + 1 == datagrams.size()) {
      gate_->write(batch);
      stats_.datagrams_sent += batch.intranet.size();
      batch.intranet.clear();
    }
  }
}

// In the team's frame (x toward the opponent goal, metres; yaw in radians): the coach knows
// no other, and the box logs what teams report.
RefboxWorldState BaseStation::worldstate() const {
  RefboxWorldState w;
  w.team_name = config_.team_name;
  const std::uint8_t s = coach_.strategy();
  w.intention = s < strategy_names_.size() ? strategy_names_[s] : "";
  for (int p = 1; p <= CoachAgent::kPlayers; ++p) {
    const std::optional<LinePose> pose = coach_.pose_of(p);
    if (!pose) continue;
    RefboxRobotState r;
    r.id = p;
    r.x = pose->position.x();
    r.y = pose->position.y();
    r.yaw = pose->heading_deg * M_PI / 180.0;
    r.ball_engaged = coach_.holder() == p;
    w.robots.push_back(r);
  }
  if (const auto ball = coach_.ball()) {
    RefboxBallState b;
    b.x = ball->x();
    b.y = ball->y();
    b.confidence = 1.0;
    w.balls.push_back(b);
  }
  return w;
}

}  // namespace coulomb
