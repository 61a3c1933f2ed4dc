#include "localizers.h"

namespace coulomb {

const PoseEstimate& TwoFlagLocalizer::update(const Observation& obs, double dt) {
  carry_between_fixes(estimate_, obs, dt);
  if (const std::optional<FieldPose> fix = nearest_two_point_fix(landmark_sightings(obs, config_.map)))
    estimate_ = {true, *fix, 0.0};
  return estimate_;
}

}  // namespace coulomb
