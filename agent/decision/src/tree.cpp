#include "coulomb/decision/tree.h"

#include "coulomb/world/field_side.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <sstream>

#include "coulomb/core/xml_file.h"
#include "coulomb/protocol/names.h"

namespace coulomb {

using tinyxml2::XMLElement;

class TreeBuilder {
 public:
  TreeBuilder(const XmlFile& file, const Theta& theta) : f_(file), theta_(theta) {}

  std::shared_ptr<const DecisionTree> build() {
    auto tree = std::make_shared<DecisionTree>();
    t_ = tree.get();
    const XMLElement& root = f_.root("coulomb-tree", kTreeFormatVersion);
    f_.only_attrs(root, {"format", "name"});
    t_->name_ = f_.attr(root, "name");
    t_->source_ = f_.name();
    t_->strategy_names_ = theta_.strategies();
    t_->local_names_ = theta_.locals();
    t_->strategy_blocks_.resize(theta_.strategies().size());
    t_->local_blocks_.resize(theta_.locals().size());
    std::vector<bool> strategy_defined(theta_.strategies().size()), local_defined(theta_.locals().size());
    const XMLElement* strategic = nullptr;

    for (const XMLElement* e = root.FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "strategic") {
        if (strategic != nullptr) f_.fail(*e, "<strategic> given twice");
        strategic = e;
        f_.only_attrs(*e, {});
        t_->strategic_ = block(*e, Section::Strategic);
      } else if (tag == "strategy" || tag == "local") {
        f_.only_attrs(*e, {"name"});
        const std::string name = f_.attr(*e, "name");
        const bool is_strategy = tag == "strategy";
        const int index = is_strategy ? theta_.strategy_index(name) : theta_.local_index(name);
        if (index < 0)
          f_.fail(*e, "unknown " + tag + " '" + name + "': the team file defines " +
                          join(is_strategy ? theta_.strategies() : theta_.locals()));
        auto& defined = is_strategy ? strategy_defined : local_defined;
        if (defined[static_cast<std::size_t>(index)]) f_.fail(*e, tag + " '" + name + "' defined twice");
        defined[static_cast<std::size_t>(index)] = true;
        auto& blocks = is_strategy ? t_->strategy_blocks_ : t_->local_blocks_;
        blocks[static_cast<std::size_t>(index)] = block(*e, is_strategy ? Section::Strategy : Section::Local);
      } else {
        f_.fail(*e, "unknown element <" + tag + "> in decision tree (strategic, strategy, local)");
      }
    }
    if (strategic == nullptr) f_.fail(root, "decision tree has no <strategic> block");
    for (std::size_t s = 0; s < strategy_defined.size(); ++s)
      if (!strategy_defined[s])
        f_.fail(root, "decision tree has no <strategy name=\"" + theta_.strategies()[s] +
                          "\"> block (the coach may choose any strategy of the team file)");
    for (const auto& [local, line] : used_locals_)
      if (!local_defined[static_cast<std::size_t>(local)])
        throw ConfigError(f_.name(), line, "local decision '" + theta_.locals()[static_cast<std::size_t>(local)] +
                                               "' is chosen here but has no <local name=\"...\"> block");
    // A declared parameter no leaf names is a typo on one side or the other.
    for (std::size_t p = 0; p < used_params_.size(); ++p)
      if (!used_params_[p])
        f_.fail(root, "the team declares tree parameter '" + theta_.info(theta_.tree_param_base() + p).name.substr(5) +
                          "', which no leaf of this tree names (offset_param, lateral_param)");
    return tree;
  }

 private:
  enum class Section { Strategic, Strategy, Local };

  static std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  ObjectRef object_attr(const XMLElement& e, const char* name) {
    const std::string text = f_.attr(e, name);
    ObjectRef ref;
    // "ball.ahead": the object where Predict expects it n cycles on; "ball.path": where its
    // path (now toward ahead) meets the point's circle round the anchor (a keeper meets the shot).
    auto ends_with = [&](const char* suffix) {
      const std::size_t n = std::strlen(suffix);
      return text.size() > n && text.compare(text.size() - n, n, suffix) == 0;
    };
    const bool ahead = ends_with(".ahead"), path = ends_with(".path");
    const std::string base = ahead ? text.substr(0, text.size() - 6) : path ? text.substr(0, text.size() - 5) : text;
    if (!parse_object_ref(base, ref)) f_.fail(e, std::string("'") + name + "' names no object: '" + text + "'");
    if (path && std::strcmp(name, "toward") != 0) f_.fail(e, "only 'toward' can follow an object's path (.path)");
    ref.ahead = ahead;
    ref.path = path;
    return ref;
  }

