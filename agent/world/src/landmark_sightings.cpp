#include <algorithm>

#include "localizers.h"

namespace coulomb {

LandmarkSightings landmark_sightings(const Observation& obs, const FieldMap& map) {
  LandmarkSightings out;
  if (!obs.vision_fresh) return out;
  for (int slot = 0; slot < kSlotCount; ++slot) {
    const ObservedObject& o = obs.objects[static_cast<std::size_t>(slot)];
    if (!o.seen) continue;
    const ObjectKind kind = kind_of_slot(slot);
    LandmarkSighting s;
    s.kind = kind;
    s.seen = o.point;
    s.distance = o.point.norm();
    if (const std::optional<Vec2> m = map.point(kind, index_in_kind(slot))) {
      s.map = *m;
    } else if (const std::optional<FieldMap::Line> l = map.line(kind)) {
      s.line = *l;
      s.is_line = true;
    } else {
      continue;
    }
    out.push_back(s);
  }
  std::sort(out.begin(), out.end(), [](const LandmarkSighting& a, const LandmarkSighting& b) { return a.distance < b.distance; });
  return out;
}

std::optional<FieldPose> nearest_two_point_fix(const LandmarkSightings& nearest_first) {
  const LandmarkSighting* first = nullptr;
  for (const LandmarkSighting& s : nearest_first) {
    if (s.is_line) continue;
    if (first == nullptr) first = &s;
    else if (const std::optional<FieldPose> fix = pose_from_two_points(first->map, first->seen, s.map, s.seen)) return fix;
  }
  return std::nullopt;
}

}  // namespace coulomb
