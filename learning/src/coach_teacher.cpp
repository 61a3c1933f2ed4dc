#include "coulomb/learning/coach_teacher.h"

#include <algorithm>
#include <limits>

#include "coulomb/env/field_frame.h"
#include "coulomb/learning/primary_reinforcement.h"

namespace coulomb {

std::optional<TeacherTarget> coach_target(const Match& match, int robot, double speed_saturation) {
  if (robot % kPlayersPerTeam == 0 || !match.referee().playing()) return std::nullopt;  // the goalie: index 0
  const int team = team_of_robot(robot);
  const Simulation& sim = match.simulation();
  const TeamFrame frame = match.referee().frame(team);
  const FieldSpec& field = sim.scene().field;
  const Pose2 pose = frame.to_team(sim.robot_pose(robot));
  const Vec2 me(pose.x, pose.y);
  const Vec2 ball = frame.to_team(sim.ball_position());
  const Vec2 ball_velocity = frame.to_team(sim.ball_velocity());
  const Vec2 opp_goal(0.5 * field.length, 0.0), own_goal(-0.5 * field.length, 0.0);

  // The team's field player nearest the ball.
  int chaser = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int r = team * kPlayersPerTeam + 1; r < (team + 1) * kPlayersPerTeam; ++r) {
    const Pose2 p = frame.to_team(sim.robot_pose(r));
    const double d = (Vec2(p.x, p.y) - ball).norm();
    if (d < nearest) nearest = d, chaser = r;
  }
  const int holder = match.holder();
  const bool ours = holder >= 0 && team_of_robot(holder) == team;

  TeacherTarget t;
  if (holder == robot) {
    t.point = opp_goal;
  } else if (robot == chaser && !ours) {
    const double lead = std::min((ball - me).norm() / 2.5, 1.0);
    const Vec2 future = ball + lead * ball_velocity;
    const Vec2 to_goal = (opp_goal - future).normalized();
    const bool goal_side = (me - future).dot(to_goal) > 0.0;
    t.point = goal_side ? Vec2(future - 0.6 * to_goal) : future;
  } else if (ours) {
    const double side = (robot % 2 == 0 ? 1.0 : -1.0) * 3.0;
    t.point = Vec2(std::min(ball.x() + 2.5, 0.5 * field.length - 1.0),
                   std::clamp(ball.y() + side, -0.5 * field.width + 0.5, 0.5 * field.width - 0.5));
  } else {
    t.point = own_goal + 0.4 * (ball - own_goal);
  }
  const Polar where = relative(pose, t.point);
  const double length = speed_saturation * std::min(1.0, where.distance);
  t.vector = polar_to_vec(length, where.angle);
  return t;
}

}  // namespace coulomb
