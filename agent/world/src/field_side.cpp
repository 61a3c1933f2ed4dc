#include "coulomb/world/field_side.h"

namespace coulomb {

std::optional<FieldHalfPlane> field_side(const ArplWorld& world, ObjectKind kind) {
  const ArplObject& line = world.object(kind);
  if (!line.known() || line.distance < 1e-3) return std::nullopt;
  const ArplObject* reference = nullptr;
  const ArplObject& centre = world.object(ObjectKind::CenterMark);
  const ArplObject& own = world.object(ObjectKind::OwnGoal);
  const ArplObject& opp = world.object(ObjectKind::OppGoal);
  if (centre.known()) reference = &centre;
  else if (kind == ObjectKind::OwnGoalLine) reference = opp.known() ? &opp : nullptr;
  else if (kind == ObjectKind::OppGoalLine) reference = own.known() ? &own : nullptr;
  else reference = own.known() ? &own : (opp.known() ? &opp : nullptr);
  if (reference == nullptr) return std::nullopt;
  FieldHalfPlane h;
  h.normal = polar_to_vec(1.0, line.angle);  // through the line's nearest point
  h.offset = line.distance;
  if (polar_to_vec(reference->distance, reference->angle).dot(h.normal) > h.offset) {
    // The field lies beyond the line: the agent stands outside it.
    h.normal = -h.normal;
    h.offset = -h.offset;
    h.beyond = true;
  }
  return h;
}

FieldBounds field_bounds(const ArplWorld& world) {
  FieldBounds bounds;
  for (std::size_t i = 0; i < kFieldLines.size(); ++i) bounds[i] = field_side(world, kFieldLines[i]);
  return bounds;
}

}  // namespace coulomb
