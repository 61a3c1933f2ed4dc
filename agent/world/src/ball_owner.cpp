#include "coulomb/world/ball_owner.h"

#include <cmath>
#include <limits>

#include "coulomb/core/angle.h"

namespace coulomb {

BallOwner decide_ball_owner(const ArplWorld& world, bool teammate_claims, const CoachWorldData* coach,
                            const BallOwnerModel& model) {
  if (world.status.ball_in_handler) return BallOwner::Me;
  const ArplObject& ball = world.object(ObjectKind::Ball);
  if (ball.visible && ball.distance <= model.mouth_distance && std::abs(ball.angle) <= model.mouth_half_angle)
    return BallOwner::Me;
  if (teammate_claims) return BallOwner::Teammate;
  // The coach fuses every player's world: trust it over one robot's geometry, except when it
  // says the ball is mine: whether I have it my own handler and camera said above, and the
  // coach's word is a round trip old.
  if (coach != nullptr && coach->ball_seen && coach->owner != BallOwner::Me) return coach->owner;
  if (!ball.visible) return BallOwner::Invisible;
  const Vec2 b = polar_to_vec(ball.distance, ball.angle);
  double nearest = std::numeric_limits<double>::infinity();
  BallOwner owner = BallOwner::Free;
  auto consider = [&](ObjectKind kind, BallOwner who) {
    for (int i = 0; i < slot_count(kind); ++i) {
      const ArplObject& r = world.object(kind, i);
      if (!r.visible) continue;
      const double d = (polar_to_vec(r.distance, r.angle) - b).norm();
      if (d <= model.other_distance && d < nearest) {
        nearest = d;
        owner = who;
      }
    }
  };
  consider(ObjectKind::Teammate, BallOwner::Teammate);
  consider(ObjectKind::Opponent, BallOwner::Opponent);
  return owner;
}

}  // namespace coulomb
