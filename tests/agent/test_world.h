#pragma once
// Helpers to build small worlds and theta values inline, so tests read like the specification.
#include "coulomb/params/theta.h"
#include "coulomb/protocol/names.h"
#include "coulomb/protocol/arpl_world.h"
#include "coulomb/world/arpl.h"

#include <cmath>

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

// Field coordinates (metres, x toward the opponent goal at +9, own goal at -9, touch lines at
// ±6) seen from an agent standing at `me` with heading `yaw_deg`.
struct FieldPose {
  double x{0.0}, y{0.0}, yaw_deg{0.0};
};

inline void place_at(ArplWorld& w, ObjectKind kind, int index, FieldPose me, double x, double y) {
  const double dx = x - me.x, dy = y - me.y;
  place(w, kind, index, std::hypot(dx, dy), normalize_deg(rad_to_deg(std::atan2(dy, dx)) - me.yaw_deg));
}

// The goals, their lines, the touch lines and the centre mark of an 18 m x 12 m field.
inline ArplWorld on_field(FieldPose me) {
  ArplWorld w;
  place_at(w, ObjectKind::OwnGoal, 0, me, -9.0, 0.0);
  place_at(w, ObjectKind::OppGoal, 0, me, 9.0, 0.0);
  place_at(w, ObjectKind::OwnGoalLine, 0, me, -9.0, me.y);
  place_at(w, ObjectKind::OppGoalLine, 0, me, 9.0, me.y);
  place_at(w, ObjectKind::LeftLine, 0, me, me.x, 6.0);
  place_at(w, ObjectKind::RightLine, 0, me, me.x, -6.0);
  place_at(w, ObjectKind::CenterMark, 0, me, 0.0, 0.0);
  return w;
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
