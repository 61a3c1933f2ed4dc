#include "coulomb/learning/field_autograd.h"

#include <gtest/gtest.h>

#include "coulomb/params/team_file.h"
#include "coulomb/world/fields.h"

namespace coulomb {
namespace {

// Two cycles of one robot: the same objects as the agent's own compute_fields sees them.
struct Cycle {
  ArplWorld world;
  int local, strategy;
  Vec2 target;
};

std::vector<Cycle> cycles(const Theta& t) {
  ArplScale scale(0.26, 18.0);
  auto put = [&](ArplWorld& w, ObjectKind k, int i, double d, double a) {
    ArplObject& o = w.objects[slot_of(k, i)];
    o.distance = d, o.angle = a, o.fuzzy = scale.to_fuzzy(d), o.source = ObjectSource::Vision, o.visible = true;
  };
  Cycle a{{}, t.local_index("GotoBall"), t.strategy_index("Attack"), {1.2, -0.4}};
  put(a.world, ObjectKind::Ball, 0, 2.5, 30.0);
  put(a.world, ObjectKind::Teammate, 0, 1.5, -100.0);
  put(a.world, ObjectKind::Opponent, 1, 0.9, 170.0);
  put(a.world, ObjectKind::LeftLine, 0, 3.0, 90.0);
  Cycle b{{}, t.local_index("Dribble"), t.strategy_index("CounterAttack"), {-0.3, 0.8}};
  put(b.world, ObjectKind::OppGoal, 0, 6.0, -20.0);
  put(b.world, ObjectKind::Opponent, 0, 0.1, 10.0);  // closer than min_distance: clamped
  put(b.world, ObjectKind::Teammate, 2, 4.0, 45.0);
  return {a, b};
}

ChargeSet charges_of(const Theta& t, const Cycle& c, double bravity) {
  ChargeSet s;
  s.agent = t.agent_charge();
  for (int k = 0; k < kObjectKindCount; ++k)
    s.object[static_cast<int>(VectorType::Move)][k] = t.charge(c.local, VectorType::Move, static_cast<ObjectKind>(k));
  s.risk[static_cast<int>(VectorType::Move)] = t.risk(c.strategy, VectorType::Move) * bravity;
  return s;
}

// The loss from the agent's own field code, in plain double arithmetic.
double reference_loss(const Theta& t, const std::vector<Cycle>& cs, double bravity, double saturation = 0.0) {
  const ArplScale scale(t.arpl(ArplParam::Tangent), t.arpl(ArplParam::Farthest));
  double loss = 0.0;
  for (const Cycle& c : cs) {
    FieldSet fields;
    compute_fields(c.world, charges_of(t, c, bravity), FieldModel{}, scale, fields);
    const Vec2 f = fields[static_cast<int>(VectorType::Move)].vector;
    loss += saturation > 0.0 ? 0.5 * (commanded_motion(f, saturation) - commanded_motion(c.target, saturation)).squaredNorm()
                             : 0.5 * (f - c.target).squaredNorm();
  }
  return loss / static_cast<double>(cs.size());
}

std::vector<FieldExample> examples(const Theta& t, const std::vector<Cycle>& cs, double bravity, double saturation = 0.0) {
  const ArplScale scale(t.arpl(ArplParam::Tangent), t.arpl(ArplParam::Farthest));
  std::vector<FieldExample> out;
  for (const Cycle& c : cs) {
    FieldSet fields;
    compute_fields(c.world, charges_of(t, c, bravity), FieldModel{}, scale, fields);
    FieldExample x;
    x.local = c.local, x.strategy = c.strategy, x.bravity = bravity, x.target = c.target, x.saturation = saturation;
    for (const FieldTerm& term : fields[static_cast<int>(VectorType::Move)].terms)
      x.terms.push_back({kind_of_slot(term.slot), term.r, term.angle});
    out.push_back(x);
  }
  return out;
}

TEST(FieldAutograd, TheLossIsTheAgentsOwnFieldAgainstTheTarget) {
  const Theta t = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml").theta;
  const auto cs = cycles(t);
  EXPECT_NEAR(field_loss(t, examples(t, cs, 0.8)).loss, reference_loss(t, cs, 0.8), 1e-12);
  EXPECT_NEAR(field_loss(t, examples(t, cs, 0.8, 1.5)).loss, reference_loss(t, cs, 0.8, 1.5), 1e-12);
}

TEST(FieldAutograd, GradientWithRespectToChargesRiskAndAgentChargeEqualsFiniteDifferences) {
  for (const double saturation : {0.0, 1.5}) {  // on the fields, and on the motion they command
  const Theta t = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml").theta;
  const auto cs = cycles(t);
  const double bravity = 0.8;
  const FieldLoss autograd = field_loss(t, examples(t, cs, bravity, saturation));
  int checked = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const ParamFamily f = t.info(i).family;
    if (f != ParamFamily::Charge && f != ParamFamily::Risk && f != ParamFamily::AgentCharge) continue;
    const double h = 1e-6 * std::max(1.0, std::abs(t.value(i)));
    Theta plus = t, minus = t;
    if (!t.info(i).bounds.contains(t.value(i) + h) || !t.info(i).bounds.contains(t.value(i) - h)) continue;
    plus.set(i, t.value(i) + h);
    minus.set(i, t.value(i) - h);
    const double numeric = (reference_loss(plus, cs, bravity, saturation) - reference_loss(minus, cs, bravity, saturation)) / (2.0 * h);
    EXPECT_NEAR(autograd.gradient[i], numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << t.info(i).name << " saturation " << saturation;
    checked += numeric != 0.0 ? 1 : 0;
  }
  // The charges of both locals' present objects, both strategies' move risk and q0 all matter.
  EXPECT_GE(checked, 9);
  EXPECT_NE(autograd.gradient[t.charge_index(t.local_index("GotoBall"), VectorType::Move, ObjectKind::Ball)], 0.0);
  }
}

}  // namespace
}  // namespace coulomb
