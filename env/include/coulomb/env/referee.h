#pragma once
// The referee and its refbox: kick-off at the start of each half and after a goal, goal
// detection, throw-in, goal kick, corner, dropped ball after a stalemate, halves and end of
// game, Stop/Start, ball placement and the non-kicking team's minimum distance at set pieces.
// It speaks the thesis's RefereeCommand set, which the match delivers through every robot's gate.
#include <array>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/env/field_frame.h"
#include "coulomb/env/simulation.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

using RefereeCommands = BoundedVector<RefereeCommand, 4>;

struct RefereeStats {
  std::array<int, 2> goals{};
  std::array<std::array<int, 8>, 2> set_pieces{};  // [team][SetPiece] awarded to the team
  int dropped_balls{0};
};

class Referee {
 public:
  Referee(const SceneConfig& scene, double match_seconds);

  // One agent cycle: watches the ball, awards restarts, places the ball and issues commands.
  // `last_touch_team` is the team that touched the ball last (-1 if nobody yet).
  void update(Simulation& sim, int last_touch_team, RefereeCommands& issued);

  bool ended() const { return phase_ == Phase::Ended; }
  bool playing() const { return phase_ == Phase::Playing; }
  int half() const { return half_; }
  // +1 if the team attacks +x now; teams change ends at half time.
  int attack_sign(int team) const { return (team == 0 ? 1 : -1) * (half_ == 2 ? -1 : 1); }
  TeamFrame frame(int team) const { return {attack_sign(team)}; }
  const RefereeStats& stats() const { return stats_; }
  RefereeCommand last_command() const { return last_command_; }

 private:
  enum class Phase { Setup, Playing, Ended };
  void award(SetPiece piece, int team, const Vec2& spot, Simulation& sim, RefereeCommands& issued,
             bool line_up = false);
  void kickoff_formation(int kicking_team, Simulation& sim) const;
  void clear_min_distance(Simulation& sim) const;
  void issue(RefereeCommand c, RefereeCommands& issued);

  const SceneConfig& scene_;
  double match_seconds_;
  Phase phase_{Phase::Setup};
  int half_{0};  // 0 before the first kick-off
  double phase_since_{0.0};
  SetPiece piece_{SetPiece::None};
  int piece_team_{-1};
  Vec2 spot_{0.0, 0.0};
  Vec2 stall_anchor_{0.0, 0.0};
  double stall_since_{0.0};
  RefereeCommand last_command_{RefereeCommand::Stop};
  RefereeStats stats_;
};

// Team-colour forms of the set-piece commands: team 0 is Magenta, team 1 Cyan.
RefereeCommand command_for(SetPiece piece, int team);

}  // namespace coulomb