  // A leaf's offset_param or lateral_param: the team's θ entry tree.<name> gives the value,
  // with the literal's sign; a team that declares no such parameter keeps the literal.
  int tree_param(const XMLElement& e, const char* attr, const char* what, double& value, double& sign, double lo, double hi) {
    const std::optional<std::string> name = f_.optional_attr(e, attr);
    if (!name) return -1;
    if (!valid_tree_param_name(*name)) f_.fail(e, std::string(attr) + " '" + *name + "' is no tree parameter name (lower-case letters, digits, '_', '.')");
    const int i = theta_.tree_param_index(*name);
    // A team that declares none keeps every literal (teams written before the tree named any);
    // one that declares some must declare every name: a misspelt leaf would keep its literal.
    if (i < 0 && theta_.tree_param_count() > 0)
      f_.fail(e, std::string(attr) + " names tree parameter '" + *name + "', which the team file does not declare (<tree-param>)");
    if (i < 0) return -1;
    used_params_.at(static_cast<std::size_t>(i) - theta_.tree_param_base()) = true;
    sign = value < 0.0 ? -1.0 : 1.0;
    const Bounds b = theta_.info(static_cast<std::size_t>(i)).bounds;
    if (std::min(sign * b.lower, sign * b.upper) < lo || std::max(sign * b.lower, sign * b.upper) > hi) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "tree parameter '%s' (bounds %g .. %g) would put the point's %s outside %g .. %g m",
                    name->c_str(), b.lower, b.upper, what, lo, hi);
      f_.fail(e, msg);
    }
    value = sign * theta_.value(static_cast<std::size_t>(i));
    return i;
  }

  int add(TreeNode node) {
    t_->nodes_.push_back(std::move(node));
    return static_cast<int>(t_->nodes_.size()) - 1;
  }

  int leaf(const XMLElement& e, Section section) {
    const std::string tag = e.Name();
    TreeNode n;
    n.line = e.GetLineNum();
    if (section == Section::Strategic) {
      if (tag != "strategy") f_.fail(e, "<strategic> decides with <strategy name=\"...\"/> or <strategy from=\"coach\"/>, not <" + tag + ">");
      f_.only_attrs(e, {"name", "from"});
      if (const auto from = f_.optional_attr(e, "from")) {
        if (*from != "coach") f_.fail(e, "strategy from=\"" + *from + "\": only from=\"coach\" is known");
        if (e.Attribute("name") != nullptr) f_.fail(e, "<strategy> takes either name or from, not both");
        n.type = TreeNodeType::CoachStrategy;
      } else {
        const std::string name = f_.attr(e, "name");
        n.target = theta_.strategy_index(name);
        if (n.target < 0) f_.fail(e, "unknown strategy '" + name + "': the team file defines " + join(theta_.strategies()));
        n.type = TreeNodeType::Strategy;
      }
    } else if (section == Section::Strategy) {
      if (tag != "local") f_.fail(e, "a <strategy> block decides with <local name=\"...\"/>, not <" + tag + ">");
      f_.only_attrs(e, {"name", "anchor", "toward", "offset", "lateral", "ball_clearance", "line_margin", "guard",
                        "offset_param", "lateral_param"});
      const std::string name = f_.attr(e, "name");
      n.target = theta_.local_index(name);
      if (n.target < 0) f_.fail(e, "unknown local decision '" + name + "': the team file defines " + join(theta_.locals()));
      n.type = TreeNodeType::Local;
      used_locals_.emplace_back(n.target, n.line);
      if (e.Attribute("anchor") != nullptr || e.Attribute("toward") != nullptr || e.Attribute("offset") != nullptr ||
          e.Attribute("lateral") != nullptr || e.Attribute("ball_clearance") != nullptr ||
          e.Attribute("line_margin") != nullptr || e.Attribute("guard") != nullptr ||
          e.Attribute("offset_param") != nullptr || e.Attribute("lateral_param") != nullptr) {
        n.virtual_point.active = true;
        n.virtual_point.anchor = object_attr(e, "anchor");
        n.virtual_point.toward = object_attr(e, "toward");
        n.virtual_point.offset = f_.number(e, "offset");
        n.virtual_point.lateral = f_.optional_number(e, "lateral").value_or(0.0);
        if (std::abs(n.virtual_point.offset) > 40.0 || std::abs(n.virtual_point.lateral) > 40.0)
          f_.fail(e, "a virtual point's offset and lateral must be within 40 m");
        n.virtual_point.ball_clearance = f_.optional_number(e, "ball_clearance").value_or(0.0);
        if (n.virtual_point.ball_clearance < 0.0 || n.virtual_point.ball_clearance > 10.0)
          f_.fail(e, "a virtual point's ball_clearance must be within 0 .. 10 m");
        n.virtual_point.line_margin = f_.optional_number(e, "line_margin").value_or(kDefaultLineMargin);
        if (n.virtual_point.line_margin < 0.0 || n.virtual_point.line_margin > 2.0)
          f_.fail(e, "a virtual point's line_margin must be within 0 .. 2 m");
        if (e.Attribute("guard") != nullptr) {
          n.virtual_point.guard = f_.number(e, "guard");
          if (n.virtual_point.guard < 0.1 || n.virtual_point.guard > 3.0)
            f_.fail(e, "a virtual point's guard must be within 0.1 .. 3 m");
          const ObjectKind goal = n.virtual_point.anchor.kind;
          if ((goal != ObjectKind::OwnGoal && goal != ObjectKind::OppGoal) || n.virtual_point.anchor.ahead)
            f_.fail(e, "a guarding point (guard=...) is anchored at own_goal or opp_goal");
          if (n.virtual_point.offset < 0.0 || n.virtual_point.offset > 3.0)
            f_.fail(e, "a guarding point's offset (its depth in front of the goal line) must be within 0 .. 3 m");
          if (e.Attribute("lateral") != nullptr || e.Attribute("lateral_param") != nullptr || n.virtual_point.toward.path)
            f_.fail(e, "a guarding point places itself: it takes neither lateral nor a .path");
        }
        VirtualPointSpec& vp = n.virtual_point;
        const bool guarding = vp.guard > 0.0;
        vp.offset_entry = tree_param(e, "offset_param", "offset", vp.offset, vp.offset_sign, guarding ? 0.0 : -40.0, guarding ? 3.0 : 40.0);
        vp.lateral_entry = tree_param(e, "lateral_param", "lateral", vp.lateral, vp.lateral_sign, -40.0, 40.0);
      }
    } else {
      if (tag != "atomic") f_.fail(e, "a <local> block decides with <atomic name=\"...\"/>, not <" + tag + ">");
      f_.only_attrs(e, {"name"});
      const std::string name = f_.attr(e, "name");
      const auto atomic = from_string<AtomicDecision>(name);
      if (!atomic) {
        std::vector<std::string> known;
        for (int a = 0; a < kAtomicDecisionCount; ++a) known.push_back(to_string(static_cast<AtomicDecision>(a)));
        f_.fail(e, "unknown atomic decision '" + name + "' (known: " + join(known) + ")");
      }
      n.type = TreeNodeType::Atomic;
      n.target = static_cast<int>(*atomic);
    }
    return add(std::move(n));
  }

  // A block of children; a top-level block must always decide, so it must end in a leaf.
  std::vector<int> block(const XMLElement& parent, Section section, bool top_level = true, int depth = 0) {
    // Walking and deciding recurse through nested <if>s: bounded, like a test's own nesting.
    if (depth > kMaxTreeNesting)
      f_.fail(parent, "<if> nested deeper than " + std::to_string(kMaxTreeNesting) + " levels");
    std::vector<int> children;
    const XMLElement* terminal = nullptr;
    for (const XMLElement* c = parent.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      if (terminal != nullptr)
        f_.fail(*c, "unreachable: the leaf on line " + std::to_string(terminal->GetLineNum()) + " always decides first");
      if (std::strcmp(c->Name(), "if") == 0) {
        f_.only_attrs(*c, {"test"});
        const std::string test = f_.attr(*c, "test");
        TreeNode n;
        n.type = TreeNodeType::If;
        n.line = c->GetLineNum();
        try {
          t_->conditions_.push_back(Condition::compile(test));
        } catch (const ConditionError& err) {
          // The test is quoted only as far as a line can hold: a hostile one may be huge.
          const std::string shown = test.size() > 60 ? test.substr(0, 60) + "..." : test;
          f_.fail(*c, "test \"" + shown + "\": " + err.what());
        }
        n.condition = static_cast<int>(t_->conditions_.size()) - 1;
        const int id = add(std::move(n));
        std::vector<int> inner = block(*c, section, false, depth + 1);
        if (inner.empty()) f_.fail(*c, "<if> has nothing inside it");
        t_->nodes_[static_cast<std::size_t>(id)].children = std::move(inner);
        children.push_back(id);
      } else {
        children.push_back(leaf(*c, section));
        terminal = c;
      }
    }
    if (top_level && terminal == nullptr)
      f_.fail(parent, std::string("<") + parent.Name() + "> block must end in a decision that applies when no test holds");
    return children;
  }

  const XmlFile& f_;
  const Theta& theta_;
  DecisionTree* t_{nullptr};
  std::vector<bool> used_params_ = std::vector<bool>(theta_.tree_param_count(), false);
  std::vector<std::pair<int, int>> used_locals_;  // (local, line)
};

