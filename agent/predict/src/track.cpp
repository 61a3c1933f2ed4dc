#include "coulomb/predict/track.h"

#include <Eigen/LU>
#include <cmath>

namespace coulomb {
namespace {
double sigma(const TrackModel& m, double distance) {
  return m.measurement_noise + m.measurement_noise_per_m * distance;
}
}  // namespace

EgoMotion EgoMotion::over(double dt, const Odometry& odo) {
  EgoMotion e;
  if (!odo.valid || dt <= 0.0) return e;
  e.moved = true;
  e.shift = Vec2(odo.vx * dt, odo.vy * dt);
  const double turn = -odo.omega * dt;
  e.cos_turn = std::cos(turn);
  e.sin_turn = std::sin(turn);
  return e;
}

void Track::start(const Vec2& z, const TrackModel& m, double distance) {
  active_ = true;
  x_ << z.x(), z.y(), 0.0, 0.0;
  const double s = sigma(m, distance);
  P_.setZero();
  P_(0, 0) = P_(1, 1) = s * s;
  P_(2, 2) = P_(3, 3) = m.initial_speed_sigma * m.initial_speed_sigma;
}

void Track::predict(double dt, const EgoMotion& ego, const TrackModel& m) {
  if (!active_ || dt <= 0.0) return;
  // F = [[I, dt I], [0, I]] and Q (white acceleration) in 2x2 blocks: P = [[A, B], [B^T, C]].
  // This runs for every track of every agent each cycle, hence the blocks instead of 4x4 products.
  x_.head<2>() += dt * x_.tail<2>();
  const Eigen::Matrix2d A = P_.topLeftCorner<2, 2>(), B = P_.topRightCorner<2, 2>(), C = P_.bottomRightCorner<2, 2>();
  const double q = m.process_noise;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d B1 = B + dt * C + (q * dt * dt / 2.0) * I;
  P_.topLeftCorner<2, 2>() = A + dt * (B + B.transpose()) + dt * dt * C + (q * dt * dt * dt / 3.0) * I;
  P_.topRightCorner<2, 2>() = B1;
  P_.bottomLeftCorner<2, 2>() = B1.transpose();
  P_.bottomRightCorner<2, 2>() = C + (q * dt) * I;
  if (!ego.moved) return;
  // Into the new agent frame: positions shift and rotate, velocities only rotate.
  Eigen::Matrix2d R;
  R << ego.cos_turn, -ego.sin_turn, ego.sin_turn, ego.cos_turn;
  x_(0) -= ego.shift.x();
  x_(1) -= ego.shift.y();
  x_.head<2>() = R * x_.head<2>().eval();
  x_.tail<2>() = R * x_.tail<2>().eval();
  P_.topLeftCorner<2, 2>() = R * P_.topLeftCorner<2, 2>() * R.transpose();
  P_.topRightCorner<2, 2>() = R * P_.topRightCorner<2, 2>() * R.transpose();
  P_.bottomLeftCorner<2, 2>() = P_.topRightCorner<2, 2>().transpose();
  P_.bottomRightCorner<2, 2>() = R * P_.bottomRightCorner<2, 2>() * R.transpose();
}

void Track::update(const Vec2& z, const TrackModel& m, double distance, double noise_scale) {
  const double s = sigma(m, distance) * noise_scale;
  const Eigen::Vector2d y = z - x_.head<2>();
  Eigen::Matrix2d S = P_.topLeftCorner<2, 2>();
  S(0, 0) += s * s;
  S(1, 1) += s * s;
  const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S.inverse();
  x_ += K * y;
  // (I - K H) P with H = [I 0]: H P is P's top two rows, so the 4x4 product is not needed.
  P_ -= K * P_.topRows<2>();
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against rounding
}

}  // namespace coulomb
