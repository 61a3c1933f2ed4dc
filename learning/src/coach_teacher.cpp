#include "coulomb/learning/coach_teacher.h"

#include <algorithm>

#include "coulomb/env/field_frame.h"
#include "coulomb/learning/primary_reinforcement.h"

namespace coulomb {

TeacherIntent intent_of_local(const std::string& local) {
  if (local == "GotoBall" || local == "Intercept") return TeacherIntent::WinBall;
  if (local == "Dribble" || local == "GotoGoal") return TeacherIntent::CarryBall;
  return TeacherIntent::None;
}

std::optional<TeacherTarget> coach_target(const Match& match, int robot, TeacherIntent intent, double speed_saturation) {
  if (intent == TeacherIntent::None || robot % kPlayersPerTeam == 0 || !match.referee().playing()) return std::nullopt;
  const int team = team_of(robot);
  const Simulation& sim = match.simulation();
  const TeamFrame frame = match.referee().frame(team);
  const FieldSpec& field = sim.scene().field;
  const Pose2 pose = frame.to_team(sim.robot_pose(robot));
  const Vec2 me(pose.x, pose.y);
  const Vec2 ball = frame.to_team(sim.ball_position());
  const Vec2 ball_velocity = frame.to_team(sim.ball_velocity());
  const Vec2 opp_goal(0.5 * field.length, 0.0);

  TeacherTarget t;
  if (intent == TeacherIntent::CarryBall) {
    if (match.holder() != robot) return std::nullopt;  // nothing to carry
    t.point = opp_goal;
  } else {
    const double lead = std::min((ball - me).norm() / 2.5, 1.0);
    const Vec2 future = ball + lead * ball_velocity;
    const Vec2 to_goal = (opp_goal - future).normalized();
    const bool goal_side = (me - future).dot(to_goal) > 0.0;
    t.point = goal_side ? Vec2(future - 0.6 * to_goal) : future;
  }
  const Polar where = relative(pose, t.point);
  const double length = speed_saturation * std::min(1.0, where.distance);
  t.vector = polar_to_vec(length, where.angle);
  return t;
}

}  // namespace coulomb
