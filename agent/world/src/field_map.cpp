#include "coulomb/world/field_map.h"

namespace coulomb {

std::optional<Vec2> FieldMap::point(ObjectKind kind, int index) const {
  const double L = length / 2, W = width / 2;
  switch (kind) {
    case ObjectKind::OwnGoal: return Vec2(-L, 0.0);
    case ObjectKind::OppGoal: return Vec2(L, 0.0);
    case ObjectKind::CenterMark: return Vec2(0.0, 0.0);
    case ObjectKind::Corner: {
      // Own right, own left, opp right, opp left (the Transfer layer's slot order).
      static constexpr double kX[4] = {-1.0, -1.0, 1.0, 1.0}, kY[4] = {-1.0, 1.0, -1.0, 1.0};
      if (index < 0 || index > 3) return std::nullopt;
      return Vec2(kX[index] * L, kY[index] * W);
    }
    default: return std::nullopt;
  }
}

std::optional<FieldMap::Line> FieldMap::line(ObjectKind kind) const {
  const double L = length / 2, W = width / 2;
  switch (kind) {
    case ObjectKind::OwnGoalLine: return Line{Vec2(-1.0, 0.0), L};
    case ObjectKind::OppGoalLine: return Line{Vec2(1.0, 0.0), L};
    case ObjectKind::LeftLine: return Line{Vec2(0.0, 1.0), W};
    case ObjectKind::RightLine: return Line{Vec2(0.0, -1.0), W};
    case ObjectKind::MidLine: return Line{Vec2(1.0, 0.0), 0.0};
    default: return std::nullopt;
  }
}

}  // namespace coulomb
