#include "coulomb/env/sim_gate.h"

#include <array>
#include <cmath>
#include <cstdint>

// Boost's normal draws by the ziggurat method: 10 ns against libstdc++'s 22 ns here, and the
// camera draws two per object, 48 per robot per frame.
#include <boost/random/normal_distribution.hpp>

namespace coulomb {
namespace {

// A draw that comes out true with probability p, from one engine call: a uniform double
// cost 12 ns here, an integer compare 3 ns.
class Chance {
 public:
  explicit Chance(double p)
      : always_(p >= 1.0), threshold_(p <= 0.0 || p >= 1.0 ? 0 : static_cast<std::uint64_t>(p * 0x1p64)) {}
  bool operator()(std::mt19937_64& rng) const { return always_ || rng() < threshold_; }

 private:
  bool always_;
  std::uint64_t threshold_;
};

// Every robot's centre in the team frame, found once per camera frame.
using RobotCentres = std::array<Vec2, kRobots>;

// True when a robot other than `self` and `target` stands between the camera and `p`.
bool occluded(const RobotCentres& centres, int self, int target, const Pose2& me, const Vec2& p, double radius) {
  const Vec2 origin(me.x, me.y);
  const Vec2 ray = p - origin;
  const double length = ray.norm();
  if (length < 1e-9) return false;
  const Vec2 dir = ray / length;
  for (int r = 0; r < kRobots; ++r) {
    if (r == self || r == target) continue;
    const Vec2 c = centres[static_cast<std::size_t>(r)] - origin;
    const double along = c.dot(dir);
    if (along <= 0.0 || along >= length) continue;
    if ((c - along * dir).norm() < radius) return true;
  }
  return false;
}

}  // namespace

void SimIntranetInput::read(Stamp, RawPercepts& into, FaultReports&) {
  std::size_t taken = 0;
  while (taken < waiting_.size() && into.datagrams.push_back(waiting_[taken])) ++taken;
  waiting_.erase(waiting_.begin(), waiting_.begin() + static_cast<std::ptrdiff_t>(taken));
}

void SimIntranetOutput::write(const ActuatorCommand& command) {
  for (const RawDatagram& d : command.intranet) sent_.push_back(d);
}

void sense_vision(const Simulation& sim, const SceneConfig& scene, const TeamFrame& frame, int self,
                  std::mt19937_64& rng, RawPercepts& out) {
  const VisionSpec& v = scene.vision;
  const Pose2 me = frame.to_team(sim.robot_pose(self));
  RobotCentres centres;
  for (int r = 0; r < kRobots; ++r) {
    const Pose2 q = frame.to_team(sim.robot_pose(r));
    centres[static_cast<std::size_t>(r)] = Vec2(q.x, q.y);
  }
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  boost::random::normal_distribution<double> gauss(0.0, 1.0);
  const Chance dropped(v.dropout);
  out.vision_fresh = true;

  auto see = [&](VisionId id, const Vec2& p, double range, int target, bool can_be_occluded) {
    // The bearing (an atan2) only for what the camera does see.
    const double distance = (p - Vec2(me.x, me.y)).norm();
    if (distance > range) return;
    if (dropped(rng)) return;
    if (can_be_occluded && v.occlusion && occluded(centres, self, target, me, p, scene.robot.radius)) return;
    const Polar rel = relative(me, p);
    const double sigma = v.distance_noise + v.distance_noise_per_m * rel.distance;
    const double d = std::max(0.0, rel.distance + sigma * gauss(rng));
    const double a = normalize_deg(rel.angle + v.angle_noise * gauss(rng));
    out.vision.push_back({id, d, a});
  };

  see(VisionId::Ball, frame.to_team(sim.ball_position()), v.range, -1, true);
  for (int r = 0; r < kRobots; ++r) {
    if (r == self) continue;
    see(team_of(r) == team_of(self) ? VisionId::TmPlayer : VisionId::OpPlayer, centres[static_cast<std::size_t>(r)], v.range,
        r, true);
  }
  // Landmarks are large and coloured: seen to 1.5x the range, and not hidden by robots.
  const FieldSpec& f = scene.field;
  const double L = f.length / 2, W = f.width / 2, gw = f.goal_width / 2, far = 1.5 * v.range;
  see(VisionId::TmGoalLeft, {-L, gw}, far, -1, false);
  see(VisionId::TmGoalRight, {-L, -gw}, far, -1, false);
  see(VisionId::OpGoalLeft, {L, gw}, far, -1, false);
  see(VisionId::OpGoalRight, {L, -gw}, far, -1, false);
  const double cx = std::clamp(me.x, -L, L), cy = std::clamp(me.y, -W, W);
  see(VisionId::TmOut, {-L, cy}, far, -1, false);
  see(VisionId::OpOut, {L, cy}, far, -1, false);
  see(VisionId::LeftOut, {cx, W}, far, -1, false);
  see(VisionId::RightOut, {cx, -W}, far, -1, false);
  see(VisionId::MidLine, {0.0, cy}, far, -1, false);
  see(VisionId::TmLeftCorner, {-L, W}, far, -1, false);
  see(VisionId::TmRightCorner, {-L, -W}, far, -1, false);
  see(VisionId::OpLeftCorner, {L, W}, far, -1, false);
  see(VisionId::OpRightCorner, {L, -W}, far, -1, false);
  see(VisionId::Center, {0.0, 0.0}, far, -1, false);
  if (unit(rng) < v.false_positive)
    out.vision.push_back({VisionId::Obstacle, 0.5 + unit(rng) * (v.range - 0.5), -180.0 + 360.0 * unit(rng)});
}

}  // namespace coulomb
