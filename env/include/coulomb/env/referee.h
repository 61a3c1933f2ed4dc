#pragma once
// The referee and its refbox, by the MSL Rules and Regulations (2018/2019; configs/README.md
// cites each behaviour): kick-offs at each half and after a goal, goals, throw-ins, goal kicks,
// corners, dropped balls after a stalemate, fouls (pushing and charging from MuJoCo's contacts,
// carrying the ball beyond the dribbling limit, robots in the goal areas) with their free kicks
// and penalties, and restarts as MSL takes them: the robots reposition themselves, Start comes
// once the positions are legal (or the set-up time is out, when a robot still in the way is
// moved out of it, never into an overlap), and the taker is protected until the ball is in play.
#include <array>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/env/field_frame.h"
#include "coulomb/env/play_frame.h"
#include "coulomb/env/simulation.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

using RefereeCommands = BoundedVector<RefereeCommand, 8>;
using RefereeCalls = BoundedVector<RefereeCall, 4>;

struct RefereeStats {
  std::array<int, 2> goals{};
  std::array<std::array<int, kSetPieceCount>, 2> set_pieces{};  // [team][SetPiece] awarded to the team
  int dropped_balls{0};
  std::array<std::array<int, kFoulCount>, 2> fouls{};  // [offending team][Foul]
  int repositioned{0};  // robots the referee moved out of the way at the end of a set-up
};

// What the match tells the referee each cycle besides the physics.
struct RefereeInput {
  int last_touch_team{-1};  // team that touched the ball last (-1: nobody yet)
  int touch{-1};            // robot that touched the ball in the last cycle (-1: none)
  int holder{-1};           // robot whose handler holds the ball
};

class Referee {
 public:
  Referee(const SceneConfig& scene, double match_seconds);
  // A branched match's referee: `other`'s state, judging by `scene` (the branch's own copy).
  Referee(const Referee& other, const SceneConfig& scene) : Referee(other) { scene_ = &scene; }

  // One agent cycle: watches ball and robots, calls fouls, awards restarts, places the ball
  // and issues commands.
  void update(Simulation& sim, const RefereeInput& input, RefereeCommands& issued, RefereeCalls& calls);
  void update(Simulation& sim, int last_touch_team, RefereeCommands& issued) {
    RefereeCalls calls;
    update(sim, {last_touch_team, -1, -1}, issued, calls);
  }

  bool ended() const { return phase_ == Phase::Ended; }
  // From Start on: robots may kick. The restart may still be protected (restart_protected()).
  bool playing() const { return phase_ == Phase::Playing; }
  bool restart_protected() const { return phase_ == Phase::Playing && protected_; }
  int half() const { return half_; }
  // +1 if the team attacks +x now; teams change ends at half time.
  int attack_sign(int team) const { return (team == 0 ? 1 : -1) * (half_ == 2 ? -1 : 1); }
  TeamFrame frame(int team) const { return {attack_sign(team)}; }
  const RefereeStats& stats() const { return stats_; }
  RefereeCommand last_command() const { return last_command_; }
  SetPiece set_piece() const { return piece_; }
  int set_piece_team() const { return piece_team_; }

 private:
  enum class Phase { Setup, Playing, Ended };
  void award(SetPiece piece, int team, const Vec2& spot, Simulation& sim, RefereeCommands& issued,
             bool line_up = false);
  void kickoff_formation(int kicking_team, Simulation& sim) const;
  bool positions_legal(const Simulation& sim) const;
  bool robot_legal(const Simulation& sim, int robot, double margin = 0.0) const;
  // The keeper standing on its own goal line between the posts (Laws 13 and 14).
  bool keeper_on_its_line(int robot, const Vec2& p) const;
  void move_out_of_the_way(Simulation& sim, RefereeCalls& calls);
  void start_play(Simulation& sim, RefereeCommands& issued);
  bool call_fouls(Simulation& sim, const RefereeInput& input, RefereeCommands& issued, RefereeCalls& calls);
  void call(const RefereeCall& c, Simulation& sim, RefereeCommands& issued, RefereeCalls& calls);
  bool ball_out(Simulation& sim, int last_touch_team, RefereeCommands& issued);
  bool clear_of_robots(const Simulation& sim, const Vec2& point) const;  // no robot body within a ball's reach
  Vec2 free_ball_spot(const Simulation& sim, Vec2 spot) const;
  int nearest_robot(const Simulation& sim, int team, const Vec2& point) const;
  void issue(RefereeCommand c, RefereeCommands& issued);

  const SceneConfig* scene_;
  double match_seconds_;
  Phase phase_{Phase::Setup};
  int half_{0};  // 0 before the first kick-off
  double phase_since_{0.0};
  SetPiece piece_{SetPiece::None};
  int piece_team_{-1};
  int taker_{-1};  // the taking team's robot nearest the ball at Start (penalties: the only one near)
  Vec2 spot_{0.0, 0.0};
  bool protected_{false};
  Vec2 stall_anchor_{0.0, 0.0};
  double stall_since_{0.0};
  // Fouls.
  int carrier_{-1};
  Vec2 carry_start_{0.0, 0.0};
  std::uint64_t contacts_{0};
  std::array<Vec2, kRobots> last_position_{};
  std::array<Vec2, kRobots> last_velocity_{};
  std::array<double, 45> pushed_{};  // per contact pair: displacement of the pushed robot so far
  std::array<double, kRobots> in_area_since_{};
  RefereeCommand last_command_{RefereeCommand::Stop};
  RefereeStats stats_;
};

// Team-colour forms of the set-piece commands: team 0 is Magenta, team 1 Cyan.
RefereeCommand command_for(SetPiece piece, int team);

}  // namespace coulomb
