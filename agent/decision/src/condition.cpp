#include "coulomb/decision/condition.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <type_traits>

#include "coulomb/protocol/names.h"

namespace coulomb {
namespace {

struct NamedRef {
  const char* name;
  ObjectKind kind;
  bool nearest;
  bool pass_target;
};
constexpr NamedRef kObjects[] = {
    {"ball", ObjectKind::Ball, false, false},
    {"teammate", ObjectKind::Teammate, true, false},
    {"opponent", ObjectKind::Opponent, true, false},
    {"own_goal", ObjectKind::OwnGoal, false, false},
    {"opp_goal", ObjectKind::OppGoal, false, false},
    {"own_goal_line", ObjectKind::OwnGoalLine, false, false},
    {"opp_goal_line", ObjectKind::OppGoalLine, false, false},
    {"left_line", ObjectKind::LeftLine, false, false},
    {"right_line", ObjectKind::RightLine, false, false},
    {"mid_line", ObjectKind::MidLine, false, false},
    {"corner", ObjectKind::Corner, true, false},
    {"flag_post", ObjectKind::FlagPost, true, false},
    {"center", ObjectKind::CenterMark, false, false},
    {"coach_chair", ObjectKind::CoachChair, false, false},
    {"obstacle", ObjectKind::Obstacle, true, false},
    {"virtual_point", ObjectKind::VirtualPoint, false, false},
    {"pass_target", ObjectKind::Teammate, false, true},
};

const ArplObject& unknown_object() {
  static const ArplObject unknown{};
  return unknown;
}

double number_of(const Condition::Operand& o, const ArplWorld& w) {
  using G = Condition::Global;
  using F = Condition::Field;
  if (o.global == G::Noise) return w.noise_factor;
  if (o.global == G::GoalDifference) return w.game.goals_for - w.game.goals_against;
  if (o.global == G::Player) return w.player;
  if (o.global == G::BallRank) return w.ball_rank;
  if (o.global == G::Carried) return w.carried;
  const ArplObject& obj = resolve(o.object, w);
  // An object the agent does not know has no distance or angle: NaN makes every numeric
  // comparison on it false (see compare()).
  if (!obj.known()) return std::numeric_limits<double>::quiet_NaN();
  switch (o.field) {
    case F::Distance: return obj.distance;
    case F::AheadDistance: return obj.ahead_distance;
    case F::Angle: return obj.angle;
    case F::AbsAngle: return std::abs(obj.angle);
    case F::ToBall: {
      // The object's distance from the ball, by the law of cosines on the two polar positions.
      const ArplObject& ball = w.object(ObjectKind::Ball);
      if (!ball.known()) return std::numeric_limits<double>::quiet_NaN();
      const double cos_gap = sin_cos_deg(normalize_deg(obj.angle - ball.angle)).cos;
      return std::sqrt(std::max(0.0, obj.distance * obj.distance + ball.distance * ball.distance -
                                         2.0 * obj.distance * ball.distance * cos_gap));
    }
    default: return 0.0;
  }
}

template <typename T>
bool compare(T a, Condition::Cmp c, T b) {
  using C = Condition::Cmp;
  if constexpr (std::is_floating_point_v<T>) {
    if (std::isnan(a) || std::isnan(b)) return false;  // unknown: even != is false
  }
  switch (c) {
    case C::Lt: return a < b;
    case C::Le: return a <= b;
    case C::Gt: return a > b;
    case C::Ge: return a >= b;
    case C::Eq: return a == b;
    case C::Ne: return a != b;
  }
  return false;
}

}  // namespace

bool parse_object_ref(const std::string& name, ObjectRef& out) {
  for (const auto& o : kObjects)
    if (name == o.name) {
      out = {o.kind, o.nearest, o.pass_target};
      return true;
    }
  return false;
}

const ArplObject& resolve(const ObjectRef& ref, const ArplWorld& world) {
  if (ref.pass_target) return world.pass_target >= 0 ? world.object(ObjectKind::Teammate, world.pass_target) : unknown_object();
  if (!ref.nearest) return world.object(ref.kind, 0);
  const ArplObject* best = nullptr;
  for (int i = 0; i < slot_count(ref.kind); ++i) {
    const ArplObject& o = world.object(ref.kind, i);
    if (o.known() && (best == nullptr || o.distance < best->distance)) best = &o;
  }
  return best != nullptr ? *best : unknown_object();
}

class ConditionParser {
 public:
  explicit ConditionParser(const std::string& text) : text_(text) {}

  Condition parse() {
    if (text_.size() > kMaxConditionLength)
      throw ConditionError("a test is at most " + std::to_string(kMaxConditionLength) + " characters long", kMaxConditionLength);
    Condition c;
    c.text_ = text_;
    out_ = &c;
    c.root_ = parse_or();
    skip_space();
    if (pos_ < text_.size()) fail("unexpected '" + text_.substr(pos_, 1) + "'");
    return c;
  }

 private:
  using Node = Condition::Node;
  using Op = Condition::Op;

