#include "coulomb/decision/decision_layer.h"

namespace coulomb {

DecisionLayer::DecisionLayer(std::shared_ptr<const DecisionTree> tree, const Theta& theta, const LowLevelModel& model)
    : tree_(std::move(tree)), theta_(&theta), model_(model) {}

void DecisionLayer::restart() {
  decision_ = TreeDecision{};
  psi_ = PsiResult{};
  motion_ = MotionCommand{};
}

const TreeDecision& DecisionLayer::high(const ArplWorld& world, FaultReports& faults) {
  tree_->decide(world, *theta_, decision_, override_);
  if (decision_.coach_strategy_invalid)
    faults.push_back({world.stamp, LayerId::Decision, Channel::Intranet, FaultKind::OutOfRange, -1,
                      static_cast<double>(world.coach_strategy)});
  return decision_;
}

ChargeSet DecisionLayer::charges(const TreeDecision& d, const BravityCoeffData& bravity) const {
  ChargeSet c;
  c.agent = theta_->agent_charge();
  for (int v = 0; v < kVectorTypeCount; ++v)
    for (int k = 0; k < kObjectKindCount; ++k)
      c.object[v][k] = theta_->charge(d.local, static_cast<VectorType>(v), static_cast<ObjectKind>(k));
  c.risk[static_cast<int>(VectorType::Move)] = theta_->risk(d.strategy, VectorType::Move) * bravity.move;
  c.risk[static_cast<int>(VectorType::Kick)] = theta_->risk(d.strategy, VectorType::Kick) * bravity.kick;
  return c;
}

const MotionCommand& DecisionLayer::low(const TreeDecision& d, const FieldSet& fields, const ArplWorld& world) {
  psi_ = select_vector(d.atomic, fields, world, *theta_, model_.lob());
  motion_ = make_motion(d.atomic, psi_, world, *theta_, model_,
                        place_to_arrive_at(fields[static_cast<int>(VectorType::Move)], world));
  return motion_;
}

}  // namespace coulomb