std::shared_ptr<const DecisionTree> load_tree(const std::string& path, const Theta& theta) {
  const XmlFile f = XmlFile::load(path);
  return TreeBuilder(f, theta).build();
}

std::shared_ptr<const DecisionTree> parse_tree(const std::string& text, const std::string& name, const Theta& theta) {
  const XmlFile f = XmlFile::parse(text, name);
  return TreeBuilder(f, theta).build();
}

int DecisionTree::run_block(const std::vector<int>& block, const ArplWorld& world, TreePath& path) const {
  for (const int id : block) {
    const TreeNode& n = nodes_[static_cast<std::size_t>(id)];
    if (n.type != TreeNodeType::If) {
      path.push_back(static_cast<std::int16_t>(id));
      return id;
    }
    if (!conditions_[static_cast<std::size_t>(n.condition)].evaluate(world)) continue;
    const std::size_t depth = path.size();
    path.push_back(static_cast<std::int16_t>(id));
    const int leaf = run_block(n.children, world, path);
    if (leaf >= 0) return leaf;
    path.truncate(depth);  // the branch fell through: it was not taken
  }
  return -1;
}

int DecisionTree::leaf_for(const std::vector<int>& block, int local, const ArplWorld& world) const {
  for (const int id : block) {
    const TreeNode& n = nodes_[static_cast<std::size_t>(id)];
    if (n.type != TreeNodeType::If) {
      if (n.target == local) return id;
      continue;
    }
    if (!conditions_[static_cast<std::size_t>(n.condition)].evaluate(world)) continue;
    const int leaf = leaf_for(n.children, local, world);  // nesting is bounded by the loader
    if (leaf >= 0) return leaf;
  }
  return -1;
}

