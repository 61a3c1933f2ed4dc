#include "coulomb/env/match_stats.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "coulomb/env/field_frame.h"
#include "coulomb/env/mjcf.h"
#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

constexpr double kCarryReadingError = 0.0015;  // m: 2 x sqrt(2) x half a millimetre, rounded up
constexpr double kGravity = 9.81;
constexpr double kKickCycleSlack = 0.04;  // s: an agent cycle (30 Hz) and a little
constexpr double kStuckWanted = 0.5;  // m/s commanded ...
constexpr double kStuckMoving = 0.2;  // ... and less than this achieved

struct PieceOf {
  SetPiece piece{SetPiece::None};
  int team{-1};
};

PieceOf set_piece_of(RefereeCommand c) {
  switch (c) {
    case RefereeCommand::KickOffMagenta: return {SetPiece::KickOff, 0};
    case RefereeCommand::KickOffCyan: return {SetPiece::KickOff, 1};
    case RefereeCommand::FreeKickMagenta: return {SetPiece::FreeKick, 0};
    case RefereeCommand::FreeKickCyan: return {SetPiece::FreeKick, 1};
    case RefereeCommand::GoalKickMagenta: return {SetPiece::GoalKick, 0};
    case RefereeCommand::GoalKickCyan: return {SetPiece::GoalKick, 1};
    case RefereeCommand::ThrowinMagenta: return {SetPiece::ThrowIn, 0};
    case RefereeCommand::ThrowinCyan: return {SetPiece::ThrowIn, 1};
    case RefereeCommand::CornerMagenta: return {SetPiece::Corner, 0};
    case RefereeCommand::CornerCyan: return {SetPiece::Corner, 1};
    case RefereeCommand::PenaltyMagenta: return {SetPiece::Penalty, 0};
    case RefereeCommand::PenaltyCyan: return {SetPiece::Penalty, 1};
    case RefereeCommand::DroppedBall: return {SetPiece::DroppedBall, -1};
    default: return {};
  }
}

constexpr int team_of_robot(int r) { return r / (kFrameRobots / 2); }
constexpr bool is_goalie(int r) { return r % (kFrameRobots / 2) == 0; }

double hypot2(double x, double y) { return std::sqrt(x * x + y * y); }

}  // namespace

Histogram::Histogram(double bin_width, double max_value)
    : width_(bin_width), bins_(static_cast<std::size_t>(std::ceil(max_value / bin_width)) + 1, 0) {}

void Histogram::add(double v) {
  if (!(v >= 0.0)) v = 0.0;
  const auto i = std::min(bins_.size() - 1, static_cast<std::size_t>(v / width_));
  ++bins_[i];
  ++count_;
  max_ = std::max(max_, v);
}

void Histogram::merge(const Histogram& o) {
  for (std::size_t i = 0; i < bins_.size() && i < o.bins_.size(); ++i) bins_[i] += o.bins_[i];
  count_ += o.count_;
  max_ = std::max(max_, o.max_);
}

double Histogram::percentile(double p) const {
  if (count_ == 0) return 0.0;
  const double rank = p / 100.0 * static_cast<double>(count_);
  long seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (static_cast<double>(seen) >= rank && seen > 0) return std::min(max_, (static_cast<double>(i) + 1) * width_);
  }
  return max_;
}

