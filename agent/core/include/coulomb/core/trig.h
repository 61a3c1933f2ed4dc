#pragma once
// Sine, cosine and atan2 in degrees for the agent's polar geometry. ARPL keeps every object
// as (distance, angle) and the layers turn them into vectors and back some 90 times a cycle;
// glibc's sincos and atan2 cost 22 and 25-31 ns here, about half of it in saving and
// restoring the rounding mode. These reduce the argument exactly and sum a fixed series:
// a few ns, within 1e-15 of glibc (tests/agent/core/trig_test.cpp). Eigen 3.4 vectorises
// only the float versions, and the robot build takes no further library.
#include <cmath>

namespace coulomb {

struct SinCos {
  double sin;
  double cos;
};

namespace trig_detail {
constexpr double kPi = 3.14159265358979323846;
// Beyond this the integer quadrant below no longer holds exactly; glibc takes over.
constexpr double kReducibleDeg = 1e15;
}  // namespace trig_detail

inline SinCos sin_cos_deg(double deg) {
  using trig_detail::kPi;
  if (!(std::abs(deg) < trig_detail::kReducibleDeg)) {  // also NaN and infinities
    const double a = deg * (kPi / 180.0);
    return {std::sin(a), std::cos(a)};
  }
  // deg = 90 q + r with |r| <= 45: 90 q is exact below 2^53 and the subtraction is exact
  // (Sterbenz), so multiples of 90 give exact 0 and ±1.
  const long long q = static_cast<long long>(deg * (1.0 / 90.0) + (deg >= 0.0 ? 0.5 : -0.5));
  const double r = (deg - 90.0 * static_cast<double>(q)) * (kPi / 180.0);
  const double z = r * r;
  // Taylor series on |r| <= pi/4 (the first omitted terms are below 5e-17), evaluated in
  // pairs (Estrin) rather than by Horner: without FMA a Horner step waits 8 cycles.
  const double z2 = z * z, z4 = z2 * z2;
  const double s_lo = (-1.0 / 6 + z * (1.0 / 120)) + z2 * (-1.0 / 5040 + z * (1.0 / 362880));
  const double s_hi = (-1.0 / 39916800 + z * (1.0 / 6227020800)) + z2 * (-1.0 / 1307674368000.0);
  const double s = r + r * z * (s_lo + z4 * s_hi);
  const double c_lo = (-1.0 / 2 + z * (1.0 / 24)) + z2 * (-1.0 / 720 + z * (1.0 / 40320));
  const double c_hi = (-1.0 / 3628800 + z * (1.0 / 479001600)) +
                      z2 * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0));
  const double c = 1.0 + z * (c_lo + z4 * c_hi);
  // Quadrant q: (sin, cos) is (s, c), (c, -s), (-s, -c) or (-c, s); chosen without a branch,
  // since the quadrants of the objects around a robot are as good as random.
  const bool odd = (q & 1) != 0;
  const double sin_sign = (q & 2) != 0 ? -1.0 : 1.0, cos_sign = ((q + 1) & 2) != 0 ? -1.0 : 1.0;
  return {(odd ? c : s) * sin_sign, (odd ? s : c) * cos_sign};
}

// atan2(y, x) in degrees, in (-180, 180] (a negative zero y counts as zero: 180, not -180).
inline double atan2_deg(double y, double x) {
  using trig_detail::kPi;
  const double ax = std::abs(x), ay = std::abs(y);
  // NaN, infinite, huge (the products below overflow), tiny (√3 times a subnormal loses its
  // digits) and the origin go to glibc.
  const double larger = ax > ay ? ax : ay;
  if (!(larger <= 1e300 && larger >= 1e-290)) {
    const double a = std::atan2(y, x) * (180.0 / kPi);
    return a == -180.0 ? 180.0 : a;
  }
  const bool steep = ay > ax;
  const double num = steep ? ax : ay, den = steep ? ay : ax;  // atan(num / den) in [0°, 45°]
  // Above tan 15°, atan t = 30° + atan u with u = (√3 t - 1) / (√3 + t), |u| <= tan 15°;
  // written over num and den so that one division serves.
  constexpr double kTan15 = 0.26794919243112270;
  constexpr double kSqrt3 = 1.7320508075688772;
  const bool shifted = num > kTan15 * den;
  const double u = shifted ? (kSqrt3 * num - den) / (kSqrt3 * den + num) : num / den;
  const double z = u * u;
  // Series to u^27 on |u| <= 0.268 (the first omitted term is below 5e-17 of u), in pairs
  // (Estrin): atan u = u (1 - z/3 + z²/5 - ...), z = u².
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double p0 = (1.0 - z * (1.0 / 3)) + z2 * (1.0 / 5 - z * (1.0 / 7));
  const double p1 = (1.0 / 9 - z * (1.0 / 11)) + z2 * (1.0 / 13 - z * (1.0 / 15));
  const double p2 = (1.0 / 17 - z * (1.0 / 19)) + z2 * (1.0 / 21 - z * (1.0 / 23));
  const double p3 = (1.0 / 25 - z * (1.0 / 27));
  double a = u * ((p0 + z4 * p1) + z8 * (p2 + z4 * p3));
  if (shifted) a += kPi / 6;
  if (steep) a = kPi / 2 - a;
  if (x < 0.0) a = kPi - a;
  a *= 180.0 / kPi;
  return y < 0.0 ? -a : a;
}

}  // namespace coulomb
