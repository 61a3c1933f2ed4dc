#pragma once
// Helpers to build small worlds and theta values inline, so tests read like the specification.
#include "coulomb/params/theta.h"
#include "coulomb/protocol/names.h"
#include "coulomb/protocol/arpl_world.h"
#include "coulomb/world/arpl.h"

namespace coulomb::test {

inline ArplObject seen(double distance, double angle, const ArplScale& scale = ArplScale(0.26, 20.0)) {
  ArplObject o;
  o.distance = distance;
  o.angle = angle;
  o.fuzzy = scale.to_fuzzy(distance);
  o.ahead_distance = distance;
  o.ahead_angle = angle;
  o.ahead_fuzzy = o.fuzzy;
  o.visible = true;
  o.source = ObjectSource::Vision;
  return o;
}

inline void place(ArplWorld& w, ObjectKind kind, int index, double distance, double angle) {
  w.objects[slot_of(kind, index)] = seen(distance, angle);
}

inline Theta small_theta() {
  Theta t({"GotoBall", "Shoot"}, {"Attack", "Defend"});
  t.set_psi(PsiParam::KickRatio, 1.0);
  t.set_psi(PsiParam::ConeHalfAngle, 10.0);
  t.set_psi(PsiParam::ConeClearance, 1.5);
  t.set_psi(PsiParam::KickFull, 4.0);
  t.set_psi(PsiParam::SpeedSaturation, 1.5);
  t.set_psi(PsiParam::AimTolerance, 6.0);
  t.set_arpl(ArplParam::Tangent, 0.26);
  t.set_arpl(ArplParam::Farthest, 20.0);
  return t;
}

}  // namespace coulomb::test
