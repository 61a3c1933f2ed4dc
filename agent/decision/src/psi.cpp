#include "coulomb/decision/psi.h"

#include <algorithm>
#include <cmath>

namespace coulomb {
namespace {

int cone_blocker(const ArplWorld& world, double direction_deg, double half_angle, double clearance) {
  for (ObjectKind kind : {ObjectKind::Opponent, ObjectKind::Obstacle}) {
    for (int i = 0; i < slot_count(kind); ++i) {
      const ArplObject& o = world.object(kind, i);
      if (!o.known() || o.distance > clearance) continue;
      if (std::abs(normalize_deg(o.angle - direction_deg)) <= half_angle) return slot_of(kind, i);
    }
  }
  return -1;
}

}  // namespace

PsiResult select_vector(AtomicDecision atomic, const FieldSet& fields, const ArplWorld& world, const Theta& theta) {
  PsiResult r;
  const Vec2& move = fields[static_cast<int>(VectorType::Move)].vector;
  const Vec2& kick = fields[static_cast<int>(VectorType::Kick)].vector;
  r.decision_vector = move;
  switch (atomic) {
    case AtomicDecision::Stop:
      r.decision_vector.setZero();
      r.reason = PsiReason::Stopped;
      return r;
    case AtomicDecision::Move:
    case AtomicDecision::MoveNHandleOn:
    case AtomicDecision::Rotate:
    case AtomicDecision::Count:
      r.reason = PsiReason::AtomicMovesOnly;
      return r;
    case AtomicDecision::MoveNKick:
    case AtomicDecision::Kick:
      break;
  }
  if (world.owner != BallOwner::Me) {
    r.reason = PsiReason::BallNotHeld;
    return r;
  }
  if (atomic == AtomicDecision::MoveNKick && kick.norm() < theta.psi(PsiParam::KickRatio) * move.norm()) {
    r.reason = PsiReason::MoveDominates;
    return r;
  }
  const double direction = vec_angle_deg(kick);
  r.blocking_slot = cone_blocker(world, direction, theta.psi(PsiParam::ConeHalfAngle), theta.psi(PsiParam::ConeClearance));
  if (r.blocking_slot >= 0 || kick.norm() == 0.0) {
    r.reason = PsiReason::ConeBlocked;
    return r;
  }
  r.chosen = VectorType::Kick;
  r.decision_vector = kick;
  r.kick_power = std::min(1.0, kick.norm() / theta.psi(PsiParam::KickFull));
  // The kicker points straight ahead (angle 0): fire only once the robot faces F_kick.
  r.kick = std::abs(direction) <= theta.psi(PsiParam::AimTolerance);
  r.reason = r.kick ? PsiReason::KickChosen : PsiReason::Aiming;
  return r;
}

}  // namespace coulomb
