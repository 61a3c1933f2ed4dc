#include "coulomb/world/fields.h"

#include <gtest/gtest.h>

#include "test_world.h"

namespace coulomb {
namespace {

constexpr int kMove = static_cast<int>(VectorType::Move);
constexpr int kKick = static_cast<int>(VectorType::Kick);

ChargeSet charges(double q0, double risk_move, double risk_kick) {
  ChargeSet c;
  c.agent = q0;
  c.risk = {risk_move, risk_kick};
  return c;
}

TEST(Fields, OppositeChargesPullTheAgentTowardTheObject) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  ChargeSet c = charges(1.0, 1.0, 1.0);
  c.object[kMove][static_cast<int>(ObjectKind::Ball)] = -8.0;
  FieldSet f;
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  // |F| = k q0 |q| / r^2 = 8 / 4 = 2, pointing at the ball (angle 0).
  EXPECT_NEAR(f[kMove].vector.x(), 2.0, 1e-12);
  EXPECT_NEAR(f[kMove].vector.y(), 0.0, 1e-12);
  EXPECT_EQ(f[kKick].magnitude(), 0.0);
}

TEST(Fields, LikeChargesPushTheAgentAway) {
  ArplWorld w;
  test::place(w, ObjectKind::Opponent, 2, 1.0, 90.0);  // to the left
  ChargeSet c = charges(2.0, 1.0, 1.0);
  c.object[kMove][static_cast<int>(ObjectKind::Opponent)] = 0.5;
  FieldSet f;
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  EXPECT_NEAR(f[kMove].vector.x(), 0.0, 1e-12);
  EXPECT_NEAR(f[kMove].vector.y(), -1.0, 1e-12);  // q0 q / r^2 = 1, pushed to the right
}

TEST(Fields, SumsEveryChargedObjectAndScalesByTheRiskCoefficient) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  test::place(w, ObjectKind::Opponent, 0, 1.0, 90.0);
  test::place(w, ObjectKind::Opponent, 1, 2.0, -90.0);
  test::place(w, ObjectKind::Teammate, 0, 3.0, 180.0);  // charge 0: no term
  ChargeSet c = charges(1.0, 0.5, 3.0);
  c.object[kMove][static_cast<int>(ObjectKind::Ball)] = -4.0;
  c.object[kMove][static_cast<int>(ObjectKind::Opponent)] = 1.0;
  c.object[kKick][static_cast<int>(ObjectKind::Ball)] = -4.0;
  FieldSet f;
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  // move: ball (1, 0); opponent left pushes (0, -1); opponent right pushes (0, 0.25); k = 0.5
  EXPECT_NEAR(f[kMove].vector.x(), 0.5 * 1.0, 1e-12);
  EXPECT_NEAR(f[kMove].vector.y(), 0.5 * (-1.0 + 0.25), 1e-12);
  EXPECT_EQ(f[kMove].terms.size(), 3u);
  EXPECT_NEAR(f[kKick].vector.x(), 3.0, 1e-12);
  EXPECT_EQ(f[kKick].terms.size(), 1u);
  EXPECT_DOUBLE_EQ(f[kMove].risk, 0.5);
}

TEST(Fields, TermsAddUpToTheField) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 2.5, 33.0);
  test::place(w, ObjectKind::OppGoal, 0, 7.0, -12.0);
  test::place(w, ObjectKind::LeftLine, 0, 3.0, 90.0);
  ChargeSet c = charges(1.3, 1.7, 1.0);
  c.object[kMove][static_cast<int>(ObjectKind::Ball)] = -5.0;
  c.object[kMove][static_cast<int>(ObjectKind::OppGoal)] = -2.0;
  c.object[kMove][static_cast<int>(ObjectKind::LeftLine)] = 0.4;
  FieldSet f;
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  Vec2 sum = Vec2::Zero();
  for (const FieldTerm& t : f[kMove].terms) sum += t.force;
  EXPECT_NEAR((sum - f[kMove].vector).norm(), 0.0, 1e-12);
  // Hand-computed: ball term = -1.7 * 1.3 * -5 / 6.25 * (cos 33°, sin 33°)
  const FieldTerm& ball = f[kMove].terms[0];
  EXPECT_NEAR(ball.force.x(), 1.7 * 1.3 * 5.0 / 6.25 * std::cos(deg_to_rad(33.0)), 1e-12);
  EXPECT_NEAR(ball.force.y(), 1.7 * 1.3 * 5.0 / 6.25 * std::sin(deg_to_rad(33.0)), 1e-12);
}

