#pragma once
// Which side of a field line is the field, from the agent's own ARPL world: the side the
// centre mark is on or, the centre unseen, the far goal (for a goal line) or either goal (for
// a touch line). A robot pushed or run outside must be drawn back in, not further out.
#include <array>
#include <optional>

#include "coulomb/core/angle.h"
#include "coulomb/protocol/arpl_world.h"

namespace coulomb {

// m either side of a goal's centre that a ball crossing its line goes in: the MSL mouth's
// half-width (1 m) less the ball's radius.
constexpr double kGoalMouthHalf = 0.85;

// A line as a half-plane in the agent frame: the field is {x : x·normal <= offset}.
struct FieldHalfPlane {
  Vec2 normal{1.0, 0.0};
  double offset{0.0};
  bool beyond{false};  // the agent itself stands outside it
  // How far inside the field point p lies from this line (negative: beyond it).
  double inside_by(const Vec2& p) const { return offset - normal.dot(p); }
};

// nullopt when the line or every reference is unknown.
std::optional<FieldHalfPlane> field_side(const ArplWorld& world, ObjectKind line);

// The four lines that bound the field, and their half-planes (in this order) for one world.
constexpr std::array<ObjectKind, 4> kFieldLines{ObjectKind::OwnGoalLine, ObjectKind::OppGoalLine,
                                                ObjectKind::LeftLine, ObjectKind::RightLine};
using FieldBounds = std::array<std::optional<FieldHalfPlane>, kFieldLines.size()>;
FieldBounds field_bounds(const ArplWorld& world);

}  // namespace coulomb
