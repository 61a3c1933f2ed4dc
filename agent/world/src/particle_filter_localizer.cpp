#include <algorithm>
#include <cmath>

#include "localizers.h"

namespace coulomb {
namespace {

constexpr double kMaxTermSquared = 16.0;       // one sighting counts no more than 4 sigma: a ghost does not kill the truth
constexpr double kSigmaInflation = 1.5;        // the model's noise, widened for what it leaves out (slip, latency)
constexpr double kResetDisagreement = 9.0;     // mean squared sigma error of the best particle: vision says otherwise
constexpr double kResetShare = 0.1;            // particles put back at the two-landmark fix
constexpr double kConvergedSpread = 0.5;       // m: the cloud is one pose
constexpr double kLostSpread = 2.0;            // m: it is not any more
constexpr double kConvergedHeading = 0.98;     // mean resultant length of the headings (about 11 degrees of spread)
constexpr double kLostHeading = 0.9;

}  // namespace

ParticleFilterLocalizer::ParticleFilterLocalizer(const LocalizationConfig& config) : config_(config), rng_(config.seed) {
  restart();
}

void ParticleFilterLocalizer::restart() {
  estimate_ = {};
  converged_ = false;
  spread();
}

void ParticleFilterLocalizer::spread() {
  const double L = config_.map.length / 2, W = config_.map.width / 2;
  std::uniform_real_distribution<double> x(-L, L), y(-W, W), h(-kPi, kPi);
  const int n = std::max(config_.particles, 10);
  particles_.assign(static_cast<std::size_t>(n), Particle{});
  resampled_.reserve(particles_.size());
  log_weights_.resize(particles_.size());
  for (Particle& p : particles_) p = {x(rng_), y(rng_), h(rng_), 1.0 / n};
}

void ParticleFilterLocalizer::move(const Odometry& odometry, double dt) {
  if (dt <= 0.0) return;
  std::normal_distribution<double> unit(0.0, 1.0);
  const double slip = config_.noise.odometry_slip;
  for (Particle& p : particles_) {
    Odometry o = odometry;
    if (!o.valid) o = {true, 0.0, 0.0, 0.0};  // no encoders: stand still, spread wider
    o.vx = o.vx * (1.0 + slip * unit(rng_)) + 0.05 * unit(rng_);
    o.vy = o.vy * (1.0 + slip * unit(rng_)) + 0.05 * unit(rng_);
    o.omega = o.omega * (1.0 + slip * unit(rng_)) + 0.05 * unit(rng_);
    const FieldPose next = dead_reckon({Vec2(p.x, p.y), p.heading}, o, dt);
    p.x = next.position.x();
    p.y = next.position.y();
    p.heading = next.heading;
  }
}

double ParticleFilterLocalizer::log_likelihood(const Particle& p, const LandmarkSightings& seen) const {
  const LocalizationNoise& n = config_.noise;
  const FieldPose pose{Vec2(p.x, p.y), p.heading};
  const double sigma_angle = kSigmaInflation * deg_to_rad(std::max(n.angle_deg, 0.5));
  double sum = 0.0;
  for (const LandmarkSighting& s : seen) {
    const Vec2 expected = to_agent(pose, s.is_line ? FieldMap::foot(s.line, pose.position) : s.map);
    const double sigma_distance = kSigmaInflation * (n.distance + n.distance_per_m * s.distance);
    const double ed = (expected.norm() - s.distance) / sigma_distance;
    const double ea = std::remainder(std::atan2(expected.y(), expected.x()) - std::atan2(s.seen.y(), s.seen.x()), 2.0 * kPi) / sigma_angle;
    sum += std::min(ed * ed, kMaxTermSquared) + std::min(ea * ea, kMaxTermSquared);
  }
  return -0.5 * sum;
}

void ParticleFilterLocalizer::resample() {
  // Systematic resampling, then a little roughening so copies of one particle part again.
  const std::size_t n = particles_.size();
  std::vector<Particle>& next = resampled_;
  next.clear();
  const double step = 1.0 / static_cast<double>(n);
  double u = std::uniform_real_distribution<double>(0.0, step)(rng_), cumulative = particles_[0].weight;
  std::size_t i = 0;
  std::normal_distribution<double> unit(0.0, 1.0);
  for (std::size_t k = 0; k < n; ++k, u += step) {
    while (u > cumulative && i + 1 < n) cumulative += particles_[++i].weight;
    Particle p = particles_[i];
    p.x += 0.02 * unit(rng_);
    p.y += 0.02 * unit(rng_);
    p.heading = std::remainder(p.heading + 0.01 * unit(rng_), 2.0 * kPi);
    p.weight = step;
    next.push_back(p);
  }
  particles_.swap(next);
}

void ParticleFilterLocalizer::estimate() {
  double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  for (const Particle& p : particles_) {
    x += p.weight * p.x;
    y += p.weight * p.y;
    c += p.weight * std::cos(p.heading);
    s += p.weight * std::sin(p.heading);
  }
  double spread = 0.0;
  for (const Particle& p : particles_) spread += p.weight * ((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y));
  spread = std::sqrt(spread);
  const double heading_concentration = std::hypot(c, s);
  if (spread < kConvergedSpread && heading_concentration > kConvergedHeading) converged_ = true;
  if (spread > kLostSpread || heading_concentration < kLostHeading) converged_ = false;
  estimate_.valid = converged_;
  estimate_.pose = {Vec2(x, y), std::atan2(s, c)};
}

const PoseEstimate& ParticleFilterLocalizer::update(const Observation& obs, double dt) {
  if (obs.relocated) restart();
  move(obs.odometry, dt);
  estimate_.since_fix += dt;
  const LandmarkSightings seen = landmark_sightings(obs, config_.map);
  if (seen.empty()) {
    estimate();
    return estimate_;
  }
  double best = -1e300;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    log_weights_[i] = log_likelihood(particles_[i], seen);
    best = std::max(best, log_weights_[i]);
  }
  double total = 0.0;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].weight *= std::exp(log_weights_[i] - best);
    total += particles_[i].weight;
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    for (Particle& p : particles_) p.weight = 1.0 / static_cast<double>(particles_.size());
  } else {
    for (Particle& p : particles_) p.weight /= total;
  }
  estimate();
  estimate_.since_fix = 0.0;
  double squared = 0.0;
  for (const Particle& p : particles_) squared += p.weight * p.weight;
  if (1.0 / squared < 0.5 * static_cast<double>(particles_.size())) resample();
  // Sensor resetting: when even the best particle is far from what vision says, seed some
  // particles at the pose the two nearest point landmarks give.
  const double disagreement = -2.0 * best / static_cast<double>(2 * seen.size());
  if (disagreement > kResetDisagreement || !converged_) {
    if (const std::optional<FieldPose> fix = nearest_two_point_fix(seen)) {
      std::normal_distribution<double> unit(0.0, 1.0);
      const auto count = static_cast<std::size_t>(kResetShare * static_cast<double>(particles_.size()));
      std::uniform_int_distribution<std::size_t> pick(0, particles_.size() - 1);
      const double w = 1.0 / static_cast<double>(particles_.size());
      for (std::size_t k = 0; k < count; ++k) {
        Particle& p = particles_[pick(rng_)];
        p = {fix->position.x() + 0.1 * unit(rng_), fix->position.y() + 0.1 * unit(rng_),
             std::remainder(fix->heading + 0.05 * unit(rng_), 2.0 * kPi), w};
      }
      double sum = 0.0;
      for (const Particle& p : particles_) sum += p.weight;
      for (Particle& p : particles_) p.weight /= sum;
    }
  }
  return estimate_;
}

}  // namespace coulomb
