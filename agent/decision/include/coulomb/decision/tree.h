#pragma once
// The XML decision tree (thesis §5.6), traversed root to leaf every cycle:
//   <strategic>            chooses the Strategic decision (or takes the coach's)
//   <strategy name="X">    for strategy X, chooses the Local decision
//   <local name="Y">       for local decision Y, chooses the Atomic decision
// Inside each block, children are tried in order: an <if test="..."> whose test holds is
// entered; the first leaf reached decides. Format in configs/README.md.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/core/bounded_vector.h"
#include "coulomb/decision/condition.h"
#include "coulomb/params/theta.h"
#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/motion_command.h"

namespace coulomb {

constexpr int kTreeFormatVersion = 1;
constexpr int kMaxTreeNesting = 64;  // levels of <if> inside <if>

enum class TreeNodeType : std::uint8_t { If, Strategy, CoachStrategy, Local, Atomic };

// A virtual point set by a <local> leaf: `offset` metres from `anchor` toward `toward`
// (e.g. the keeper's spot 1 m in front of its own goal on the line to the ball).
// `lateral` metres to the left of the anchor-to-toward direction spread players over a line
// (formations, support and cover positions).
// Tree points keep clear of the lines unless a leaf says otherwise: a robot there would
// leave the field as it brakes onto the point.
constexpr double kDefaultLineMargin = 0.7;  // m

struct VirtualPointSpec {
  bool active{false};
  ObjectRef anchor;
  ObjectRef toward;
  double offset{0.0};
  double lateral{0.0};
  double ball_clearance{0.0};  // m: the point stays at least this far from the ball (0: anywhere)
  double line_margin{kDefaultLineMargin};  // m: the point stays this far inside every line (a keeper on its line: less)
  // m (0: off): the anchor is a goal and the point guards it: `offset` m in front of its line,
  // between `toward` and the goal, or on `toward`'s path when that path enters the mouth,
  // never more than `guard` m to either side of the goal's centre.
  double guard{0.0};
  // The θ entries (tree.<name>, flat index; -1: none) that give offset and lateral in place of
  // the literals, which keep their sign: mirrored leaves share one width. offset and lateral
  // above hold the values of the θ the tree was loaded with.
  int offset_entry{-1};
  int lateral_entry{-1};
  double offset_sign{1.0};
  double lateral_sign{1.0};
};
// The spec with offset and lateral taken from `theta` where its leaf names a θ entry.
VirtualPointSpec with_theta(const VirtualPointSpec& spec, const Theta& theta);

struct TreeNode {
  TreeNodeType type{TreeNodeType::If};
  int condition{-1};  // index into conditions, for If
  std::vector<int> children;
  int target{-1};     // strategy, local or atomic index of a leaf
  VirtualPointSpec virtual_point;
  int line{0};
};

using TreePath = BoundedVector<std::int16_t, 48>;

struct TreeDecision {
  int strategy{0};
  int local{0};
  int tree_local{-1};  // what the strategy block itself picked; -1 when a learner's local was forced without asking it
  AtomicDecision atomic{AtomicDecision::Stop};
  std::optional<Polar> virtual_point;
  bool coach_strategy_invalid{false};  // the coach named a strategy this team does not have
  TreePath path;                       // every node entered, root to leaves
};

// A learner's Local decision in place of the tree's (the soccer MDP acts through it): used
// when the decided strategy's bit is set in `strategies` and the robot is not the goalie.
// The chosen local's own block still picks the Atomic decision.
struct LocalOverride {
  std::uint32_t strategies{0};
  int local{-1};  // -1: the tree decides
  // >= 0: only in cycles where the tree itself picks this local, so a decision is replaced for
  // as long as the tree keeps it (coulomb audit); -1: in every cycle of those strategies.
  int while_tree_picks{-1};
  // The forced local places the virtual point its own leaf in the strategy block would: the
  // first leaf of that local whose enclosing tests hold (none: no point). Off, it places none.
  bool with_virtual_point{false};
  bool applies(int strategy, Role role) const {
    return local >= 0 && role != Role::Goalie && ((strategies >> strategy) & 1u) != 0;
  }
};

class DecisionTree {
 public:
  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  // Decides with the tree parameters of `theta` (the robot's live θ: a learner may change it
  // between cycles); the overload without θ uses those of the θ the tree was loaded with.
  void decide(const ArplWorld& world, const Theta& theta, TreeDecision& out, const LocalOverride& override_local = {}) const;
  void decide(const ArplWorld& world, TreeDecision& out, const LocalOverride& override_local = {}) const;

  const std::vector<TreeNode>& nodes() const { return nodes_; }
  const std::vector<Condition>& conditions() const { return conditions_; }
  const std::vector<int>& strategic_block() const { return strategic_; }
  const std::vector<std::vector<int>>& strategy_blocks() const { return strategy_blocks_; }
  const std::vector<std::vector<int>>& local_blocks() const { return local_blocks_; }  // empty if unused
  const std::vector<std::string>& strategy_names() const { return strategy_names_; }
  const std::vector<std::string>& local_names() const { return local_names_; }
  std::string label(int node) const;  // "if ball <= Near", "local GotoBall", ...

  std::size_t strategic_decision_count() const;
  std::size_t local_decision_count() const;
  std::size_t atomic_decision_count() const;

 private:
  void decide(const ArplWorld& world, const Theta* theta, TreeDecision& out, const LocalOverride& override_local) const;
  int run_block(const std::vector<int>& block, const ArplWorld& world, TreePath& path) const;
  // The first leaf deciding `local` in `block` whose enclosing tests hold; -1 if none does.
  int leaf_for(const std::vector<int>& block, int local, const ArplWorld& world) const;
  const TreeNode& decide_block(const std::vector<int>& block, const ArplWorld& world, TreePath& path) const;
  friend class TreeBuilder;

  std::string name_, source_;
  std::vector<TreeNode> nodes_;
  std::vector<Condition> conditions_;
  std::vector<int> strategic_;
  std::vector<std::vector<int>> strategy_blocks_;  // by θ strategy index
  std::vector<std::vector<int>> local_blocks_;     // by θ local index
  std::vector<std::string> strategy_names_, local_names_;
};

// Loads and validates against θ's strategies and locals (every name must exist, every
// strategy needs a block, every block must end in a leaf). Throws ConfigError (file:line).
std::shared_ptr<const DecisionTree> load_tree(const std::string& path, const Theta& theta);
std::shared_ptr<const DecisionTree> parse_tree(const std::string& text, const std::string& name, const Theta& theta);

// Graphviz DOT: one cluster per block, conditions as diamonds, leaves as boxes.
std::string tree_to_dot(const DecisionTree& tree);

// The virtual point a <local> leaf asks for, in the agent frame; nullopt when the anchor is
// unknown this cycle.
std::optional<Polar> place_virtual_point(const VirtualPointSpec& spec, const ArplWorld& world);

}  // namespace coulomb
