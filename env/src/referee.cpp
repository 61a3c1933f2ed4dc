#include "coulomb/env/referee.h"

#include <algorithm>
#include <cmath>

namespace coulomb {

RefereeCommand command_for(SetPiece piece, int team) {
  const bool m = team == 0;
  switch (piece) {
    case SetPiece::KickOff: return m ? RefereeCommand::KickOffMagenta : RefereeCommand::KickOffCyan;
    case SetPiece::FreeKick: return m ? RefereeCommand::FreeKickMagenta : RefereeCommand::FreeKickCyan;
    case SetPiece::GoalKick: return m ? RefereeCommand::GoalKickMagenta : RefereeCommand::GoalKickCyan;
    case SetPiece::ThrowIn: return m ? RefereeCommand::ThrowinMagenta : RefereeCommand::ThrowinCyan;
    case SetPiece::Corner: return m ? RefereeCommand::CornerMagenta : RefereeCommand::CornerCyan;
    case SetPiece::Penalty: return m ? RefereeCommand::PenaltyMagenta : RefereeCommand::PenaltyCyan;
    case SetPiece::DroppedBall:
    case SetPiece::None: break;
  }
  return RefereeCommand::DroppedBall;
}

Referee::Referee(const SceneConfig& scene, double match_seconds) : scene_(scene), match_seconds_(match_seconds) {}

void Referee::issue(RefereeCommand c, RefereeCommands& issued) {
  issued.push_back(c);
  last_command_ = c;
}

void Referee::kickoff_formation(int kicking_team, Simulation& sim) const {
  const double L = scene_.field.length / 2;
  // Team frame, attacking +x; player 0 is the goalkeeper.
  const Vec2 spots[kPlayersPerTeam] = {{-L + 0.5, 0.0}, {-1.5, 2.5}, {-1.5, -2.5}, {-4.0, 1.2}, {-4.0, -1.2}};
  for (int team = 0; team < 2; ++team) {
    const TeamFrame f = frame(team);
    for (int p = 0; p < kPlayersPerTeam; ++p) {
      Vec2 s = spots[p];
      if (team == kicking_team && p == 1) s = {-0.6, 0.0};  // the kicker, facing the ball
      const Vec2 field = f.to_field(s);
      const double yaw = f.attack_sign > 0 ? 0.0 : kPi;
      sim.set_robot_pose(team * kPlayersPerTeam + p, {field.x(), field.y(), yaw});
    }
  }
}

void Referee::clear_min_distance(Simulation& sim) const {
  if (piece_ == SetPiece::DroppedBall) return;
  for (int r = 0; r < kRobots; ++r) {
    if (r / kPlayersPerTeam == piece_team_) continue;
    const Pose2 p = sim.robot_pose(r);
    Vec2 d = Vec2(p.x, p.y) - spot_;
    if (d.norm() >= scene_.min_distance) continue;
    if (d.norm() < 1e-6) d = Vec2(-1.0, 0.0);
    const Vec2 moved = spot_ + d.normalized() * (scene_.min_distance + 0.1);
    const double L = scene_.field.length / 2 + scene_.field.border * 0.5, W = scene_.field.width / 2 + scene_.field.border * 0.5;
    sim.set_robot_pose(r, {std::clamp(moved.x(), -L, L), std::clamp(moved.y(), -W, W), p.yaw});
  }
}

void Referee::award(SetPiece piece, int team, const Vec2& spot, Simulation& sim, RefereeCommands& issued,
                    bool line_up) {
  if (last_command_ != RefereeCommand::Stop) issue(RefereeCommand::Stop, issued);
  piece_ = piece;
  piece_team_ = team;
  spot_ = spot;
  phase_ = Phase::Setup;
  phase_since_ = sim.time();
  sim.set_ball(spot_, {0.0, 0.0});
  // Teams line up by hand only before each half; after a goal the robots take their kick-off
  // positions themselves (the tree's set-piece strategies), as on a real field.
  if (line_up) kickoff_formation(team, sim);
  if (piece == SetPiece::DroppedBall) {
    ++stats_.dropped_balls;
    issue(RefereeCommand::DroppedBall, issued);
  } else {
    ++stats_.set_pieces[static_cast<std::size_t>(team)][static_cast<std::size_t>(piece)];
    issue(command_for(piece, team), issued);
  }
}

void Referee::update(Simulation& sim, int last_touch_team, RefereeCommands& issued) {
  const double t = sim.time();
  const double half_length = match_seconds_ / 2;
  if (phase_ == Phase::Ended) return;
  if (half_ == 0) {
    half_ = 1;
    issue(RefereeCommand::FirstHalf, issued);
    award(SetPiece::KickOff, 0, {0.0, 0.0}, sim, issued, true);
    return;
  }
  if (t >= half_ * half_length) {
    if (half_ == 2) {
      issue(RefereeCommand::Stop, issued);
      issue(RefereeCommand::EndGame, issued);
      phase_ = Phase::Ended;
      return;
    }
    issue(RefereeCommand::HalfTime, issued);
    half_ = 2;
    issue(RefereeCommand::SecondHalf, issued);
    award(SetPiece::KickOff, 1, {0.0, 0.0}, sim, issued, true);
    return;
  }
  if (phase_ == Phase::Setup) {
    sim.set_ball(spot_, {0.0, 0.0});  // the ball stays on its spot until Start
    if (t - phase_since_ >= scene_.setup_seconds) {
      clear_min_distance(sim);
      issue(RefereeCommand::Start, issued);
      phase_ = Phase::Playing;
      stall_anchor_ = spot_;
      stall_since_ = t;
    }
    return;
  }

  const FieldSpec& f = scene_.field;
  const double L = f.length / 2, W = f.width / 2, r = scene_.ball.radius;
  const Vec2 b = sim.ball_position();
  if (std::abs(b.x()) > L + r) {
    const int side = b.x() > 0 ? 1 : -1;
    const int attacker = attack_sign(0) == side ? 0 : 1;  // the team attacking this goal
    const int defender = 1 - attacker;
    if (std::abs(b.y()) < f.goal_width / 2 && sim.ball_height() < f.goal_height) {
      ++stats_.goals[static_cast<std::size_t>(attacker)];
      issue(attacker == 0 ? RefereeCommand::GoalMagenta : RefereeCommand::GoalCyan, issued);
      award(SetPiece::KickOff, defender, {0.0, 0.0}, sim, issued);
    } else if (last_touch_team == defender) {
      award(SetPiece::Corner, attacker, {side * (L - 0.3), (b.y() > 0 ? 1 : -1) * (W - 0.3)}, sim, issued);
    } else {
      award(SetPiece::GoalKick, defender, {side * (L - 1.0), 0.0}, sim, issued);
    }
    return;
  }
  if (std::abs(b.y()) > W + r) {
    const int team = last_touch_team < 0 ? (b.x() > 0 ? 1 : 0) : 1 - last_touch_team;
    award(SetPiece::ThrowIn, team, {std::clamp(b.x(), -L + 0.5, L - 0.5), (b.y() > 0 ? 1 : -1) * (W - 0.3)}, sim, issued);
    return;
  }
  if ((b - stall_anchor_).norm() > 0.5) {
    stall_anchor_ = b;
    stall_since_ = t;
  } else if (t - stall_since_ >= scene_.stalemate_seconds) {
    award(SetPiece::DroppedBall, -1, {std::clamp(b.x(), -L + 1.0, L - 1.0), std::clamp(b.y(), -W + 1.0, W - 1.0)}, sim, issued);
  }
}

}  // namespace coulomb