TEST(Fields, DistanceIsClampedAwayFromZero) {
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 0.0, 0.0);
  ChargeSet c = charges(1.0, 1.0, 1.0);
  c.object[kMove][static_cast<int>(ObjectKind::Ball)] = -1.0;
  FieldModel model;
  model.min_distance = 0.5;
  FieldSet f;
  compute_fields(w, c, model, ArplScale(0.26, 20.0), f);
  EXPECT_NEAR(f[kMove].magnitude(), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(f[kMove].terms[0].r, 0.5);
}

TEST(Fields, AFarVirtualPointPullsAsFromItsReachWhileABallStillFallsOffWithDistance) {
  ArplWorld w;
  test::place(w, ObjectKind::VirtualPoint, 0, 10.0, 0.0);
  test::place(w, ObjectKind::Ball, 0, 10.0, 90.0);
  ChargeSet c = charges(1.0, 1.0, 1.0);
  c.object[kMove][static_cast<int>(ObjectKind::VirtualPoint)] = -10.0;
  c.object[kMove][static_cast<int>(ObjectKind::Ball)] = -10.0;
  FieldModel model;
  model.virtual_point_reach = 2.5;
  FieldSet f;
  compute_fields(w, c, model, ArplScale(0.26, 20.0), f);
  EXPECT_NEAR(f[kMove].vector.x(), 10.0 / (2.5 * 2.5), 1e-12);  // the point: as from 2.5 m
  EXPECT_NEAR(f[kMove].vector.y(), 10.0 / 100.0, 1e-12);        // the ball: from 10 m
  test::place(w, ObjectKind::VirtualPoint, 0, 1.0, 0.0);        // nearer than the reach: 1/r²
  compute_fields(w, c, model, ArplScale(0.26, 20.0), f);
  EXPECT_NEAR(f[kMove].vector.x(), 10.0, 1e-12);
}

TEST(Fields, FuzzyModeUsesTheClassRepresentativeDistance) {
  const ArplScale scale(0.26, 20.0);
  ArplWorld w;
  test::place(w, ObjectKind::Ball, 0, 2.0, 0.0);
  ChargeSet c = charges(1.0, 1.0, 1.0);
  c.object[kMove][static_cast<int>(ObjectKind::Ball)] = -1.0;
  FieldModel model;
  model.distance = FieldDistance::Fuzzy;
  FieldSet f;
  compute_fields(w, c, model, scale, f);
  const double r = scale.to_real(FuzzyDistance::Near);
  EXPECT_NEAR(f[kMove].magnitude(), 1.0 / (r * r), 1e-12);
}

TEST(Fields, UnknownObjectsExertNoForce) {
  ArplWorld w;  // nothing known
  ChargeSet c = charges(1.0, 1.0, 1.0);
  for (auto& row : c.object) row.fill(-3.0);
  FieldSet f;
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  EXPECT_EQ(f[kMove].magnitude(), 0.0);
  EXPECT_TRUE(f[kMove].terms.empty());
}

}  // namespace
}  // namespace coulomb

namespace coulomb {
namespace {

TEST(Fields, ALineTheAgentHasCrossedPushesItBackOntoTheField) {
  ArplWorld w;
  ChargeSet c;
  c.agent = 1.0;
  c.risk = {1.0, 1.0};
  c.object[0][static_cast<int>(ObjectKind::LeftLine)] = 1.0;  // repulsive
  FieldSet f;
  test::place(w, ObjectKind::LeftLine, 0, 1.0, 90.0);  // the line 1 m to my left
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  EXPECT_LT(f[0].vector.y(), 0.0);  // inside: pushed away from it, to the right
  w.objects[slot_of(ObjectKind::LeftLine, 0)].beyond = true;  // outside: the field is to my left
  compute_fields(w, c, FieldModel{}, ArplScale(0.26, 20.0), f);
  EXPECT_GT(f[0].vector.y(), 0.0);
}

}  // namespace
}  // namespace coulomb
