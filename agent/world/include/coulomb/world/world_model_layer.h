#pragma once
// The World Model layer (thesis §2.4, §5.4): builds the ARPL world from Transfer's
// observation and Predict's tracks, remembers what the coach said, and generates the field
// vectors once the Decision layer has chosen the charges.
#include <memory>
#include <optional>

#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/observation.h"
#include "coulomb/protocol/prediction.h"
#include "coulomb/world/absolute_world.h"
#include "coulomb/world/arpl.h"
#include "coulomb/world/ball_owner.h"
#include "coulomb/world/fields.h"

namespace coulomb {

struct WorldModelConfig {
  BallOwnerModel owner;
  FieldModel field;
  double coach_world_lifetime{0.5};  // s a coach ball report stands in for our own vision
  double virtual_point_lifetime{1.0};  // s a coach virtual point holds without a refresh
  std::uint8_t player_number{1};
  // After Start a restart is still being taken until the ball moves this fast, or this long:
  // until then the world keeps whose restart it is (MSL Law 13: in play once kicked and moving).
  double in_play_ball_speed{2.0};  // m/s, for in_play_cycles in a row (a kick, not vision noise)
  int in_play_cycles{3};
  double restart_seconds{7.0};
  // ARPL, or an absolute localizer whose pose places every object (fig. 3.3).
  LocalizationConfig localization;
  AbsoluteTrackModel absolute;
};

// What the world model remembers from the intranet; also what a checkpoint restores.
struct CoachMemory {
  std::uint8_t strategy{0};
  BravityCoeffData bravity{};
  VirtualPointData virtual_point{};
  std::optional<CoachWorldData> world;
  Stamp world_stamp{};
  Stamp virtual_point_stamp{};
};

class WorldModelLayer {
 public:
  // `strategy_count`: how many strategies the team has; a coach naming another is ignored.
  WorldModelLayer(const WorldModelConfig& config, ArplScale scale, Role role, std::uint8_t default_strategy,
                  int strategy_count);

  const ArplWorld& update(const Observation& observation, const Prediction& prediction);
  // Sets (or clears) the tree-chosen virtual point before fields are generated.
  void set_virtual_point(ArplWorld& world, const std::optional<Polar>& point) const;
  void fields(const ArplWorld& world, const ChargeSet& charges, FieldSet& out) const;

  const ArplScale& scale() const { return scale_; }
  void set_scale(const ArplScale& scale) { scale_ = scale; }
  const CoachMemory& coach() const { return coach_; }
  void restore(const CoachMemory& memory) { coach_ = memory; }
  void restart();
  // The absolute localizer's pose this cycle; nullptr under ARPL, which has none.
  const PoseEstimate* pose() const { return localizer_ ? &pose_ : nullptr; }
  Localization localization() const { return config_.localization.method; }

 private:
  void fill(ArplObject& o, Polar now, Polar ahead, bool visible, ObjectSource source) const;

  WorldModelConfig config_;
  ArplScale scale_;
  Role role_;
  std::uint8_t default_strategy_;
  int strategy_count_;
  CoachMemory coach_;
  ArplWorld world_;
  // Odometry since the ball entered the handler, in the frame the robot had then.
  bool carrying_{false};
  Vec2 carry_{0.0, 0.0};
  double carry_heading_{0.0};
  Stamp last_stamp_{};
  bool restart_running_{false};  // Start seen for a restart not yet in play
  bool restart_in_play_{false};
  int fast_ball_cycles_{0};
  Stamp restart_since_{};
  LocalizerHandle localizer_;  // a copy (a branched match) clones it
  AbsoluteWorld absolute_;
  PoseEstimate pose_;
};

}  // namespace coulomb