void MatchStatistics::merge(const MatchStatistics& o) {
  for (GoalEvent g : o.goal_events) {
    g.match += matches;
    goal_events.push_back(g);
  }
  matches += o.matches;
  seconds += o.seconds;
  playing_seconds += o.playing_seconds;
  for (int t = 0; t < 2; ++t) {
    TeamPlayStats& a = teams[static_cast<std::size_t>(t)];
    const TeamPlayStats& b = o.teams[static_cast<std::size_t>(t)];
    a.goals += b.goals;
    a.goals_shot += b.goals_shot;
    a.goals_scramble += b.goals_scramble;
    a.own_goals_for += b.own_goals_for;
    a.shots += b.shots;
    a.shots_on_target += b.shots_on_target;
    a.saves += b.saves;
    a.passes_attempted += b.passes_attempted;
    a.passes_completed += b.passes_completed;
    a.possession_seconds += b.possession_seconds;
    a.carries_over_limit += b.carries_over_limit;
    a.carries_over_limit_uncalled += b.carries_over_limit_uncalled;
    for (std::size_t i = 0; i < a.fouls.size(); ++i) a.fouls[i] += b.fouls[i];
    for (std::size_t i = 0; i < a.restarts.size(); ++i) a.restarts[i] += b.restarts[i];
  }
  possession_changes += o.possession_changes;
  restarts += o.restarts;
  restarts_encroached += o.restarts_encroached;
  restarts_opponent_first += o.restarts_opponent_first;
  dropped_balls += o.dropped_balls;
  longest_carry = std::max(longest_carry, o.longest_carry);
  robot_contacts += o.robot_contacts;
  field_player_cycles += o.field_player_cycles;
  in_goal_cycles += o.in_goal_cycles;
  behind_line_cycles += o.behind_line_cycles;
  stuck_episodes += o.stuck_episodes;
  ball_speed.merge(o.ball_speed);
  robot_speed.merge(o.robot_speed);
  robot_acceleration.merge(o.robot_acceleration);
  ball_height_max = std::max(ball_height_max, o.ball_height_max);
}

StatsRules StatsRules::from(const SceneConfig& scene) {
  StatsRules r;
  r.field = scene.field;
  r.robot_radius = scene.robot.radius;
  r.ball_radius = scene.ball.radius;
  r.restart_distance = scene.min_distance;
  r.carry_limit = scene.carry_limit;
  return r;
}

StatsAccumulator::StatsAccumulator(const StatsRules& rules) : rules_(rules) {
  s_.matches = 1;
  stuck_since_.fill(-1.0);
}

void StatsAccumulator::on_touch(const PlayFrame& f, int r) {
  const int team = team_of_robot(r);
  if (restart_team_ != -2) {
    if (restart_team_ >= 0 && team != restart_team_) ++s_.restarts_opponent_first;
    restart_team_ = -2;
  }
  if (open_kick_ >= 0 && r != open_kick_) {
    const int kicking = team_of_robot(open_kick_);
    if (open_kick_on_target_ && team != kicking && is_goalie(r)) ++s_.teams[static_cast<std::size_t>(team)].saves;
  }
  open_kick_ = -1;
  if (last_touch_ >= 0 && last_touch_ != r && team_of_robot(last_touch_) == team) {
    const double travelled = hypot2(f.ball[0] - last_touch_ball_[0], f.ball[1] - last_touch_ball_[1]);
    if (travelled >= rules_.pass_distance) ++s_.teams[static_cast<std::size_t>(team)].passes_completed;
  }
  if (shot_team_ >= 0 && team == shot_team_) shot_team_ = -1;  // the shooters play on
  if (touch_team_ >= 0 && team != touch_team_) ++s_.possession_changes;
  touch_team_ = team;
  last_touch_ = r;
  last_touch_ball_ = {f.ball[0], f.ball[1]};
}

