#pragma once
// The three absolute localizers behind make_self_localizer (private to the layer).
#include <random>
#include <vector>

#include "coulomb/core/bounded_vector.h"

#include "coulomb/world/self_localizer.h"

namespace coulomb {

// A point landmark or line seen this frame: where the map has it, where vision saw it.
struct LandmarkSighting {
  ObjectKind kind{ObjectKind::Unknown};
  Vec2 map{0.0, 0.0};              // point landmarks
  FieldMap::Line line{{0.0, 0.0}, 0.0};  // lines
  bool is_line{false};
  Vec2 seen{0.0, 0.0};             // agent frame
  double distance{0.0};
};
// Every slot a landmark can be seen in: goals, corners, the centre mark and the five lines.
constexpr std::size_t kMaxLandmarkSightings =
    slot_count(ObjectKind::OwnGoal) + slot_count(ObjectKind::OppGoal) + slot_count(ObjectKind::Corner) +
    slot_count(ObjectKind::CenterMark) + slot_count(ObjectKind::OwnGoalLine) + slot_count(ObjectKind::OppGoalLine) +
    slot_count(ObjectKind::LeftLine) + slot_count(ObjectKind::RightLine) + slot_count(ObjectKind::MidLine);
// Fixed capacity: the localizers run in the cycle, which allocates nothing (DESIGN §7).
using LandmarkSightings = BoundedVector<LandmarkSighting, kMaxLandmarkSightings>;
// Every landmark of a fresh observation, nearest first.
LandmarkSightings landmark_sightings(const Observation& obs, const FieldMap& map);

// The fig. 3.2 fix from the nearest point landmark and the next one far enough from it to give
// a heading (vision's error grows with distance); nullopt with fewer than two.
std::optional<FieldPose> nearest_two_point_fix(const LandmarkSightings& nearest_first);

// Between fixes odometry carries the pose; a robot that was moved (picked up) has none.
inline void carry_between_fixes(PoseEstimate& estimate, const Observation& obs, double dt) {
  if (obs.relocated) estimate = PoseEstimate{};
  if (!estimate.valid) return;
  estimate.pose = dead_reckon(estimate.pose, obs.odometry, dt);
  estimate.since_fix += dt;
}

// Fig. 3.2: the two nearest point landmarks fix the pose; odometry carries it between fixes.
class TwoFlagLocalizer : public SelfLocalizer {
 public:
  explicit TwoFlagLocalizer(const LocalizationConfig& config) : config_(config) {}
  std::unique_ptr<SelfLocalizer> clone() const override { return std::make_unique<TwoFlagLocalizer>(*this); }
  void restart() override { estimate_ = {}; }
  const PoseEstimate& update(const Observation& obs, double dt) override;

 private:
  LocalizationConfig config_;
  PoseEstimate estimate_;
};

// Least squares on the ranges to every point landmark seen (three at least), the heading from
// their bearings; odometry between fixes.
class TrilaterationLocalizer : public SelfLocalizer {
 public:
  explicit TrilaterationLocalizer(const LocalizationConfig& config) : config_(config) {}
  std::unique_ptr<SelfLocalizer> clone() const override { return std::make_unique<TrilaterationLocalizer>(*this); }
  void restart() override { estimate_ = {}; }
  const PoseEstimate& update(const Observation& obs, double dt) override;

 private:
  LocalizationConfig config_;
  PoseEstimate estimate_;
};

// Monte Carlo localization: particles moved by noisy odometry, weighted by every landmark and
// field-line point seen, resampled when their weights degenerate; a share of them reset from
// a two-landmark fix when even the best particle disagrees with vision (sensor resetting).
class ParticleFilterLocalizer : public SelfLocalizer {
 public:
  explicit ParticleFilterLocalizer(const LocalizationConfig& config);
  std::unique_ptr<SelfLocalizer> clone() const override { return std::make_unique<ParticleFilterLocalizer>(*this); }
  void restart() override;
  const PoseEstimate& update(const Observation& obs, double dt) override;

 private:
  struct Particle {
    double x, y, heading, weight;
  };
  void spread();
  void move(const Odometry& odometry, double dt);
  double log_likelihood(const Particle& p, const LandmarkSightings& seen) const;
  void resample();
  void estimate();

  LocalizationConfig config_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  // Scratch of the particles' size, kept so the cycle allocates nothing.
  std::vector<Particle> resampled_;
  std::vector<double> log_weights_;
  PoseEstimate estimate_;
  bool converged_{false};
};

}  // namespace coulomb
