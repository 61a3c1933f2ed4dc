#include "coulomb/env/coach.h"

#include "coulomb/env/mjcf.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {

Coach::Coach(int team, const Theta& theta) : team_(team) {
  auto find = [&](const char* name, int fallback) {
    const int i = theta.strategy_index(name);
    return i >= 0 ? i : fallback;
  };
  attack_ = find("Attack", 0);
  defend_ = find("Defend", attack_);
  counter_ = find("CounterAttack", attack_);
}

void Coach::update(const Simulation& sim, const TeamFrame& frame, int holder, int possessor,
                   std::vector<CoachMessage>& out) {
  const int owner = holder >= 0 ? holder : possessor;
  const int owner_team = owner < 0 ? -1 : owner / kPlayersPerTeam;
  const Vec2 ball = frame.to_team(sim.ball_position());
  if (owner_team == team_) strategy_ = static_cast<std::uint8_t>(ball.x() < 0.0 ? counter_ : attack_);
  else if (owner_team >= 0) strategy_ = static_cast<std::uint8_t>(defend_);
  else strategy_ = static_cast<std::uint8_t>(ball.x() < 0.0 ? defend_ : attack_);

  for (int p = 0; p < kPlayersPerTeam; ++p) {
    const int robot = team_ * kPlayersPerTeam + p;
    CoachWorldData world;
    world.ball_seen = true;
    world.ball = relative(frame.to_team(sim.robot_pose(robot)), ball);
    world.owner = owner < 0 ? BallOwner::Free
                            : (owner == robot ? BallOwner::Me
                                              : (owner_team == team_ ? BallOwner::Teammate : BallOwner::Opponent));
    const auto number = static_cast<std::uint8_t>(p + 1);
    out.push_back({robot, encode_datagram(CoachDatagram{number, world})});
    out.push_back({robot, encode_datagram(CoachDatagram{number, StrategyData{strategy_}})});
  }
}

}  // namespace coulomb