void StatsAccumulator::on_kick(const PlayFrame& f, int r) {
  const int team = team_of_robot(r);
  TeamPlayStats& t = s_.teams[static_cast<std::size_t>(team)];
  const double side = attack_sign(team, f.half), L = rules_.field.length / 2;
  const double bx = f.ball[0], by = f.ball[1], bz = f.ball[2], vx = f.ball[3], vy = f.ball[4], vz = f.ball[5];
  bool shot = false, on_target = false;
  if (side * vx > 1e-6) {
    // The frame holds the ball at the cycle's end: a kick from beside the line may have
    // crossed it already (tau < 0) in the cycle it left the kicker, and still be a shot.
    const double tau = (side * L - bx) / vx;
    const double y = by + vy * tau;
    shot = tau > -kKickCycleSlack && std::abs(y) < rules_.field.goal_width / 2;
    if (shot) {
      // Ballistic: on target if it passes the line under the bar, or comes down before it.
      const double z = bz + vz * tau - 0.5 * kGravity * tau * tau;
      const double landing = (vz + std::sqrt(std::max(0.0, vz * vz + 2 * kGravity * (bz - rules_.ball_radius)))) / kGravity;
      on_target = z <= rules_.field.goal_height - rules_.ball_radius || landing < tau;
    }
  }
  if (shot) {
    ++t.shots;
    if (on_target) ++t.shots_on_target;
  } else {
    ++t.passes_attempted;
  }
  if (on_target) {
    shot_team_ = team;
    shot_from_ = {bx, by};
    shot_at_ = f.t;
  }
  open_kick_ = r;
  open_kick_at_ = {bx, by};
  open_kick_is_shot_ = shot;
  open_kick_on_target_ = on_target;
}

void StatsAccumulator::on_goal(const PlayFrame& f, int scorer) {
  TeamPlayStats& t = s_.teams[static_cast<std::size_t>(scorer)];
  ++t.goals;
  const double side = attack_sign(scorer, f.half), L = rules_.field.length / 2;
  const bool deflected_shot = shot_team_ == scorer && last_touch_ >= 0 && team_of_robot(last_touch_) != scorer;
  GoalEvent goal;
  goal.t = f.t;
  goal.scorer = scorer;
  goal.last_touch = last_touch_;
  if (deflected_shot) {
    // A shot on target that a defender touched on its way in is the shooter's goal.
    goal.distance = hypot2(shot_from_[0] - side * L, shot_from_[1]);
    goal.kind = goal.distance >= rules_.shot_distance ? GoalKind::Shot : GoalKind::Scramble;
  } else {
    goal.distance = hypot2(last_touch_ball_[0] - side * L, last_touch_ball_[1]);
    if (last_touch_ >= 0 && team_of_robot(last_touch_) != scorer) goal.kind = GoalKind::OwnGoal;
    else goal.kind = last_touch_ >= 0 && goal.distance >= rules_.shot_distance ? GoalKind::Shot : GoalKind::Scramble;
  }
  switch (goal.kind) {
    case GoalKind::Shot: ++t.goals_shot; break;
    case GoalKind::Scramble: ++t.goals_scramble; break;
    case GoalKind::OwnGoal: ++t.own_goals_for; break;
  }
  s_.goal_events.push_back(goal);
  shot_team_ = -1;
}

void StatsAccumulator::on_start(const PlayFrame& f) {
  if (pending_piece_ == SetPiece::None) return;
  if (pending_piece_ != SetPiece::DroppedBall) {
    // The distance is to the restart spot: this frame already holds a cycle of play, in which
    // the taker may have kicked the ball toward an opponent.
    const double spot_x = has_previous_ && !previous_.playing ? previous_.ball[0] : f.ball[0];
    const double spot_y = has_previous_ && !previous_.playing ? previous_.ball[1] : f.ball[1];
    bool encroached = false;
    for (int r = 0; r < kFrameRobots; ++r) {
      if (team_of_robot(r) == pending_team_) continue;
      const RobotFrame& robot = f.robots[static_cast<std::size_t>(r)];
      // The keeper may defend on its goal line (Laws 13 and 14), as the referee allows.
      if (is_goalie(r) && on_own_goal_line(rules_.field, {attack_sign(team_of_robot(r), f.half)}, {robot.x, robot.y})) continue;
      // The rule's distance is to the robot's body, not its centre.
      if (hypot2(robot.x - spot_x, robot.y - spot_y) - rules_.robot_radius < rules_.restart_distance - 1e-9)
        encroached = true;
    }
    if (encroached) ++s_.restarts_encroached;
  }
  restart_team_ = pending_team_;
  pending_piece_ = SetPiece::None;
}