const TreeNode& DecisionTree::decide_block(const std::vector<int>& block, const ArplWorld& world, TreePath& path) const {
  const int leaf = run_block(block, world, path);
  // The loader guarantees every top-level block ends in a leaf that needs no test.
  if (leaf < 0) throw std::logic_error("decision tree block fell through: loader validation missed it");
  return nodes_[static_cast<std::size_t>(leaf)];
}

VirtualPointSpec with_theta(const VirtualPointSpec& spec, const Theta& theta) {
  VirtualPointSpec s = spec;
  if (s.offset_entry >= 0) s.offset = s.offset_sign * theta.value(static_cast<std::size_t>(s.offset_entry));
  if (s.lateral_entry >= 0) s.lateral = s.lateral_sign * theta.value(static_cast<std::size_t>(s.lateral_entry));
  return s;
}

void DecisionTree::decide(const ArplWorld& world, const Theta& theta, TreeDecision& out, const LocalOverride& override_local) const {
  decide(world, &theta, out, override_local);
}

void DecisionTree::decide(const ArplWorld& world, TreeDecision& out, const LocalOverride& override_local) const {
  decide(world, nullptr, out, override_local);
}

void DecisionTree::decide(const ArplWorld& world, const Theta* theta, TreeDecision& out, const LocalOverride& override_local) const {
  auto place = [&](const VirtualPointSpec& spec) {
    return place_virtual_point(theta != nullptr ? with_theta(spec, *theta) : spec, world);
  };
  out.path.clear();
  out.coach_strategy_invalid = false;
  out.virtual_point.reset();
  const TreeNode& s = decide_block(strategic_, world, out.path);
  if (s.type == TreeNodeType::CoachStrategy) {
    out.strategy = world.coach_strategy;
    if (out.strategy >= static_cast<int>(strategy_blocks_.size())) {
      out.coach_strategy_invalid = true;
      out.strategy = 0;
    }
  } else {
    out.strategy = s.target;
  }
  // A learner's local must have a block of its own in this tree, or the tree decides.
  const bool may_override = override_local.applies(out.strategy, world.role) &&
                            static_cast<std::size_t>(override_local.local) < local_blocks_.size() &&
                            !local_blocks_[static_cast<std::size_t>(override_local.local)].empty();
  const std::vector<int>& block = strategy_blocks_[static_cast<std::size_t>(out.strategy)];
  bool overridden = may_override && override_local.while_tree_picks < 0;
  out.tree_local = -1;
  if (!overridden) {
    const std::size_t depth = out.path.size();
    const TreeNode& l = decide_block(block, world, out.path);
    out.tree_local = l.target;
    // Forcing the tree's own pick replaces nothing: its path and point stay the tree's.
    overridden = may_override && l.target == override_local.while_tree_picks && override_local.local != l.target;
    if (overridden) {
      out.path.truncate(depth);  // the local was forced: no strategy-block node is on the path
    } else {
      out.local = l.target;
      if (l.virtual_point.active) out.virtual_point = place(l.virtual_point);
    }
  }
  if (overridden) {
    out.local = override_local.local;
    if (override_local.with_virtual_point) {
      const int leaf = leaf_for(block, out.local, world);
      if (leaf >= 0 && nodes_[static_cast<std::size_t>(leaf)].virtual_point.active)
        out.virtual_point = place(nodes_[static_cast<std::size_t>(leaf)].virtual_point);
    }
  }
  const TreeNode& a = decide_block(local_blocks_[static_cast<std::size_t>(out.local)], world, out.path);
  out.atomic = static_cast<AtomicDecision>(a.target);
}

