#pragma once
// The coach agent (thesis §4.1, the team's base station). It knows only what its players
// report over the intranet (program 5.6): each World report places its sender on the field
// from the lines it sees (line_pose.h) and carries its ball and its own-eyes owner; BallOwning
// says who holds the ball. The coach fuses the balls into one, decides who owns it and the
// team's strategy (possession and field half), and tells every player the ball in the
// player's own frame, the owner and the strategy. A ball no robot sees is unknown to it too.
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "coulomb/coach/line_pose.h"
#include "coulomb/core/stamp.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

struct CoachModel {
  FieldSize field;
  // s: a report older than this is not fused. A player is placed from its latest World report
  // alone: an older placement would put a fresh sighting metres off (a robot runs 3.7 m/s).
  double report_lifetime{0.25};
};

// What the coach makes of its team's reports in one cycle.
enum class TeamPossession : std::uint8_t { Ours, Theirs, Free, Unknown };

class CoachAgent {
 public:
  static constexpr int kPlayers = 5;  // shirt numbers 1..5

  explicit CoachAgent(const Theta& theta, CoachModel model = {});

  // One intranet datagram heard at `now`. False (and counted) for anything that is not a
  // player's report: undecodable, a coach's datagram, a shirt number outside 1..kPlayers.
  bool receive(const RawDatagram& raw, Stamp now);
  // This cycle's datagrams: for every player its world (when the coach can place it) and the
  // strategy, addressed by shirt number.
  void decide(Stamp now, std::vector<CoachDatagram>& out);

  std::uint8_t strategy() const { return strategy_; }
  std::optional<Vec2> ball() const { return ball_; }  // team frame, as fused at the last decide
  TeamPossession possession() const { return possession_; }
  int holder() const { return holder_; }  // shirt number of the player holding the ball, 0: none
  std::optional<LinePose> pose_of(int player) const;
  std::size_t refused() const { return refused_; }

 private:
  struct Heard {
    bool world_heard{false};
    Stamp world_stamp;
    PlayerWorldData world;
    std::optional<LinePose> pose;  // from that same report
    bool owning{false};
    Stamp owning_stamp;
  };
  bool fresh(Stamp stamp, Stamp now, double lifetime) const {
    return (now - stamp).seconds() <= lifetime && stamp <= now;
  }
  void fuse(Stamp now);

  CoachModel model_;
  int attack_{0}, defend_{0}, counter_{0};
  std::array<Heard, kPlayers> heard_{};
  std::uint8_t strategy_{0};
  std::optional<Vec2> ball_;
  TeamPossession possession_{TeamPossession::Unknown};
  int holder_{0};
  std::size_t refused_{0};
};

}  // namespace coulomb