void StatsAccumulator::track_carry(const PlayFrame& f) {
  // A call ends the carry in the same frame (the referee stops play): read it first.
  for (const RefereeCall& c : f.calls)
    if (c.foul == Foul::Carrying && c.offender == carrier_) carry_called_ = true;
  if (f.holder != carrier_) {
    if (carrier_ >= 0) {
      s_.longest_carry = std::max(s_.longest_carry, carry_max_);
      // Frames hold positions to the millimetre: two rounded points can stand up to 1.5 mm
      // farther apart than the robot went (a carry of exactly the limit read as 3.0001 m).
      if (carry_max_ > rules_.carry_limit + kCarryReadingError) {
        TeamPlayStats& t = s_.teams[static_cast<std::size_t>(team_of_robot(carrier_))];
        ++t.carries_over_limit;
        if (!carry_called_) ++t.carries_over_limit_uncalled;
      }
    }
    carrier_ = f.holder;
    carry_max_ = 0.0;
    carry_called_ = false;
    if (carrier_ >= 0) {
      const RobotFrame& r = f.robots[static_cast<std::size_t>(carrier_)];
      carry_start_ = {r.x, r.y};
    }
  }
  if (carrier_ < 0) return;
  const RobotFrame& r = f.robots[static_cast<std::size_t>(carrier_)];
  carry_max_ = std::max(carry_max_, hypot2(r.x - carry_start_[0], r.y - carry_start_[1]));
}

void StatsAccumulator::track_robots(const PlayFrame& f) {
  const double dt = f.t - previous_.t;
  const double L = rules_.field.length / 2;
  for (int i = 0; i < kFrameRobots; ++i) {
    const RobotFrame& r = f.robots[static_cast<std::size_t>(i)];
    const RobotFrame& p = previous_.robots[static_cast<std::size_t>(i)];
    const double speed = hypot2(r.vx, r.vy);
    s_.robot_speed.add(speed);
    if (dt > 0.0) s_.robot_acceleration.add(hypot2(r.vx - p.vx, r.vy - p.vy) / dt);
    if (!is_goalie(i)) {
      ++s_.field_player_cycles;
      if (std::abs(r.x) > L) {
        ++s_.behind_line_cycles;
        if (std::abs(r.y) < rules_.field.goal_width / 2) ++s_.in_goal_cycles;
      }
    }
    double& since = stuck_since_[static_cast<std::size_t>(i)];
    if (r.wanted_speed >= kStuckWanted && speed < kStuckMoving) {
      if (since < 0.0) since = f.t;
      if (f.t - since >= rules_.stuck_seconds && !stuck_counted_[static_cast<std::size_t>(i)]) {
        ++s_.stuck_episodes;
        stuck_counted_[static_cast<std::size_t>(i)] = true;
      }
    } else {
      since = -1.0;
      stuck_counted_[static_cast<std::size_t>(i)] = false;
    }
  }
  s_.ball_speed.add(std::sqrt(f.ball[3] * f.ball[3] + f.ball[4] * f.ball[4] + f.ball[5] * f.ball[5]));
  s_.ball_height_max = std::max(s_.ball_height_max, f.ball[2]);
}

