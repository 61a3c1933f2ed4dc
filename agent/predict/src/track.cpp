#include "coulomb/predict/track.h"

#include <Eigen/LU>
#include <cmath>

namespace coulomb {
namespace {
double sigma(const TrackModel& m, double distance) {
  return m.measurement_noise + m.measurement_noise_per_m * distance;
}
}  // namespace

Vec2 ego_transform(const Vec2& p, double dt, const Odometry& odo) {
  if (!odo.valid || dt <= 0.0) return p;
  const double turn = -odo.omega * dt;
  const double c = std::cos(turn), s = std::sin(turn);
  const Vec2 q = p - Vec2(odo.vx * dt, odo.vy * dt);
  return {c * q.x() - s * q.y(), s * q.x() + c * q.y()};
}

void Track::start(const Vec2& z, const TrackModel& m, double distance) {
  active_ = true;
  x_ << z.x(), z.y(), 0.0, 0.0;
  const double s = sigma(m, distance);
  P_.setZero();
  P_(0, 0) = P_(1, 1) = s * s;
  P_(2, 2) = P_(3, 3) = m.initial_speed_sigma * m.initial_speed_sigma;
}

void Track::predict(double dt, const Odometry& odo, const TrackModel& m) {
  if (!active_ || dt <= 0.0) return;
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  const double q = m.process_noise;
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = Q(1, 1) = q * dt * dt * dt / 3.0;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = q * dt * dt / 2.0;
  Q(2, 2) = Q(3, 3) = q * dt;
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
  if (!odo.valid) return;
  // Into the new agent frame: positions shift and rotate, velocities only rotate.
  const double turn = -odo.omega * dt;
  const double c = std::cos(turn), s = std::sin(turn);
  Eigen::Matrix4d R = Eigen::Matrix4d::Zero();
  R(0, 0) = R(2, 2) = c;
  R(0, 1) = R(2, 3) = -s;
  R(1, 0) = R(3, 2) = s;
  R(1, 1) = R(3, 3) = c;
  x_(0) -= odo.vx * dt;
  x_(1) -= odo.vy * dt;
  x_ = R * x_;
  P_ = R * P_ * R.transpose();
}

void Track::update(const Vec2& z, const TrackModel& m, double distance, double noise_scale) {
  const double s = sigma(m, distance) * noise_scale;
  const Eigen::Vector2d y = z - x_.head<2>();
  Eigen::Matrix2d S = P_.topLeftCorner<2, 2>();
  S(0, 0) += s * s;
  S(1, 1) += s * s;
  const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * S.inverse();
  x_ += K * y;
  P_ = (Eigen::Matrix4d::Identity() - K * Eigen::Matrix<double, 2, 4>::Identity()) * P_;
  P_ = 0.5 * (P_ + P_.transpose());  // keep it symmetric against rounding
}

}  // namespace coulomb
