#include "coulomb/env/referee.h"

#include <algorithm>
#include <cmath>

namespace coulomb {
namespace {

constexpr double kFoulSpeedRatio = 2.0;   // the charger drives at least this much faster into the other
constexpr double kBallOnSpot = 0.05;      // m: a ball pushed farther off its spot is not ready
constexpr double kBallPlacingSeconds = 1.0;  // after the set-up time, this long to get the ball to lie still
constexpr double kPushingSpeed = 0.3;     // m/s toward the other: still pushing
constexpr double kClearance = 0.05;       // m between bodies when the referee places something
// m beyond the rules' distance before Start: a referee waits until every robot is clearly out,
// not on the circle's edge where a twitch takes it back in.
constexpr double kStartMargin = 0.2;

}  // namespace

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
    case SetPiece::None:
    case SetPiece::Count: break;
  }
  return RefereeCommand::DroppedBall;
}

Referee::Referee(const SceneConfig& scene, double match_seconds) : scene_(&scene), match_seconds_(match_seconds) {
  in_area_since_.fill(-1.0);
}

void Referee::issue(RefereeCommand c, RefereeCommands& issued) {
  issued.push_back(c);
  last_command_ = c;
}

void Referee::kickoff_formation(int kicking_team, Simulation& sim) const {
  const double L = scene_->field.length / 2;
  // Team frame, attacking +x; player 0 is the goalkeeper. Before each half the teams line up
  // by hand, as they are placed on a real field; every other restart they reach themselves.
  const Vec2 spots[kPlayersPerTeam] = {{-L + 0.5, 0.0}, {-1.5, 3.5}, {-1.5, -3.5}, {-4.5, 1.5}, {-4.5, -1.5}};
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

int Referee::nearest_robot(const Simulation& sim, int team, const Vec2& point) const {
  int best = -1;
  double nearest = 1e9;
  for (int r = team * kPlayersPerTeam; r < (team + 1) * kPlayersPerTeam; ++r) {
    const Pose2 p = sim.robot_pose(r);
    const double d = (Vec2(p.x, p.y) - point).norm();
    if (d < nearest) {
      nearest = d;
      best = r;
    }
  }
  return best;
}

bool Referee::robot_legal(const Simulation& sim, int r, double margin) const {
  const Pose2 pose = sim.robot_pose(r);
  const Vec2 p(pose.x, pose.y);
  const double body = (p - spot_).norm() - scene_->robot.radius - margin;
  const int team = team_of(r);
  switch (piece_) {
    case SetPiece::None: return true;
    case SetPiece::DroppedBall: return body >= scene_->drop_ball_distance;
    case SetPiece::KickOff:
      // Law 8: every robot in its own half; the other team outside the distance (and so the circle).
      if (frame(team).to_team(p).x() > 0.0) return false;
      return team == piece_team_ || body >= scene_->min_distance;
    case SetPiece::Penalty: {
      // Law 14: only the taker and the defending keeper near the ball; the keeper on its line.
      if (r == nearest_robot(sim, piece_team_, spot_)) return true;
      if (team != piece_team_ && r % kPlayersPerTeam == 0) return keeper_on_its_line(r, p);
      return body >= scene_->min_distance;
    }
    default:
      // Law 13: at a free kick nearer the goal than the distance, defenders may stand on their
      // goal line between the posts; here only the keeper may (the goal area is its own).
      return team == piece_team_ || body >= scene_->min_distance || keeper_on_its_line(r, p);
  }
}

bool Referee::keeper_on_its_line(int r, const Vec2& p) const {
  return r % kPlayersPerTeam == 0 && on_own_goal_line(scene_->field, frame(team_of(r)), p);
}

bool Referee::positions_legal(const Simulation& sim) const {
  for (int r = 0; r < kRobots; ++r)
    if (!robot_legal(sim, r, kStartMargin)) return false;
  return true;
}

void Referee::move_out_of_the_way(Simulation& sim, RefereeCalls& calls) {
  const double L = scene_->field.length / 2, W = scene_->field.width / 2, R = scene_->robot.radius;
  // Placed inside the lines: a robot put behind a goal line or in a corner's border stays out of play.
  const double x_limit = L - R, y_limit = W - R;
  for (int r = 0; r < kRobots; ++r) {
    if (robot_legal(sim, r, kStartMargin)) continue;
    const Pose2 pose = sim.robot_pose(r);
    const Vec2 p(pose.x, pose.y);
    const TeamFrame f = frame(team_of(r));
    // Where the robot should be: out of the distance along its own bearing from the ball, in
    // its own half at a kick-off, on its line at a penalty; then the nearest free place to it.
    Vec2 away = p - spot_;
    if (away.norm() < 1e-6) away = f.to_field({-1.0, 0.0});
    const double distance = piece_ == SetPiece::DroppedBall ? scene_->drop_ball_distance : scene_->min_distance;
    Vec2 wanted = spot_ + away.normalized() * (distance + R + kStartMargin + 0.1);
    if (piece_ == SetPiece::KickOff && f.to_team(wanted).x() > -R) {
      const Vec2 t = f.to_team(wanted);
      wanted = f.to_field({-R - 0.15 - std::max(0.0, distance + R + kStartMargin + 0.1 - std::abs(t.y())), t.y()});
    }
    // The keeper goes onto its line when the ball is too near its goal to stand out of the distance.
    const bool ball_near_its_goal = (spot_ - f.to_field({-L, 0.0})).norm() < distance + R + kStartMargin + 1.0;
    if (r % kPlayersPerTeam == 0 && team_of(r) != piece_team_ &&
        (piece_ == SetPiece::Penalty || (piece_ != SetPiece::KickOff && piece_ != SetPiece::DroppedBall && ball_near_its_goal)))
      wanted = f.to_field({-L + 0.3, std::clamp(f.to_team(p).y(), -0.8, 0.8)});
    // A robot stranded beyond the lines comes back onto the field, then to the nearest legal place.
    wanted = {std::clamp(wanted.x(), -x_limit, x_limit), std::clamp(wanted.y(), -y_limit, y_limit)};
    bool placed = false;
    for (int ring = 0; ring <= 48 && !placed; ++ring) {
      const int steps = ring == 0 ? 1 : 16;
      for (int k = 0; k < steps && !placed; ++k) {
        const double a = 2 * kPi * k / steps;
        const Vec2 c = wanted + 0.25 * ring * Vec2(std::cos(a), std::sin(a));
        if (std::abs(c.x()) > x_limit || std::abs(c.y()) > y_limit) continue;
        if ((c - spot_).norm() < R + scene_->ball.radius + kClearance) continue;
        bool free = true;
        for (int o = 0; o < kRobots && free; ++o) {
          if (o == r) continue;
          const Pose2 q = sim.robot_pose(o);
          free = (Vec2(q.x, q.y) - c).norm() >= 2 * R + kClearance;
        }
        if (!free) continue;
        sim.set_robot_pose(r, {c.x(), c.y(), pose.yaw});
        if (!robot_legal(sim, r, kStartMargin)) {
          sim.set_robot_pose(r, pose);
          continue;
        }
        placed = true;
      }
    }
    ++stats_.repositioned;
    RefereeCall c;
    c.foul = Foul::Encroachment;
    c.offender = r;
    c.x = p.x();
    c.y = p.y();
    c.restart = SetPiece::None;  // the restart stands; the robot was moved out of it
    calls.push_back(c);
  }
}

bool Referee::clear_of_robots(const Simulation& sim, const Vec2& c) const {
  const double clear = scene_->robot.radius + scene_->ball.radius + kClearance;
  for (int r = 0; r < kRobots; ++r) {
    const Pose2 q = sim.robot_pose(r);
    if ((Vec2(q.x, q.y) - c).norm() < clear) return false;
  }
  return true;
}

Vec2 Referee::free_ball_spot(const Simulation& sim, Vec2 spot) const {
  if (clear_of_robots(sim, spot)) return spot;
  // The ball goes beside a robot standing on its spot, never into it, and on the field's side
  // of it if it can: placed behind a keeper on its goal-kick spot, the ball was pushed into
  // the keeper's own goal as it turned to take the kick. The field's side of the spot is
  // searched out to 1.2 m first (within 60° of the direction to the centre), then the rest.
  const double inward = spot.norm() > 1e-9 ? std::atan2(-spot.y(), -spot.x()) : 0.0;
  for (const bool field_side : {true, false})
    for (int ring = 1; ring <= 12; ++ring)
      for (int k = 0; k < 12; ++k) {
        const int side = k % 2 == 0 ? k / 2 : -(k + 1) / 2;  // 0, -1, 1, ..., -6: nearest the inward direction first
        if ((std::abs(side) <= 2) != field_side) continue;  // within 60° of the inward direction first
        const double a = inward + 2 * kPi * side / 12;
        const Vec2 c = spot + 0.1 * ring * Vec2(std::cos(a), std::sin(a));
        if (std::abs(c.x()) < scene_->field.length / 2 && std::abs(c.y()) < scene_->field.width / 2 && clear_of_robots(sim, c))
          return c;
      }
  return spot;
}

void Referee::award(SetPiece piece, int team, const Vec2& spot, Simulation& sim, RefereeCommands& issued,
                    bool line_up) {
  if (last_command_ != RefereeCommand::Stop) issue(RefereeCommand::Stop, issued);
  piece_ = piece;
  piece_team_ = team;
  phase_ = Phase::Setup;
  phase_since_ = sim.time();
  protected_ = false;
  carrier_ = -1;
  pushed_.fill(0.0);
  in_area_since_.fill(-1.0);
  if (line_up) kickoff_formation(team, sim);
  spot_ = free_ball_spot(sim, spot);
  sim.set_ball(spot_, {0.0, 0.0});
  if (piece == SetPiece::DroppedBall) {
    ++stats_.dropped_balls;
    issue(RefereeCommand::DroppedBall, issued);
  } else {
    ++stats_.set_pieces[static_cast<std::size_t>(team)][static_cast<std::size_t>(piece)];
    issue(command_for(piece, team), issued);
  }
}

void Referee::start_play(Simulation& sim, RefereeCommands& issued) {
  issue(RefereeCommand::Start, issued);
  phase_ = Phase::Playing;
  phase_since_ = sim.time();
  protected_ = piece_ != SetPiece::DroppedBall && piece_ != SetPiece::None;
  taker_ = piece_team_ >= 0 ? nearest_robot(sim, piece_team_, spot_) : -1;
  stall_anchor_ = spot_;
  stall_since_ = sim.time();
  contacts_ = sim.robot_contact_pairs();  // contacts from the set-up are not fouls in play
}

void Referee::call(const RefereeCall& c, Simulation& sim, RefereeCommands& issued, RefereeCalls& calls) {
  ++stats_.fouls[static_cast<std::size_t>(team_of(c.offender))][static_cast<std::size_t>(c.foul)];
  calls.push_back(c);
  const int to = 1 - team_of(c.offender);
  const double L = scene_->field.length / 2, W = scene_->field.width / 2;
  Vec2 spot(std::clamp(c.x, -L + 0.5, L - 0.5), std::clamp(c.y, -W + 0.5, W - 0.5));
  if (c.restart == SetPiece::Penalty) spot = frame(to).to_field({L - scene_->penalty_distance, 0.0});
  if (c.restart == SetPiece::GoalKick) spot = frame(to).to_field({-L + 1.0, 0.0});
  if (c.restart == SetPiece::FreeKick) {
    // A free kick inside the defenders' own penalty area is taken from its edge.
    const Vec2 t = frame(to).to_team(spot);
    if (t.x() > L - scene_->field.penalty_area_depth && std::abs(t.y()) < scene_->field.penalty_area_width / 2)
      spot = frame(to).to_field({L - scene_->field.penalty_area_depth - 0.25, t.y()});
  }
  award(c.restart, to, spot, sim, issued);
}

bool Referee::call_fouls(Simulation& sim, const RefereeInput& in, RefereeCommands& issued, RefereeCalls& calls) {
  const double L = scene_->field.length / 2, t = sim.time();
  const FieldSpec& field = scene_->field;
  auto position = [&](int r) {
    const Pose2 p = sim.robot_pose(r);
    return Vec2(p.x, p.y);
  };
  auto in_own_penalty_area = [&](int r) {
    const Vec2 p = frame(team_of(r)).to_team(position(r));
    return p.x() < -L + field.penalty_area_depth && std::abs(p.y()) < field.penalty_area_width / 2 && p.x() > -L - 0.5;
  };

  // Carrying (dribbling limit): measured from where the robot gained the ball.
  if (in.holder != carrier_) {
    carrier_ = in.holder;
    if (carrier_ >= 0) carry_start_ = position(carrier_);
  }
  if (carrier_ >= 0 && (position(carrier_) - carry_start_).norm() > scene_->carry_limit) {
    const Vec2 b = sim.ball_position();
    call({Foul::Carrying, carrier_, -1, b.x(), b.y(), SetPiece::FreeKick, 0.0}, sim, issued, calls);
    return true;
  }

  // Charging and pushing between opponents, from the contacts MuJoCo reports.
  const std::uint64_t now = sim.robot_contact_pairs();
  for (int a = 0; a < kRobots; ++a)
    for (int b = a + 1; b < kRobots; ++b) {
      const int k = pair_index(a, b);
      if (((now >> k) & 1u) == 0) {
        pushed_[static_cast<std::size_t>(k)] = 0.0;
        continue;
      }
      if (team_of(a) == team_of(b)) continue;
      const Vec2 pa = last_position_[static_cast<std::size_t>(a)], pb = last_position_[static_cast<std::size_t>(b)];
      Vec2 n = pb - pa;
      if (n.norm() < 1e-9) continue;
      n.normalize();
      int offender = -1, victim = -1;
      double how_hard = 0.0;
      if (((contacts_ >> k) & 1u) == 0) {
        // A new contact: who drove into whom, and how fast (velocities before the contact).
        const double ca = last_velocity_[static_cast<std::size_t>(a)].dot(n);
        const double cb = -last_velocity_[static_cast<std::size_t>(b)].dot(n);
        if (ca >= scene_->push_speed && ca >= kFoulSpeedRatio * std::max(cb, 0.0)) offender = a, victim = b, how_hard = ca;
        if (cb >= scene_->push_speed && cb >= kFoulSpeedRatio * std::max(ca, 0.0)) offender = b, victim = a, how_hard = cb;
      } else {
        // A lasting contact: how far the one driving into the other has shoved it.
        const Vec2 va = sim.robot_velocity_world(a), vb = sim.robot_velocity_world(b);
        const double ca = va.dot(n), cb = -vb.dot(n);
        double& shove = pushed_[static_cast<std::size_t>(k)];  // > 0: a shoves b; < 0: b shoves a
        const double dt = scene_->control_period();
        if (ca > kPushingSpeed && cb < kPushingSpeed) shove += std::max(0.0, vb.dot(n)) * dt;
        else if (cb > kPushingSpeed && ca < kPushingSpeed) shove -= std::max(0.0, -va.dot(n)) * dt;
        if (shove >= scene_->push_distance) offender = a, victim = b, how_hard = shove;
        if (shove <= -scene_->push_distance) offender = b, victim = a, how_hard = -shove;
      }
      if (offender < 0) continue;
      const Vec2 at = 0.5 * (position(a) + position(b));
      const SetPiece restart = in_own_penalty_area(offender) ? SetPiece::Penalty : SetPiece::FreeKick;
      call({Foul::Pushing, offender, victim, at.x(), at.y(), restart, how_hard * scene_->robot.mass}, sim, issued, calls);
      return true;
    }
  contacts_ = now;

  // Goal areas: only the keeper in its own; no attacker in the opponents'.
  for (int r = 0; r < kRobots; ++r) {
    const Vec2 p = frame(team_of(r)).to_team(position(r));
    const bool own = p.x() < -L + field.goal_area_depth && p.x() > -L - 0.5 && std::abs(p.y()) < field.goal_area_width / 2;
    const bool theirs = p.x() > L - field.goal_area_depth && p.x() < L + 0.5 && std::abs(p.y()) < field.goal_area_width / 2;
    const bool offending = theirs || (own && r % kPlayersPerTeam != 0);
    double& since = in_area_since_[static_cast<std::size_t>(r)];
    if (!offending) {
      since = -1.0;
      continue;
    }
    if (since < 0.0) since = t;
    if (t - since <= scene_->area_seconds) continue;
    const Vec2 at = position(r);
    if (theirs) call({Foul::GoalAreaAttacker, r, -1, at.x(), at.y(), SetPiece::GoalKick, 0.0}, sim, issued, calls);
    else call({Foul::GoalAreaDefender, r, -1, at.x(), at.y(), SetPiece::FreeKick, 0.0}, sim, issued, calls);
    return true;
  }
  return false;
}

bool Referee::ball_out(Simulation& sim, int last_touch_team, RefereeCommands& issued) {
  const FieldSpec& f = scene_->field;
  const double L = f.length / 2, W = f.width / 2, r = scene_->ball.radius;
  const Vec2 b = sim.ball_position();
  // Law 9: out when the whole ball is over the line.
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
    return true;
  }
  if (std::abs(b.y()) > W + r) {
    const int team = last_touch_team < 0 ? (b.x() > 0 ? 1 : 0) : 1 - last_touch_team;
    award(SetPiece::ThrowIn, team, {std::clamp(b.x(), -L + 0.5, L - 0.5), (b.y() > 0 ? 1 : -1) * (W - 0.3)}, sim, issued);
    return true;
  }
  return false;
}