std::string DecisionTree::label(int id) const {
  const TreeNode& n = nodes_.at(static_cast<std::size_t>(id));
  switch (n.type) {
    case TreeNodeType::If: return "if " + conditions_[static_cast<std::size_t>(n.condition)].text();
    case TreeNodeType::Strategy: return "strategy " + strategy_names_[static_cast<std::size_t>(n.target)];
    case TreeNodeType::CoachStrategy: return "strategy from coach";
    case TreeNodeType::Local: return "local " + local_names_[static_cast<std::size_t>(n.target)];
    case TreeNodeType::Atomic: return std::string("atomic ") + to_string(static_cast<AtomicDecision>(n.target));
  }
  return "?";
}

std::size_t DecisionTree::strategic_decision_count() const { return strategy_names_.size(); }
std::size_t DecisionTree::local_decision_count() const {
  std::size_t n = 0;
  for (const auto& b : local_blocks_) n += b.empty() ? 0 : 1;
  return n;
}
std::size_t DecisionTree::atomic_decision_count() const {
  std::set<int> used;
  for (const auto& n : nodes_)
    if (n.type == TreeNodeType::Atomic) used.insert(n.target);
  return used.size();
}

namespace {
constexpr int kClearanceSamples = 72;        // points tried on the ball's circle, 5° apart
constexpr double kPathMinTravel = 0.3;       // m between now and ahead: below it, no path
constexpr double kGuardedPathSpare = 0.3;    // m beyond a post that a path still counts as a shot

// The line of the goal at `goal` (agent frame) as a half-plane: its normal along the field's
// axis, from the centre mark or else the other goal, the line's own nearest point only when
// neither is known. Beside the line that point is noise (5 cm turn its normal 15° at 0.2 m),
// and on it the line is not known at all.
std::optional<FieldHalfPlane> guarded_line(const ArplWorld& world, ObjectKind goal_kind, const Vec2& goal) {
  const ArplObject& centre = world.object(ObjectKind::CenterMark);
  const ArplObject& other = world.object(goal_kind == ObjectKind::OwnGoal ? ObjectKind::OppGoal : ObjectKind::OwnGoal);
  std::optional<Vec2> from;
  if (centre.known()) from = polar_to_vec(centre.distance, centre.angle);
  else if (other.known()) from = polar_to_vec(other.distance, other.angle);
  if (from && (goal - *from).norm() > 1.0) {
    FieldHalfPlane h;
    h.normal = (goal - *from).normalized();
    h.offset = h.normal.dot(goal);
    return h;
  }
  return field_side(world, goal_kind == ObjectKind::OwnGoal ? ObjectKind::OwnGoalLine : ObjectKind::OppGoalLine);
}

// The point guarding the goal at `goal` whose line is `line` (see VirtualPointSpec::guard).
// Goal frame: depth into the field from the line, lateral along it from the goal's centre.
Vec2 guard_point(const VirtualPointSpec& spec, const Vec2& goal, const FieldHalfPlane& line, const Vec2& now,
                 const Vec2& ahead, const Vec2& toward) {
  const Vec2 into = -line.normal, along(-into.y(), into.x());
  const double depth = spec.offset;
  const double depth_now = line.inside_by(now), lateral_now = (now - goal).dot(along);
  const Vec2 v = ahead - now;
  const double closing = -v.dot(into);  // depth lost between now and ahead
  double lateral = 0.0;
  bool on_path = false;
  if (v.norm() >= kPathMinTravel && closing > 0.0 && depth_now > depth) {
    // A shot: the path crosses the line inside the mouth. Stand where it crosses my depth.
    const double rate = v.dot(along) / closing;
    if (std::abs(lateral_now + depth_now * rate) <= kGoalMouthHalf + kGuardedPathSpare) {
      lateral = lateral_now + (depth_now - depth) * rate;
      on_path = true;
    }
  }
  if (!on_path) {
    const double depth_toward = line.inside_by(toward), lateral_toward = (toward - goal).dot(along);
    // On the line from the object to the goal's centre. An object level with that depth or
    // nearer the line: in front of the mouth, level with it; beside the goal, the near post,
    // where a cross along the line comes.
    if (depth_toward > depth) lateral = lateral_toward * depth / depth_toward;
    else if (std::abs(lateral_toward) <= kGoalMouthHalf) lateral = lateral_toward;
    else lateral = lateral_toward < 0.0 ? -spec.guard : spec.guard;
  }
  lateral = std::clamp(lateral, -spec.guard, spec.guard);
  return goal + depth * into + lateral * along;
}
}  // namespace

