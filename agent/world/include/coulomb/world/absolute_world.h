#pragma once
// The world an absolute localizer gives the decision layer (fig. 3.3): landmarks placed from
// the field map through the estimated pose, moving objects tracked in field coordinates and
// expressed back in the agent frame through the same pose. The pose's error is in everything;
// that is the cost ARPL avoids. Without a pose this world knows nothing.
#include <array>

#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/observation.h"
#include "coulomb/world/arpl.h"
#include "coulomb/world/self_localizer.h"

namespace coulomb {

struct AbsoluteTrackModel {
  double ball_lifetime{1.5}, robot_lifetime{1.0};  // s an unseen object is kept (Predict's figures)
  double ahead_seconds{1.0 / 3.0};                  // "ahead": Predict's n steps
};

class AbsoluteWorld {
 public:
  AbsoluteWorld(const FieldMap& map, const AbsoluteTrackModel& model) : map_(map), model_(model) {}
  void restart() { tracks_ = {}; }
  // Rewrites every object of `world` from `pose` and this cycle's measurements in `obs`.
  void express(const PoseEstimate& pose, const Observation& obs, double dt, const ArplScale& scale, ArplWorld& world);

 private:
  // An alpha-beta filter in the team frame.
  struct Track {
    bool valid{false};
    Vec2 position{0.0, 0.0}, velocity{0.0, 0.0};
    double age{0.0};
  };
  FieldMap map_;
  AbsoluteTrackModel model_;
  std::array<Track, kSlotCount> tracks_{};
};

}  // namespace coulomb
