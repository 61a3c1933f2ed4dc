#include "coulomb/world/fields.h"

#include <algorithm>

namespace coulomb {

void compute_fields(const ArplWorld& world, const ChargeSet& charges, const FieldModel& model,
                    const ArplScale& scale, FieldSet& out) {
  for (int j = 0; j < kVectorTypeCount; ++j) {
    Field& field = out[j];
    field.vector.setZero();
    field.terms.clear();
    field.risk = charges.risk[j];
    const auto& q = charges.object[j];
    for (int slot = 0; slot < kSlotCount; ++slot) {
      const ArplObject& o = world.objects[slot];
      if (!o.known()) continue;
      const double qi = q[static_cast<int>(kind_of_slot(slot))];
      if (qi == 0.0) continue;
      const double measured = model.distance == FieldDistance::Fuzzy ? scale.to_real(o.fuzzy) : o.distance;
      double r = std::max(measured, model.min_distance);
      if (kind_of_slot(slot) == ObjectKind::VirtualPoint) r = std::min(r, model.virtual_point_reach);
      const double magnitude = charges.agent * qi / (r * r);
      // A line the agent has crossed acts from the field's side: its push brings the agent back.
      const double angle = o.beyond ? normalize_deg(o.angle + 180.0) : o.angle;
      const Vec2 force = -field.risk * magnitude * polar_to_vec(1.0, angle);
      field.vector += force;
      field.terms.push_back({static_cast<std::int16_t>(slot), qi, r, angle, force});
    }
  }
}

}  // namespace coulomb
