#include "localizers.h"

namespace coulomb {

const PoseEstimate& TwoFlagLocalizer::update(const Observation& obs, double dt) {
  carry_between_fixes(estimate_, obs, dt);
  // The two nearest flags: vision's error grows with distance.
  const LandmarkSighting* first = nullptr;
  for (const LandmarkSighting& s : landmark_sightings(obs, config_.map)) {
    if (s.is_line) continue;
    if (first == nullptr) {
      first = &s;
      continue;
    }
    if (const std::optional<FieldPose> fix = pose_from_two_points(first->map, first->seen, s.map, s.seen)) {
      estimate_ = {true, *fix, 0.0};
      break;
    }
  }
  return estimate_;
}

}  // namespace coulomb
