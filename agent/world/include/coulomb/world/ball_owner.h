#pragma once
// Who has the ball (program 5.10's BallOwner): Me, Teammate, Opponent, Invisible or Free.
#include "coulomb/protocol/arpl_world.h"

namespace coulomb {

struct BallOwnerModel {
  double mouth_distance{0.40};     // ball centre within this of the robot centre ...
  double mouth_half_angle{25.0};   // ... and within this angle of straight ahead: in my mouth
  double other_distance{0.45};     // a robot whose centre is this near the ball owns it
};

// Priority: my handler sensor, the ball in my mouth, a teammate's intranet claim, the coach's
// fresh fused world (but not its word that the ball is mine), then the nearest robot to a
// ball I see, else Free; Invisible when neither I nor the coach see it.
BallOwner decide_ball_owner(const ArplWorld& world, bool teammate_claims, const CoachWorldData* coach,
                            const BallOwnerModel& model);

}  // namespace coulomb