void StatsAccumulator::add(const PlayFrame& f) {
  const double dt = has_previous_ ? f.t - previous_.t : 0.0;
  s_.seconds = f.t;
  if (f.playing) s_.playing_seconds += dt;
  for (const RefereeCommand c : f.issued) {
    const PieceOf p = set_piece_of(c);
    if (p.piece != SetPiece::None) {
      ++s_.restarts;
      if (p.team < 0) ++s_.dropped_balls;
      else ++s_.teams[static_cast<std::size_t>(p.team)].restarts[static_cast<std::size_t>(p.piece)];
      pending_piece_ = p.piece;
      pending_team_ = p.team;
      // Play stopped: a pass or a kick does not carry over a restart.
      last_touch_ = -1;
      open_kick_ = -1;
      shot_team_ = -1;
    } else if (c == RefereeCommand::GoalMagenta || c == RefereeCommand::GoalCyan) {
      on_goal(f, c == RefereeCommand::GoalMagenta ? 0 : 1);
    } else if (c == RefereeCommand::Start) {
      on_start(f);
    }
  }
  for (const RefereeCall& c : f.calls)
    if (c.offender >= 0) ++s_.teams[static_cast<std::size_t>(team_of_robot(c.offender))].fouls[static_cast<std::size_t>(c.foul)];
  if (f.playing) {
    if (f.kicker >= 0) {
      if (f.kicker != last_touch_) on_touch(f, f.kicker);
      on_kick(f, f.kicker);
    }
    // A defender holding the ball, or 2 s, ends a shot. Not the kick's own frame: a ball shot
    // point-blank past a defender's mouth is still touching it when that frame is taken.
    if (shot_team_ >= 0 && ((f.holder >= 0 && team_of_robot(f.holder) != shot_team_ && f.t > shot_at_) ||
                            f.t - shot_at_ > 2.0))
      shot_team_ = -1;
    const int toucher = f.holder >= 0 ? f.holder : f.touch;
    if (toucher >= 0 && toucher != last_touch_) on_touch(f, toucher);
    // The pass distance runs from where the last toucher let the ball go.
    if (toucher >= 0 && toucher == last_touch_) last_touch_ball_ = {f.ball[0], f.ball[1]};
    if (touch_team_ >= 0) s_.teams[static_cast<std::size_t>(touch_team_)].possession_seconds += dt;
    if (has_previous_ && previous_.playing) {
      track_robots(f);
      s_.robot_contacts += static_cast<int>(std::bitset<64>(f.contacts & ~previous_.contacts).count());
    }
  }
  track_carry(f);
  previous_ = f;
  has_previous_ = true;
}

MatchStatistics StatsAccumulator::result() const {
  StatsAccumulator copy = *this;  // an open carry ends with the match
  PlayFrame end = previous_;
  end.holder = -1;
  end.calls.clear();
  copy.track_carry(end);
  return copy.s_;
}

MatchStatistics statistics_of(const std::vector<PlayFrame>& frames, const StatsRules& rules) {
  StatsAccumulator a(rules);
  for (const PlayFrame& f : frames) a.add(f);
  return a.result();
}

