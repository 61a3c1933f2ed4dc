#include <cmath>

#include <Eigen/Dense>

#include "localizers.h"

namespace coulomb {

const PoseEstimate& TrilaterationLocalizer::update(const Observation& obs, double dt) {
  carry_between_fixes(estimate_, obs, dt);
  LandmarkSightings points;
  for (const LandmarkSighting& s : landmark_sightings(obs, config_.map))
    if (!s.is_line) points.push_back(s);
  if (points.size() < 3) return estimate_;
  const LocalizationNoise& n = config_.noise;
  auto weight = [&](const LandmarkSighting& s) {
    const double sigma = n.distance + n.distance_per_m * s.distance;
    return 1.0 / (sigma * sigma);
  };
  // Linear start: each range circle minus the nearest one's is a line through the agent.
  const LandmarkSighting& ref = points[0];
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (std::size_t i = 1; i < points.size(); ++i) {
    const LandmarkSighting& s = points[i];
    const Eigen::Vector2d a = 2.0 * (s.map - ref.map);
    const double b = ref.distance * ref.distance - s.distance * s.distance + s.map.squaredNorm() - ref.map.squaredNorm();
    const double w = weight(s);
    normal += w * a * a.transpose();
    rhs += w * a * b;
  }
  // Landmarks on one line (both goals and the centre mark) leave the position across it open.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spectrum(normal);
  if (spectrum.eigenvalues()(0) < 1e-6 * spectrum.eigenvalues()(1) || spectrum.eigenvalues()(1) <= 0.0) return estimate_;
  Vec2 p = normal.ldlt().solve(rhs);
  // Then Gauss-Newton on the ranges themselves: the least squares the method is named for.
  for (int iteration = 0; iteration < 4; ++iteration) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
    for (const LandmarkSighting& s : points) {
      const Vec2 d = p - s.map;
      const double range = d.norm();
      if (range < 1e-6) continue;
      const Eigen::Vector2d j = d / range;
      const double w = weight(s);
      jtj += w * j * j.transpose();
      jtr += w * j * (range - s.distance);
    }
    const Eigen::Vector2d step = jtj.ldlt().solve(jtr);
    if (!step.allFinite()) return estimate_;
    p -= step;
    if (step.norm() < 1e-4) break;
  }
  // The heading: the circular mean of what each bearing says.
  double sx = 0.0, sy = 0.0;
  for (const LandmarkSighting& s : points) {
    const double h = std::atan2(s.map.y() - p.y(), s.map.x() - p.x()) - std::atan2(s.seen.y(), s.seen.x());
    sx += std::cos(h);
    sy += std::sin(h);
  }
  if (!p.allFinite()) return estimate_;
  estimate_ = {true, {p, std::atan2(sy, sx)}, 0.0};
  return estimate_;
}

}  // namespace coulomb
