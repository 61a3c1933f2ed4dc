#pragma once
// The electric-field vectors of eq. 2.2: F_j = k_j * sum_i (q0 q_i / r_i^2, theta_i).
// Coulomb's sign convention: like charges repel, so q0*q_i > 0 pushes the agent away from
// object i and q0*q_i < 0 pulls it toward the object. As a vector in the agent frame:
//   F_j = -k_j * sum_i (q0 q_i / r_i^2) * (cos theta_i, sin theta_i)
#include <array>

#include "coulomb/core/angle.h"
#include "coulomb/core/bounded_vector.h"
#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/world/arpl.h"

namespace coulomb {

// The charges in force this cycle, chosen by the Local decision and strategy from θ.
struct ChargeSet {
  double agent{1.0};                                                   // q0
  std::array<std::array<double, kObjectKindCount>, kVectorTypeCount> object{};  // q_i by kind
  std::array<double, kVectorTypeCount> risk{};                         // k_j
};

enum class FieldDistance : std::uint8_t {
  Metric,  // r_i is the measured distance
  Fuzzy,   // r_i is C2Real of the object's fuzzy class (the thesis's "parametric distance")
};

struct FieldModel {
  double min_distance{0.2};  // r_i is clamped to this so an object at the agent cannot blow up
  // A virtual point is a place to be, not a body: it pulls from afar as from this distance
  // (a 1/r² pull from 10 m would walk there at a few cm/s, steered by whatever is near).
  double virtual_point_reach{2.5};
  FieldDistance distance{FieldDistance::Metric};
};

struct FieldTerm {
  std::int16_t slot{0};
  double charge{0.0};  // q_i
  double r{0.0};       // the clamped parametric distance used
  double angle{0.0};   // theta_i
  Vec2 force{0.0, 0.0};  // this object's contribution, k_j included
};

struct Field {
  Vec2 vector{0.0, 0.0};
  double risk{1.0};
  BoundedVector<FieldTerm, kSlotCount> terms;  // objects with a non-zero charge
  double magnitude() const { return vector.norm(); }
  double angle() const { return vec_angle_deg(vector); }
};

using FieldSet = std::array<Field, kVectorTypeCount>;

void compute_fields(const ArplWorld& world, const ChargeSet& charges, const FieldModel& model,
                    const ArplScale& scale, FieldSet& out);

}  // namespace coulomb