namespace {

struct Row {
  std::string name;
  double home, away;
  bool team_row;   // per team, else one number for the match (in `home`)
  bool per_10min;  // also shown as a rate per 10 minutes
  int decimals;
};

std::vector<Row> rows_of(const MatchStatistics& s) {
  const TeamPlayStats &h = s.teams[0], &a = s.teams[1];
  auto share = [](long part, long whole) { return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0; };
  const double possession = h.possession_seconds + a.possession_seconds;
  std::vector<Row> rows = {
      {"goals", double(h.goals), double(a.goals), true, true, 0},
      {"goals from shots >= 2 m", double(h.goals_shot), double(a.goals_shot), true, true, 0},
      {"goals from scrambles < 2 m", double(h.goals_scramble), double(a.goals_scramble), true, true, 0},
      {"own goals (for this team)", double(h.own_goals_for), double(a.own_goals_for), true, true, 0},
      {"shots", double(h.shots), double(a.shots), true, true, 0},
      {"shots on target", double(h.shots_on_target), double(a.shots_on_target), true, true, 0},
      {"saves", double(h.saves), double(a.saves), true, true, 0},
      {"kicks not at goal", double(h.passes_attempted), double(a.passes_attempted), true, true, 0},
      {"completed passes", double(h.passes_completed), double(a.passes_completed), true, true, 0},
      {"possession %", possession > 0 ? 100 * h.possession_seconds / possession : 0,
       possession > 0 ? 100 * a.possession_seconds / possession : 0, true, false, 1},
      {"carries over the limit", double(h.carries_over_limit), double(a.carries_over_limit), true, true, 0},
      {"carries over the limit without a foul called", double(h.carries_over_limit_uncalled), double(a.carries_over_limit_uncalled), true, true, 0},
  };
  for (int i = 0; i < kFoulCount; ++i)
    rows.push_back({std::string("fouls: ") + to_string(static_cast<Foul>(i)), double(h.fouls[static_cast<std::size_t>(i)]),
                    double(a.fouls[static_cast<std::size_t>(i)]), true, true, 0});
  for (int p = 1; p < 7; ++p)
    rows.push_back({std::string("restarts: ") + to_string(static_cast<SetPiece>(p)), double(h.restarts[static_cast<std::size_t>(p)]),
                    double(a.restarts[static_cast<std::size_t>(p)]), true, true, 0});
  const double minutes = s.playing_seconds / 60.0;
  const std::vector<Row> match_rows = {
      {"restarts: DroppedBall", double(s.dropped_balls), 0, false, true, 0},
      {"restarts", double(s.restarts), 0, false, true, 0},
      {"restarts with an opponent inside the distance at Start", double(s.restarts_encroached), 0, false, true, 0},
      {"restarts the opponent touched first", double(s.restarts_opponent_first), 0, false, true, 0},
      {"possession changes per minute of play", minutes > 0 ? s.possession_changes / minutes : 0, 0, false, false, 2},
      {"longest carry (m)", s.longest_carry, 0, false, false, 2},
      {"set-up share of the clock %", s.seconds > 0 ? 100 * (s.seconds - s.playing_seconds) / s.seconds : 0, 0, false, false, 1},
      {"ball speed p50 (m/s)", s.ball_speed.percentile(50), 0, false, false, 2},
      {"ball speed p95 (m/s)", s.ball_speed.percentile(95), 0, false, false, 2},
      {"ball speed max (m/s)", s.ball_speed.max(), 0, false, false, 2},
      {"ball height max (m, centre)", s.ball_height_max, 0, false, false, 3},
      {"robot speed p95 (m/s)", s.robot_speed.percentile(95), 0, false, false, 2},
      {"robot speed p99 (m/s)", s.robot_speed.percentile(99), 0, false, false, 2},
      {"robot acceleration p95 (m/s2)", s.robot_acceleration.percentile(95), 0, false, false, 2},
      {"robot acceleration p99 (m/s2)", s.robot_acceleration.percentile(99), 0, false, false, 2},
      {"robot-robot contacts per minute of play", minutes > 0 ? s.robot_contacts / minutes : 0, 0, false, false, 1},
      {"field-player time behind a goal line %", share(s.behind_line_cycles, s.field_player_cycles), 0, false, false, 2},
      {"field-player time inside a goal %", share(s.in_goal_cycles, s.field_player_cycles), 0, false, false, 2},
      {"robots stuck >= 3 s", double(s.stuck_episodes), 0, false, true, 0},
  };
  rows.insert(rows.end(), match_rows.begin(), match_rows.end());
  return rows;
}

// "goals from shots >= 2 m" -> "goals_from_shots_2_m": the JSON and CSV key of a row.
std::string key_of(const std::string& name) {
  std::string k;
  for (char c : name) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (word) k += c;
    else if (c >= 'A' && c <= 'Z') k += static_cast<char>(c - 'A' + 'a');
    else if (!k.empty() && k.back() != '_') k += '_';
  }
  while (!k.empty() && k.back() == '_') k.pop_back();
  return k;
}

