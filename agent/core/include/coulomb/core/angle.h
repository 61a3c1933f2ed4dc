#pragma once
// Agent-frame geometry: x straight ahead, y to the left, angles in degrees,
// counter-clockwise positive, normalised to (-180, 180].
#include <Eigen/Core>
#include <cmath>

#include "coulomb/core/trig.h"

namespace coulomb {

using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

inline double normalize_deg(double deg) {
  // Most angles are already in range; fmod would return them unchanged, only slower.
  if (deg > -180.0 && deg <= 180.0) return deg;
  double a = std::fmod(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

inline Vec2 polar_to_vec(double distance, double angle_deg) {
  const SinCos a = sin_cos_deg(angle_deg);
  return {distance * a.cos, distance * a.sin};
}

inline double vec_angle_deg(const Vec2& v) { return atan2_deg(v.y(), v.x()); }

}  // namespace coulomb
