#pragma once
// The condition language of the decision tree's <if test="..."> (documented in
// configs/README.md). Compiled once at load; evaluated every cycle without allocation.
//
//   test     := or ;  or := and ("or" and)* ;  and := unary ("and" unary)*
//   unary    := "not" unary | "(" or ")" | compare | flag
//   compare  := object cmp FUZZY            ball <= Near,  opp_goal.ahead > Middle
//             | number cmp (NUMBER|number)  ball.abs_angle < 20,  ball.distance < opponent.distance
//             | enum (== | !=) NAME         owner == Me,  setpiece == KickOff,  side == Ours
//   flag     := object.visible | object.known | handler | kicker_ready
#include <stdexcept>
#include <string>
#include <vector>

#include "coulomb/protocol/arpl_world.h"

namespace coulomb {

// Bounds on one test: parsing and evaluation recurse, so a hostile file must not be able to
// nest (or chain) its way into a stack overflow.
constexpr std::size_t kMaxConditionLength = 1000;  // characters
constexpr int kMaxConditionNesting = 32;            // levels of 'not' and parentheses

class ConditionError : public std::runtime_error {
 public:
  ConditionError(const std::string& message, std::size_t column)
      : std::runtime_error(message + " at column " + std::to_string(column + 1)), column_(column) {}
  std::size_t column() const { return column_; }

 private:
  std::size_t column_;
};

// An object named in a condition: a fixed slot, or the nearest known object of a kind.
struct ObjectRef {
  ObjectKind kind{ObjectKind::Ball};
  bool nearest{false};
  bool pass_target{false};  // the World Model's choice of receiver (ArplWorld::pass_target)
  bool ahead{false};        // virtual points only: where Predict puts the object n cycles ahead
  bool path{false};         // virtual points' `toward` only: where its path meets the point's circle
};
const ArplObject& resolve(const ObjectRef& ref, const ArplWorld& world);
// Parses "ball", "opp_goal", "opponent" (nearest), ...; false for anything else.
bool parse_object_ref(const std::string& name, ObjectRef& out);

class Condition {
 public:
  // Throws ConditionError naming the column of the first defect.
  static Condition compile(const std::string& text);
  bool evaluate(const ArplWorld& world) const { return eval(root_, world); }
  const std::string& text() const { return text_; }

  enum class Op : std::uint8_t { And, Or, Not, Fuzzy, Number, Enum, Flag };
  enum class Cmp : std::uint8_t { Lt, Le, Gt, Ge, Eq, Ne };
  enum class Field : std::uint8_t { Fuzzy, Ahead, Distance, Angle, AbsAngle, AheadDistance, ToBall, Visible, Known };
  enum class Global : std::uint8_t {
    None, Owner, Play, SetPiece, Side, Role, Half, Referee, Handler, KickerReady, Noise, GoalDifference, Player, BallRank, Carried
  };
  struct Operand {
    Global global{Global::None};  // None: an object field
    ObjectRef object;
    Field field{Field::Fuzzy};
  };
  struct Node {
    Op op{Op::Flag};
    int a{-1}, b{-1};
    Operand lhs, rhs;
    bool rhs_is_operand{false};
    Cmp cmp{Cmp::Eq};
    double number{0.0};
    int value{0};  // fuzzy class or enum value
  };

 private:
  bool eval(int node, const ArplWorld& world) const;
  std::string text_;
  std::vector<Node> nodes_;
  int root_{-1};
  friend class ConditionParser;
};

}  // namespace coulomb