  [[noreturn]] void fail(const std::string& what) const { throw ConditionError(what, pos_); }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  std::string peek_word() {
    skip_space();
    std::size_t p = pos_;
    while (p < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[p])) || text_[p] == '_' || text_[p] == '.')) ++p;
    return text_.substr(pos_, p - pos_);
  }
  std::string word() {
    std::string w = peek_word();
    if (w.empty()) fail(pos_ < text_.size() ? "unexpected '" + text_.substr(pos_, 1) + "'" : "unexpected end of test");
    pos_ += w.size();
    return w;
  }
  bool accept(const char* token) {
    skip_space();
    const std::string t(token);
    if (text_.compare(pos_, t.size(), t) != 0) return false;
    const bool wordy = std::isalpha(static_cast<unsigned char>(t[0]));
    const std::size_t after = pos_ + t.size();
    if (wordy && after < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[after])) || text_[after] == '_')) return false;
    pos_ = after;
    return true;
  }
  int add(const Node& n) {
    out_->nodes_.push_back(n);
    return static_cast<int>(out_->nodes_.size()) - 1;
  }
  int parse_or() {
    int left = parse_and();
    while (accept("or")) {
      Node n;
      n.op = Op::Or;
      n.a = left;
      n.b = parse_and();
      left = add(n);
    }
    return left;
  }
  int parse_and() {
    int left = parse_unary();
    while (accept("and")) {
      Node n;
      n.op = Op::And;
      n.a = left;
      n.b = parse_unary();
      left = add(n);
    }
    return left;
  }
  // Nesting ('not', parentheses) is bounded: parsing and evaluating recurse, and a file, even
  // one hot-reloaded into a running robot, must not overflow the stack.
  struct Nested {
    explicit Nested(ConditionParser& p) : parser(p) {
      if (++parser.depth_ > kMaxConditionNesting)
        parser.fail("nested deeper than " + std::to_string(kMaxConditionNesting) + " levels of 'not' and parentheses");
    }
    ~Nested() { --parser.depth_; }
    ConditionParser& parser;
  };
  int parse_unary() {
    if (accept("not")) {
      const Nested nested(*this);
      Node n;
      n.op = Op::Not;
      n.a = parse_unary();
      return add(n);
    }
    if (accept("(")) {
      const Nested nested(*this);
      const int inner = parse_or();
      if (!accept(")")) fail("expected ')'");
      return inner;
    }
    return parse_comparison();
  }
  bool parse_cmp(Condition::Cmp& cmp) {
    using C = Condition::Cmp;
    if (accept("<=")) cmp = C::Le;
    else if (accept(">=")) cmp = C::Ge;
    else if (accept("==")) cmp = C::Eq;
    else if (accept("!=")) cmp = C::Ne;
    else if (accept("<")) cmp = C::Lt;
    else if (accept(">")) cmp = C::Gt;
    else return false;
    return true;
  }
  // Reads an operand; `kind` tells which family it is.
  enum class Family { Fuzzy, Number, Flag, Enum };
  Family parse_operand(Condition::Operand& o) {
    using G = Condition::Global;
    using F = Condition::Field;
    skip_space();
    const std::size_t start = pos_;
    const std::string w = word();
    const struct {
      const char* name;
      G global;
      Family family;
    } globals[] = {{"owner", G::Owner, Family::Enum},       {"play", G::Play, Family::Enum},
                   {"setpiece", G::SetPiece, Family::Enum}, {"side", G::Side, Family::Enum},
                   {"role", G::Role, Family::Enum},         {"half", G::Half, Family::Enum},
                   {"referee", G::Referee, Family::Enum},   {"handler", G::Handler, Family::Flag},
                   {"kicker_ready", G::KickerReady, Family::Flag}, {"noise", G::Noise, Family::Number},
                   {"goal_difference", G::GoalDifference, Family::Number}, {"player", G::Player, Family::Number},
                   {"ball_rank", G::BallRank, Family::Number}, {"carried", G::Carried, Family::Number}};
    for (const auto& g : globals)
      if (w == g.name) {
        o.global = g.global;
        return g.family;
      }
    const std::size_t dot = w.find('.');
    const std::string object = w.substr(0, dot);
    const std::string field = dot == std::string::npos ? "" : w.substr(dot + 1);
    if (!parse_object_ref(object, o.object)) {
      pos_ = start;
      fail("unknown name '" + object + "'");
    }
    const struct {
      const char* name;
      F field;
      Family family;
    } fields[] = {{"", F::Fuzzy, Family::Fuzzy},          {"ahead", F::Ahead, Family::Fuzzy},
                  {"distance", F::Distance, Family::Number}, {"ahead_distance", F::AheadDistance, Family::Number},
                  {"angle", F::Angle, Family::Number},     {"abs_angle", F::AbsAngle, Family::Number},
                  {"to_ball", F::ToBall, Family::Number},
                  {"visible", F::Visible, Family::Flag},   {"known", F::Known, Family::Flag}};
    for (const auto& f : fields)
      if (field == f.name) {
        o.field = f.field;
        return f.family;
      }
    pos_ = start + dot + 1;
    fail("unknown field '" + field + "' of " + object);
  }
  int parse_enum_value(Condition::Global g) {
    using G = Condition::Global;
    skip_space();
    const std::size_t start = pos_;
    const std::string w = word();
    std::optional<int> v;
    auto as_int = [](auto e) -> std::optional<int> {
      if (!e) return std::nullopt;
      return static_cast<int>(*e);
    };
    switch (g) {
      case G::Owner: v = as_int(from_string<BallOwner>(w)); break;
      case G::Play: v = as_int(from_string<PlayState>(w)); break;
      case G::SetPiece: v = as_int(from_string<SetPiece>(w)); break;
      case G::Side: v = as_int(from_string<SetPieceSide>(w)); break;
      case G::Role: v = as_int(from_string<Role>(w)); break;
      case G::Referee: v = as_int(from_string<RefereeCommand>(w)); break;
      case G::Half: {
        for (int h = 0; h < kHalfCount; ++h)
          if (w == to_string(static_cast<Half>(h))) v = h;
        break;
      }
      default: break;
    }
    if (!v) {
      pos_ = start;
      fail("'" + w + "' is not a value of this name");
    }
    return *v;
  }
  int parse_comparison() {
    Node n;
    const Family family = parse_operand(n.lhs);
    if (family == Family::Flag) {
      n.op = Op::Flag;
      return add(n);
    }
    skip_space();
    const std::size_t op_pos = pos_;
    if (!parse_cmp(n.cmp)) fail("expected a comparison (<, <=, ==, !=, >=, >)");
    switch (family) {
      case Family::Fuzzy: {
        skip_space();
        const std::size_t start = pos_;
        const std::string w = word();
        const auto c = from_string<FuzzyDistance>(w);
        if (!c) {
          pos_ = start;
          fail("'" + w + "' is not a fuzzy distance (Close .. Infinite)");
        }
        n.op = Op::Fuzzy;
        n.value = static_cast<int>(*c);
        break;
      }
      case Family::Number: {
        n.op = Op::Number;
        skip_space();
        const char* begin = text_.c_str() + pos_;
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (end != begin) {
          if (!std::isfinite(v)) fail("numbers in tests must be finite");
          n.number = v;
          pos_ += static_cast<std::size_t>(end - begin);
        } else {
          if (parse_operand(n.rhs) != Family::Number) fail("expected a number");
          n.rhs_is_operand = true;
        }
        break;
      }
      case Family::Enum: {
        if (n.cmp != Condition::Cmp::Eq && n.cmp != Condition::Cmp::Ne) {
          pos_ = op_pos;
          fail("names compare only with == or !=");
        }
        n.op = Op::Enum;
        n.value = parse_enum_value(n.lhs.global);
        break;
      }
      case Family::Flag: break;
    }
    return add(n);
  }

  const std::string& text_;
  std::size_t pos_{0};
  int depth_{0};
  Condition* out_{nullptr};
};

