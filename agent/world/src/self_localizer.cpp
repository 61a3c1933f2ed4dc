#include "coulomb/world/self_localizer.h"

#include <cmath>

#include "localizers.h"

namespace coulomb {

std::unique_ptr<SelfLocalizer> make_self_localizer(const LocalizationConfig& config) {
  switch (config.method) {
    case Localization::Arpl: return nullptr;
    case Localization::TwoFlag: return std::make_unique<TwoFlagLocalizer>(config);
    case Localization::Trilateration: return std::make_unique<TrilaterationLocalizer>(config);
    case Localization::ParticleFilter: return std::make_unique<ParticleFilterLocalizer>(config);
    case Localization::Count: break;
  }
  return nullptr;
}

FieldPose dead_reckon(const FieldPose& pose, const Odometry& odometry, double dt) {
  if (!odometry.valid || dt <= 0.0) return pose;
  FieldPose next = pose;
  const double mid = pose.heading + 0.5 * odometry.omega * dt;
  const double c = std::cos(mid), s = std::sin(mid);
  next.position += dt * Vec2(c * odometry.vx - s * odometry.vy, s * odometry.vx + c * odometry.vy);
  next.heading = std::remainder(pose.heading + odometry.omega * dt, 2.0 * kPi);
  return next;
}

std::optional<FieldPose> pose_from_two_points(const Vec2& m1, const Vec2& r1, const Vec2& m2, const Vec2& r2) {
  const Vec2 dm = m2 - m1, dr = r2 - r1;
  if (dm.norm() < 0.5 || dr.norm() < 0.5) return std::nullopt;
  FieldPose p;
  p.heading = std::remainder(std::atan2(dm.y(), dm.x()) - std::atan2(dr.y(), dr.x()), 2.0 * kPi);
  // Each landmark places the agent; their mean halves the noise of either.
  const FieldPose at_origin{Vec2(0.0, 0.0), p.heading};
  p.position = 0.5 * ((m1 - to_field(at_origin, r1)) + (m2 - to_field(at_origin, r2)));
  return p;
}

}  // namespace coulomb