std::string number(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string format_statistics(const MatchStatistics& s, const std::array<std::string, 2>& names) {
  std::ostringstream out;
  const double tens = s.seconds / 600.0;
  char line[256];
  std::snprintf(line, sizeof line, "%d match(es), %.1f min on the clock, %.1f min of play\n", s.matches, s.seconds / 60,
                s.playing_seconds / 60);
  out << line;
  std::snprintf(line, sizeof line, "%-56s %12.12s %12.12s %10s %12s\n", "", names[0].c_str(), names[1].c_str(), "total",
                "per 10 min");
  out << line;
  for (const Row& r : rows_of(s)) {
    const double total = r.team_row && r.name != "possession %" ? r.home + r.away : r.home;
    const std::string h = r.team_row ? number(r.home, r.decimals) : "", a = r.team_row ? number(r.away, r.decimals) : "";
    const std::string t = r.name == "possession %" ? "" : number(total, r.decimals);
    const std::string rate = r.per_10min && tens > 0 ? number(total / tens, 2) : "";
    std::snprintf(line, sizeof line, "%-56s %12s %12s %10s %12s\n", r.name.c_str(), h.c_str(), a.c_str(), t.c_str(), rate.c_str());
    out << line;
  }
  return out.str();
}

const char* goal_kind_name(GoalKind kind) {
  switch (kind) {
    case GoalKind::Shot: return "shot";
    case GoalKind::Scramble: return "scramble";
    case GoalKind::OwnGoal: return "own goal";
  }
  return "?";
}

namespace {
// The viewer's names: m1..m5 (Magenta, home), c1..c5 (Cyan, away).
std::string robot_label(int robot) { return robot < 0 ? "none" : robot_name(robot / kPlayersPerTeam, robot % kPlayersPerTeam); }
}  // namespace

std::string format_goal_events(const MatchStatistics& s, const std::vector<std::string>& logs,
                               const std::array<std::string, 2>& names) {
  std::ostringstream out;
  for (const GoalEvent& g : s.goal_events) {
    const std::size_t m = static_cast<std::size_t>(g.match);
    const std::string toucher = robot_label(g.last_touch);
    out << (g.match >= 0 && m < logs.size() ? logs[m] : "match " + std::to_string(g.match + 1)) << "#t=" << number(g.t, 2)
        << "&sel=" << toucher << "  " << goal_kind_name(g.kind) << "  for " << names[static_cast<std::size_t>(g.scorer)]
        << ", last touch " << toucher << " at " << number(g.distance, 1) << " m\n";
  }
  return out.str();
}

std::string statistics_json(const MatchStatistics& s, const std::array<std::string, 2>& names) {
  nlohmann::json j;
  j["matches"] = s.matches;
  j["clock_seconds"] = s.seconds;
  j["playing_seconds"] = s.playing_seconds;
  j["teams"] = {names[0], names[1]};
  nlohmann::json measures = nlohmann::json::object();
  for (const Row& r : rows_of(s)) {
    if (r.team_row) measures[key_of(r.name)] = {{"home", r.home}, {"away", r.away}};
    else measures[key_of(r.name)] = r.home;
  }
  j["measures"] = measures;
  nlohmann::json goals = nlohmann::json::array();
  for (const GoalEvent& g : s.goal_events)
    goals.push_back({{"match", g.match}, {"t", g.t}, {"team", g.scorer == 0 ? "home" : "away"}, {"kind", goal_kind_name(g.kind)},
                     {"last_touch", robot_label(g.last_touch)}, {"distance", g.distance}});
  j["goals"] = goals;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string statistics_csv(const MatchStatistics& s, const std::array<std::string, 2>& names) {
  auto quoted = [](const std::string& x) {
    std::string q = "\"";
    for (char c : x) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out = "measure,home,away,total,per_10min\n";
  out += "teams," + quoted(names[0]) + "," + quoted(names[1]) + ",,\n";
  const double tens = s.seconds / 600.0;
  for (const Row& r : rows_of(s)) {
    const double total = r.team_row ? r.home + r.away : r.home;
    out += key_of(r.name) + "," + (r.team_row ? number(r.home, 3) : "") + "," + (r.team_row ? number(r.away, 3) : "") + "," +
           (r.name == "possession %" ? "" : number(total, 3)) + "," + (r.per_10min && tens > 0 ? number(total / tens, 3) : "") + "\n";
  }
  return out;
}

}  // namespace coulomb
