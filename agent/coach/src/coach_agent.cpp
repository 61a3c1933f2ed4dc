#include "coulomb/coach/coach_agent.h"

#include <algorithm>
#include <limits>

#include "coulomb/transfer/intranet.h"

namespace coulomb {

CoachAgent::CoachAgent(const Theta& theta, CoachModel model) : model_(model) {
  auto find = [&](const char* name, int fallback) {
    const int i = theta.strategy_index(name);
    return i >= 0 ? i : fallback;
  };
  attack_ = find("Attack", 0);
  defend_ = find("Defend", attack_);
  counter_ = find("CounterAttack", attack_);
  strategy_ = static_cast<std::uint8_t>(attack_);
}

bool CoachAgent::receive(const RawDatagram& raw, Stamp now) {
  const std::optional<DecodedDatagram> decoded = decode_datagram(raw);
  const PlayerDatagram* report = decoded ? std::get_if<PlayerDatagram>(&decoded->value) : nullptr;
  if (report == nullptr || decoded->sender == AgentType::Coach || report->player_number < 1 ||
      report->player_number > kPlayers) {
    ++refused_;
    return false;
  }
  Heard& h = heard_[static_cast<std::size_t>(report->player_number - 1)];
  if (const auto* world = std::get_if<PlayerWorldData>(&report->payload)) {
    h.world_heard = true;
    h.world = *world;
    h.world_stamp = now;
    h.pose = pose_from_lines(*world, model_.field);
  } else if (const auto* owning = std::get_if<BallOwningData>(&report->payload)) {
    h.owning = owning->owning;
    h.owning_stamp = now;
  }
  // DecisionVector and Report data are the players' business with each other and the log.
  return true;
}

std::optional<LinePose> CoachAgent::pose_of(int player) const {
  if (player < 1 || player > kPlayers) return std::nullopt;
  return heard_[static_cast<std::size_t>(player - 1)].pose;
}

void CoachAgent::fuse(Stamp now) {
  // The ball: every fresh sighting placed on the field, the nearer sightings weighing more
  // (vision noise grows with distance).
  Vec2 sum(0.0, 0.0);
  double weights = 0.0;
  int nearest_reporter = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (int p = 1; p <= kPlayers; ++p) {
    const Heard& h = heard_[static_cast<std::size_t>(p - 1)];
    if (!h.world_heard || !h.world.ball_seen || !h.pose || !fresh(h.world_stamp, now, model_.report_lifetime)) continue;
    const double d = h.world.ball.distance;
    const double w = 1.0 / (0.25 + d * d);
    sum += w * placed_from(*h.pose, h.world.ball);
    weights += w;
    if (d < nearest) {
      nearest = d;
      nearest_reporter = p;
    }
  }
  ball_ = weights > 0.0 ? std::optional<Vec2>(sum / weights) : std::nullopt;

  // Who has it: a player that says it holds it; else what the player nearest the ball sees.
  holder_ = 0;
  double holder_distance = std::numeric_limits<double>::infinity();
  for (int p = 1; p <= kPlayers; ++p) {
    const Heard& h = heard_[static_cast<std::size_t>(p - 1)];
    if (!h.owning || !fresh(h.owning_stamp, now, model_.report_lifetime)) continue;
    const double d = h.world_heard && h.world.ball_seen ? h.world.ball.distance : std::numeric_limits<double>::max();
    if (holder_ == 0 || d < holder_distance) {
      holder_ = p;
      holder_distance = d;
    }
  }
  if (holder_ != 0) possession_ = TeamPossession::Ours;
  else if (!ball_) possession_ = TeamPossession::Unknown;
  else {
    switch (heard_[static_cast<std::size_t>(nearest_reporter - 1)].world.owner) {
      case BallOwner::Me:  // it sees the ball at its mouth but did not claim it: it has it
        holder_ = nearest_reporter;
        possession_ = TeamPossession::Ours;
        break;
      case BallOwner::Teammate: possession_ = TeamPossession::Ours; break;
      case BallOwner::Opponent: possession_ = TeamPossession::Theirs; break;
      default: possession_ = TeamPossession::Free; break;
    }
  }
}

void CoachAgent::decide(Stamp now, std::vector<CoachDatagram>& out) {
  fuse(now);
  // The strategy from possession and the ball's half; with the ball unknown it stands.
  if (ball_) {
    const bool own_half = ball_->x() < 0.0;
    if (possession_ == TeamPossession::Ours) strategy_ = static_cast<std::uint8_t>(own_half ? counter_ : attack_);
    else if (possession_ == TeamPossession::Theirs) strategy_ = static_cast<std::uint8_t>(defend_);
    else strategy_ = static_cast<std::uint8_t>(own_half ? defend_ : attack_);
  }
  for (int p = 1; p <= kPlayers; ++p) {
    const Heard& h = heard_[static_cast<std::size_t>(p - 1)];
    CoachWorldData world;
    switch (possession_) {
      case TeamPossession::Ours: world.owner = holder_ == p ? BallOwner::Me : BallOwner::Teammate; break;
      case TeamPossession::Theirs: world.owner = BallOwner::Opponent; break;
      case TeamPossession::Free: world.owner = BallOwner::Free; break;
      case TeamPossession::Unknown: world.owner = BallOwner::Invisible; break;
    }
    if (ball_ && h.world_heard && h.pose && fresh(h.world_stamp, now, model_.report_lifetime)) {
      const Polar seen = seen_from(*h.pose, *ball_);
      if (seen.distance <= kMaxCoachDistance) {
        world.ball_seen = true;
        world.ball = seen;
      }
    }
    const auto number = static_cast<std::uint8_t>(p);
    out.push_back(CoachDatagram{number, world});
    out.push_back(CoachDatagram{number, StrategyData{strategy_}});
  }
}

}  // namespace coulomb