void Referee::update(Simulation& sim, const RefereeInput& in, RefereeCommands& issued, RefereeCalls& calls) {
  const double t = sim.time();
  const double half_length = match_seconds_ / 2;
  if (phase_ == Phase::Ended) return;
  if (half_ == 0) {
    half_ = 1;
    issue(RefereeCommand::FirstHalf, issued);
    award(SetPiece::KickOff, 0, {0.0, 0.0}, sim, issued, true);
  } else if (t >= half_ * half_length) {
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
  } else if (phase_ == Phase::Setup) {
    // The ball stays on its spot until Start, put back at rest whenever it is pushed off, but
    // never into a robot standing there: a ball placed into a body (or a handler's mouth) is
    // shot out by the contact, at 5-6 m/s. Law 13: the ball is stationary on its spot when
    // play restarts, judged where it lay through the cycle, before it is put back.
    const bool ball_on_spot = (sim.ball_position() - spot_).norm() <= kBallOnSpot;
    if (clear_of_robots(sim, spot_)) sim.set_ball(spot_, {0.0, 0.0});
    const double elapsed = t - phase_since_;
    if (elapsed >= scene_->min_setup_seconds && positions_legal(sim) && ball_on_spot) {
      start_play(sim, issued);
    } else if (elapsed >= scene_->setup_seconds) {
      if (!ball_on_spot && elapsed < scene_->setup_seconds + kBallPlacingSeconds) {
        // First the ball, beside a robot on its spot, then the distances from it; play starts
        // once it has lain there through a cycle.
        spot_ = free_ball_spot(sim, spot_);
        sim.set_ball(spot_, {0.0, 0.0});
        move_out_of_the_way(sim, calls);
      } else {
        move_out_of_the_way(sim, calls);  // only what the robots could not do themselves
        start_play(sim, issued);
      }
    }
  } else if (!call_fouls(sim, in, issued, calls) && !ball_out(sim, in.last_touch_team, issued)) {
    const Vec2 b = sim.ball_position();
    if (protected_) {
      // Law 13: the opponents may not play the ball before it is in play; a touch is a retake.
      if (in.touch >= 0 && team_of(in.touch) != piece_team_) {
        const Pose2 p = sim.robot_pose(in.touch);
        RefereeCall c{Foul::Encroachment, in.touch, taker_, p.x, p.y, piece_, 0.0};
        ++stats_.fouls[static_cast<std::size_t>(team_of(in.touch))][static_cast<std::size_t>(Foul::Encroachment)];
        calls.push_back(c);
        award(piece_, piece_team_, spot_, sim, issued);
      } else if ((b - spot_).norm() >= scene_->in_play_distance || t - phase_since_ >= scene_->restart_seconds) {
        protected_ = false;
      }
    }
    if (phase_ == Phase::Playing && !protected_) {
      if ((b - stall_anchor_).norm() > 0.5) {
        stall_anchor_ = b;
        stall_since_ = t;
      } else if (t - stall_since_ >= scene_->stalemate_seconds) {
        const double L = scene_->field.length / 2, W = scene_->field.width / 2;
        award(SetPiece::DroppedBall, -1, {std::clamp(b.x(), -L + 1.0, L - 1.0), std::clamp(b.y(), -W + 1.0, W - 1.0)}, sim,
              issued);
      }
    }
  }
  for (int r = 0; r < kRobots; ++r) {
    const Pose2 p = sim.robot_pose(r);
    last_position_[static_cast<std::size_t>(r)] = {p.x, p.y};
    last_velocity_[static_cast<std::size_t>(r)] = sim.robot_velocity_world(r);
  }
}

}  // namespace coulomb
