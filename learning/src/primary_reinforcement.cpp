#include "coulomb/learning/primary_reinforcement.h"

#include <algorithm>
#include <limits>

namespace coulomb {

int team_holder(const Match& match, int team) {
  const int h = match.holder();
  return h >= 0 && team_of(h) == team ? h : -1;
}

namespace {
int holder_team(const Match& match) { return match.holder() < 0 ? -1 : team_of(match.holder()); }
double ball_x_team(const Match& match, int team) {
  return match.referee().frame(team).to_team(match.simulation().ball_position()).x();
}
}  // namespace

void PrimaryReinforcement::begin(const Match& match, int team) {
  team_ = team;
  const auto& goals = match.referee().stats().goals;
  goals_for_ = goals[static_cast<std::size_t>(team)];
  goals_against_ = goals[static_cast<std::size_t>(1 - team)];
  possession_ = match.last_holder_team();  // a free ball is still the team's that held it last (a branched match's too)
  ball_x_ = ball_x_team(match, team);
  playing_ = match.referee().playing();
}

double PrimaryReinforcement::collect(const Match& match) {
  double r = 0.0;
  const auto& goals = match.referee().stats().goals;
  const int scored = goals[static_cast<std::size_t>(team_)] - goals_for_;
  const int conceded = goals[static_cast<std::size_t>(1 - team_)] - goals_against_;
  r += kGoalReward * (scored - conceded);
  goals_for_ += scored;
  goals_against_ += conceded;
  const int holder = holder_team(match);
  if (holder >= 0 && holder != possession_) {
    r += holder == team_ ? kPossessionReward : -kPossessionReward;
    possession_ = holder;
  }
  // Progress only while the ball rolls in play: a placement by the referee is nobody's doing.
  const double x = ball_x_team(match, team_);
  const bool playing = match.referee().playing();
  if (playing && playing_ && scored == 0 && conceded == 0)
    r += kProgressReward * (x - ball_x_) / (0.5 * match.simulation().scene().field.length);
  ball_x_ = x;
  playing_ = playing;
  return r;
}

TeamFeatures team_features(const Match& match, int team) {
  const Simulation& sim = match.simulation();
  const TeamFrame frame = match.referee().frame(team);
  const FieldSpec& field = sim.scene().field;
  const Vec2 ball = frame.to_team(sim.ball_position());
  const Vec2 velocity = frame.to_team(sim.ball_velocity());
  TeamFeatures f{};
  f[0] = ball.x() / (0.5 * field.length);
  f[1] = ball.y() / (0.5 * field.width);
  f[2] = velocity.x() / 5.0;
  f[3] = velocity.y() / 5.0;
  const int holder = holder_team(match);
  f[4] = holder == team ? 1.0 : 0.0;
  f[5] = holder == 1 - team ? 1.0 : 0.0;
  f[6] = holder < 0 ? 1.0 : 0.0;
  std::array<double, 2> nearest{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int r = 0; r < kRobots; ++r) {
    const Pose2 p = sim.robot_pose(r);
    const double d = (Vec2(p.x, p.y) - sim.ball_position()).norm();
    double& n = nearest[team_of(r) == team ? 0 : 1];
    n = std::min(n, d);
  }
  f[7] = std::min(nearest[0], 20.0) / 10.0;
  f[8] = std::min(nearest[1], 20.0) / 10.0;
  return f;
}

}  // namespace coulomb