// The first point where the path from `now` through `ahead` enters the circle of `radius`
// round `centre`; none when the object barely moves (a still ball's noise must not swing a
// keeper about), moves away, passes wide, or is inside the circle already.
std::optional<Vec2> path_meets_circle(const Vec2& now, const Vec2& ahead, const Vec2& centre, double radius) {
  const Vec2 v = ahead - now, d = now - centre;
  if (v.norm() < kPathMinTravel || d.norm() <= radius) return std::nullopt;
  const double a = v.squaredNorm(), b = 2.0 * d.dot(v), c = d.squaredNorm() - radius * radius;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::nullopt;
  const double s = (-b - std::sqrt(disc)) / (2.0 * a);
  if (s < 0.0) return std::nullopt;
  return now + s * v;
}

std::optional<Polar> place_virtual_point(const VirtualPointSpec& spec, const ArplWorld& world) {
  auto where = [](const ArplObject& o, bool ahead) {
    return ahead ? polar_to_vec(o.ahead_distance, o.ahead_angle) : polar_to_vec(o.distance, o.angle);
  };
  const ArplObject& anchor = resolve(spec.anchor, world);
  if (!anchor.known()) return std::nullopt;
  const Vec2 a = where(anchor, spec.anchor.ahead);
  const ArplObject& toward = resolve(spec.toward, world);
  const FieldBounds sides = field_bounds(world);
  const std::optional<FieldHalfPlane> goal_line = spec.guard > 0.0 ? guarded_line(world, spec.anchor.kind, a) : std::nullopt;
  const bool guarding = goal_line && toward.known();
  Vec2 direction = toward.known() ? Vec2(where(toward, spec.toward.ahead) - a) : Vec2(-a);
  if (toward.known() && spec.toward.path) {
    if (const std::optional<Vec2> crossing = path_meets_circle(where(toward, false), where(toward, true), a, std::abs(spec.offset)))
      direction = *crossing - a;
    else
      direction = where(toward, true) - a;  // not coming this way: where it will be
  }
  if (direction.norm() < 1e-9) direction = -a;
  if (direction.norm() < 1e-9) return Polar{0.0, 0.0};
  const Vec2 d = direction.normalized();
  Vec2 p = guarding ? guard_point(spec, a, *goal_line, where(toward, false), where(toward, true),
                                  where(toward, spec.toward.ahead))
                    : Vec2(a + spec.offset * d + spec.lateral * Vec2(-d.y(), d.x()));
  // A point the tree places lies on the field, clear of every line (field_side.h).
  auto inside = [&](Vec2 q) {
    for (const auto& side : sides) {
      if (!side) continue;
      const double excess = q.dot(side->normal) - (side->offset - spec.line_margin);
      if (excess > 0.0) q -= excess * side->normal;
    }
    return q;
  };
  p = inside(p);
  const ArplObject& ball = world.object(ObjectKind::Ball);
  if (spec.ball_clearance > 0.0 && ball.known()) {
    // Kept out of the circle round the ball (the restart distance): the nearest point on its
    // edge that is also on the field, else the field point farthest from the ball.
    const Vec2 b = polar_to_vec(ball.distance, ball.angle);
    if ((p - b).norm() < spec.ball_clearance) {
      Vec2 best = p;
      double best_cost = std::numeric_limits<double>::infinity();
      // The circle's directions are the same every cycle: their sines once per program.
      static const std::array<Vec2, kClearanceSamples> directions = [] {
        std::array<Vec2, kClearanceSamples> out;
        for (int k = 0; k < kClearanceSamples; ++k) {
          const double angle = 2.0 * kPi * k / kClearanceSamples;
          out[static_cast<std::size_t>(k)] = Vec2(std::cos(angle), std::sin(angle));
        }
        return out;
      }();
      for (const Vec2& unit : directions) {
        const Vec2 edge = b + spec.ball_clearance * unit;
        const Vec2 q = inside(edge);
        // Off the field (clamped back in) costs what it is short of the clearance, heavily.
        const double short_of = std::max(0.0, spec.ball_clearance - (q - b).norm());
        const double cost = (q - p).norm() + 100.0 * short_of;
        if (cost < best_cost) {
          best_cost = cost;
          best = q;
        }
      }
      p = best;
    }
  }
  return Polar{p.norm(), vec_angle_deg(p)};
}

