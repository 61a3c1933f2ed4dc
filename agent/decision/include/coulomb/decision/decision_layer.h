#pragma once
// The Decision layer (thesis §2.3, §5.3): the high level walks the tree (Strategic -> Local
// -> Atomic) and picks the charges for the World Model's fields; the low level applies ψ and
// produces the motion command.
#include <memory>

#include "coulomb/decision/low_level.h"
#include "coulomb/decision/psi.h"
#include "coulomb/decision/tree.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/fault_report.h"
#include "coulomb/world/fields.h"

namespace coulomb {

class DecisionLayer {
 public:
  DecisionLayer(std::shared_ptr<const DecisionTree> tree, const Theta& theta, const LowLevelModel& model);

  const TreeDecision& high(const ArplWorld& world, FaultReports& faults);
  // q0 and q_i of the chosen local decision; k_j of the strategy times the coach's bravity.
  ChargeSet charges(const TreeDecision& decision, const BravityCoeffData& bravity) const;
  const MotionCommand& low(const TreeDecision& decision, const FieldSet& fields, const ArplWorld& world);

  const PsiResult& psi() const { return psi_; }
  const LowLevelModel& model() const { return model_; }
  const DecisionTree& tree() const { return *tree_; }
  void set_tree(std::shared_ptr<const DecisionTree> tree) { tree_ = std::move(tree); }
  // A learner's command, not layer state: it survives restarts.
  void set_local_override(const LocalOverride& o) { override_ = o; }
  // A branched match's layer: `other`'s tree, override and last outputs, reading `theta` (the
  // branched stack's own).
  DecisionLayer(const DecisionLayer& other, const Theta& theta) : DecisionLayer(other) { theta_ = &theta; }
  void restart();

 private:
  std::shared_ptr<const DecisionTree> tree_;
  const Theta* theta_;
  LowLevelModel model_;
  LocalOverride override_;
  TreeDecision decision_;
  PsiResult psi_;
  MotionCommand motion_;
};

}  // namespace coulomb
