#pragma once
// The absolute localizers of fig. 3.3: each estimates the agent's pose in the team frame from
// the landmarks of one Transfer observation and the odometry since the last. A registry keyed
// by the Localization name builds them; ARPL has none (it never needs a pose).
#include <cstdint>
#include <memory>

#include "coulomb/protocol/localization.h"
#include "coulomb/protocol/observation.h"
#include "coulomb/world/field_map.h"

namespace coulomb {

// What the localizers assume of the camera (sigma = distance + distance_per_m * d) and the
// encoders; the simulated match gives them its scene's figures.
struct LocalizationNoise {
  double distance{0.02}, distance_per_m{0.03};
  double angle_deg{1.0};
  double odometry_slip{0.03};  // relative sigma of the measured speeds
};

struct LocalizationConfig {
  Localization method{Localization::Arpl};
  FieldMap map;
  LocalizationNoise noise;
  int particles{300};       // particle filter
  std::uint64_t seed{1};    // the particle filter's generator: one per robot
};

struct PoseEstimate {
  bool valid{false};      // false until the first fix (and after a kidnapping)
  FieldPose pose;
  double since_fix{0.0};  // s of dead reckoning since the landmarks last fixed the pose
};

class SelfLocalizer {
 public:
  virtual ~SelfLocalizer() = default;
  virtual std::unique_ptr<SelfLocalizer> clone() const = 0;
  // Forgets the pose: a restarted layer, a relocated robot.
  virtual void restart() = 0;
  // One cycle: the odometry over `dt` seconds, then the landmarks of `obs` (when fresh).
  virtual const PoseEstimate& update(const Observation& obs, double dt) = 0;
};

// nullptr for Localization::Arpl.
std::unique_ptr<SelfLocalizer> make_self_localizer(const LocalizationConfig& config);

// Owns a localizer and copies it by cloning, so whatever holds one copies as a value: a
// copied World Model layer (a branched match) has its own localizer, in the same state.
class LocalizerHandle {
 public:
  explicit LocalizerHandle(std::unique_ptr<SelfLocalizer> localizer = nullptr) : localizer_(std::move(localizer)) {}
  LocalizerHandle(const LocalizerHandle& other) : localizer_(other.localizer_ ? other.localizer_->clone() : nullptr) {}
  LocalizerHandle& operator=(const LocalizerHandle& other) {
    localizer_ = other.localizer_ ? other.localizer_->clone() : nullptr;
    return *this;
  }
  SelfLocalizer* operator->() const { return localizer_.get(); }
  explicit operator bool() const { return localizer_ != nullptr; }

 private:
  std::unique_ptr<SelfLocalizer> localizer_;
};

// The pose moved by the odometry's body-frame twist over dt (midpoint heading).
FieldPose dead_reckon(const FieldPose& pose, const Odometry& odometry, double dt);

// The fig. 3.2 fix from two point landmarks: map positions m1, m2 seen at r1, r2 (agent
// frame). nullopt when they are too close together to give a heading.
std::optional<FieldPose> pose_from_two_points(const Vec2& m1, const Vec2& r1, const Vec2& m2, const Vec2& r2);

}  // namespace coulomb