Condition Condition::compile(const std::string& text) { return ConditionParser(text).parse(); }

bool Condition::eval(int index, const ArplWorld& w) const {
  const Node& n = nodes_[static_cast<std::size_t>(index)];
  switch (n.op) {
    case Op::And: return eval(n.a, w) && eval(n.b, w);
    case Op::Or: return eval(n.a, w) || eval(n.b, w);
    case Op::Not: return !eval(n.a, w);
    case Op::Fuzzy: {
      const ArplObject& o = resolve(n.lhs.object, w);
      const int c = static_cast<int>(n.lhs.field == Field::Ahead ? o.ahead_fuzzy : o.fuzzy);
      return compare(c, n.cmp, n.value);
    }
    case Op::Number: {
      const double rhs = n.rhs_is_operand ? number_of(n.rhs, w) : n.number;
      return compare(number_of(n.lhs, w), n.cmp, rhs);
    }
    case Op::Enum: {
      int v = 0;
      switch (n.lhs.global) {
        case Global::Owner: v = static_cast<int>(w.owner); break;
        case Global::Play: v = static_cast<int>(w.game.play); break;
        case Global::SetPiece: v = static_cast<int>(w.game.set_piece); break;
        case Global::Side: v = static_cast<int>(w.game.side); break;
        case Global::Role: v = static_cast<int>(w.role); break;
        case Global::Half: v = static_cast<int>(w.game.half); break;
        case Global::Referee: v = static_cast<int>(w.game.last_command); break;
        default: break;
      }
      return compare(v, n.cmp, n.value);
    }
    case Op::Flag: {
      if (n.lhs.global == Global::Handler) return w.status.ball_in_handler;
      if (n.lhs.global == Global::KickerReady) return w.status.kicker_ready;
      const ArplObject& o = resolve(n.lhs.object, w);
      return n.lhs.field == Field::Visible ? o.visible : o.known();
    }
  }
  return false;
}

}  // namespace coulomb