std::string tree_to_dot(const DecisionTree& tree) {
  std::ostringstream out;
  auto esc = [](std::string s) {
    std::string r;
    for (char c : s) {
      if (c == '"' || c == '\\') r += '\\';
      r += c;
    }
    return r;
  };
  out << "digraph \"" << esc(tree.name()) << "\" {\n  rankdir=LR;\n  node [fontname=\"Helvetica\"];\n";
  std::vector<std::pair<std::string, const std::vector<int>*>> sections;
  sections.emplace_back("strategic", &tree.strategic_block());
  for (std::size_t s = 0; s < tree.strategy_blocks().size(); ++s)
    sections.emplace_back("strategy " + tree.strategy_names()[s], &tree.strategy_blocks()[s]);
  for (std::size_t l = 0; l < tree.local_blocks().size(); ++l)
    if (!tree.local_blocks()[l].empty()) sections.emplace_back("local " + tree.local_names()[l], &tree.local_blocks()[l]);
  std::function<void(const std::string&, const std::vector<int>&)> edges = [&](const std::string& from,
                                                                                 const std::vector<int>& block) {
    int order = 1;
    for (int id : block) {
      out << "  " << from << " -> n" << id << " [label=\"" << order++ << "\"];\n";
      if (!tree.nodes()[static_cast<std::size_t>(id)].children.empty())
        edges("n" + std::to_string(id), tree.nodes()[static_cast<std::size_t>(id)].children);
    }
  };
  for (std::size_t i = 0; i < sections.size(); ++i) {
    out << "  s" << i << " [shape=ellipse, style=filled, fillcolor=\"#dde8f5\", label=\"" << esc(sections[i].first) << "\"];\n";
    edges("s" + std::to_string(i), *sections[i].second);
  }
  for (std::size_t id = 0; id < tree.nodes().size(); ++id) {
    const TreeNode& n = tree.nodes()[id];
    const bool is_if = n.type == TreeNodeType::If;
    out << "  n" << id << " [shape=" << (is_if ? "diamond" : "box") << ", label=\"" << esc(tree.label(static_cast<int>(id)))
        << "\"];\n";
    // A leaf hands over to the block it chose.
    for (std::size_t i = 0; i < sections.size(); ++i)
      if (!is_if && n.type != TreeNodeType::Atomic && sections[i].first == tree.label(static_cast<int>(id)))
        out << "  n" << id << " -> s" << i << " [style=dashed];\n";
  }
  out << "}\n";
  return out.str();
}

}  // namespace coulomb
