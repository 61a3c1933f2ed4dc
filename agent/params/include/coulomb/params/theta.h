#pragma once
// θ (DESIGN §4): the one typed, named, bounded parameter vector that learning tunes — charges
// per (local decision, vector type, object kind), the agent charge q0, risk coefficients k_j
// per (strategy, vector type), ψ's parameters, ψ's learned choices (psi_choice.h), the
// ARPL class bounds and the tree parameters a team declares (the virtual points' offsets its
// tree's leaves name, `tree.<name>`). Learners see a flat
// vector of named, bounded entries; the agent reads it through typed accessors.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb/params/psi_choice.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/protocol/object_kind.h"

namespace coulomb {

struct Bounds {
  double lower{0.0};
  double upper{0.0};
  bool contains(double v) const { return v >= lower && v <= upper; }
};

enum class ParamFamily : std::uint8_t { Charge, AgentCharge, Risk, Psi, Arpl, PsiChoice, Tree };

struct ParameterInfo {
  std::string name;  // "charge.GotoBall.move.Ball", "risk.Attack.kick", "psi.kick_ratio",
                     // "psi_choice.Near.Shot.Open.Free", ...
  ParamFamily family{ParamFamily::Charge};
  Bounds bounds;
  bool learnable{true};
};

enum class PsiParam : std::uint8_t {
  KickRatio,         // tau: kick when |F_kick| >= tau * |F_move|
  ConeHalfAngle,     // degrees either side of the kick direction that must be free
  ConeClearance,     // metres: an obstacle nearer than this inside the cone blocks the kick
  KickFull,          // |F_kick| that gives full kick power
  SpeedSaturation,   // |F_T| at which speed reaches 76 % of the maximum (tanh(1))
  AimTolerance,      // degrees of heading error at which the kicker fires
  Count
};
constexpr int kPsiParamCount = static_cast<int>(PsiParam::Count);
const char* to_string(PsiParam p);

enum class ArplParam : std::uint8_t { Tangent, Farthest, Count };
constexpr int kArplParamCount = static_cast<int>(ArplParam::Count);

struct ThetaBounds {
  Bounds charge{-50.0, 50.0};
  Bounds agent_charge{0.05, 10.0};
  Bounds risk{0.0, 10.0};
  std::array<Bounds, kPsiParamCount> psi{{{0.1, 10.0}, {1.0, 45.0}, {0.2, 6.0}, {0.1, 50.0}, {0.05, 50.0}, {0.5, 45.0}}};
  std::array<Bounds, kArplParamCount> arpl{{{0.05, 1.0}, {2.0, 60.0}}};
};

// A tree parameter a team file declares (<tree-param>): θ entry `tree.<name>`, which the
// tree's leaves name to take a virtual point's offset or lateral from θ (tree.h).
struct TreeParamSpec {
  std::string name;
  Bounds bounds;
};
constexpr std::size_t kMaxTreeParams = 64;
// Lower-case letters, digits, '_' and '.', at most 48, starting with a letter ("attack.support_depth").
bool valid_tree_param_name(std::string_view name);

class Theta {
 public:
  // The structure (locals, strategies, bounds, tree parameters) is fixed at construction;
  // values start at 0 for charges, 1 for q0 and k, the lower bound for ψ, ARPL and the tree
  // parameters, and Rule for ψ's choices.
  Theta(std::vector<std::string> locals, std::vector<std::string> strategies, ThetaBounds bounds = {},
        std::vector<TreeParamSpec> tree_params = {});

  const std::vector<std::string>& locals() const { return locals_; }
  const std::vector<std::string>& strategies() const { return strategies_; }
  int local_index(std::string_view name) const;     // -1 when unknown
  int strategy_index(std::string_view name) const;  // -1 when unknown
  const ThetaBounds& bounds() const { return bounds_; }

  // Typed access: the per-cycle path.
  double charge(int local, VectorType type, ObjectKind kind) const { return values_[charge_at(local, type, kind)]; }
  double agent_charge() const { return values_[agent_charge_]; }
  double risk(int strategy, VectorType type) const {
    return values_[risk_base_ + static_cast<std::size_t>(strategy) * kVectorTypeCount + static_cast<std::size_t>(type)];
  }
  double psi(PsiParam p) const { return values_[psi_base_ + static_cast<std::size_t>(p)]; }
  double arpl(ArplParam p) const { return values_[arpl_base_ + static_cast<std::size_t>(p)]; }
  PsiChoice psi_choice(int state) const {
    return static_cast<PsiChoice>(static_cast<int>(values_[psi_choice_base_ + static_cast<std::size_t>(state)]));
  }

  void set_charge(int local, VectorType type, ObjectKind kind, double v) { set(charge_at(local, type, kind), v); }
  void set_agent_charge(double v) { set(agent_charge_, v); }
  void set_risk(int strategy, VectorType type, double v) {
    set(risk_base_ + static_cast<std::size_t>(strategy) * kVectorTypeCount + static_cast<std::size_t>(type), v);
  }
  void set_psi(PsiParam p, double v) { set(psi_base_ + static_cast<std::size_t>(p), v); }
  void set_arpl(ArplParam p, double v) { set(arpl_base_ + static_cast<std::size_t>(p), v); }
  void set_psi_choice(int state, PsiChoice c) {
    set(psi_choice_base_ + static_cast<std::size_t>(state), static_cast<double>(static_cast<int>(c)));
  }

  // Where the typed entries sit in the flat view (for gradients with respect to θ).
  std::size_t charge_index(int local, VectorType type, ObjectKind kind) const { return charge_at(local, type, kind); }
  std::size_t agent_charge_index() const { return agent_charge_; }
  std::size_t risk_index(int strategy, VectorType type) const {
    return risk_base_ + static_cast<std::size_t>(strategy) * kVectorTypeCount + static_cast<std::size_t>(type);
  }

  // Flat view: what learners use.
  std::size_t size() const { return values_.size(); }
  double value(std::size_t i) const { return values_.at(i); }
  const std::vector<double>& values() const { return values_; }
  const ParameterInfo& info(std::size_t i) const { return infos_.at(i); }
  int index_of(std::string_view name) const;  // -1 when unknown
  // Throws std::out_of_range naming the parameter when v is outside its bounds or not finite,
  // or, for a ψ choice, not one of -1 (Move), 0 (Rule), 1 (Kick).
  void set(std::size_t i, double v);
  void set_values(const std::vector<double>& values);
  void set_learnable(std::size_t i, bool learnable) { infos_.at(i).learnable = learnable; }

  // The flat index of `tree.<name>`, -1 when the team declares no such parameter.
  int tree_param_index(std::string_view name) const;
  std::size_t tree_param_count() const { return values_.size() - tree_base_; }
  std::size_t tree_param_base() const { return tree_base_; }  // the first tree.* entry; they run to the end

  bool operator==(const Theta& other) const {
    return locals_ == other.locals_ && strategies_ == other.strategies_ && tree_base_ == other.tree_base_ &&
           values_ == other.values_ && same_tree_params(other);
  }

 private:
  bool same_tree_params(const Theta& other) const;
  std::size_t charge_at(int local, VectorType type, ObjectKind kind) const {
    return (static_cast<std::size_t>(local) * kVectorTypeCount + static_cast<std::size_t>(type)) * kObjectKindCount +
           static_cast<std::size_t>(kind);
  }

  std::vector<std::string> locals_;
  std::vector<std::string> strategies_;
  ThetaBounds bounds_;
  std::vector<double> values_;
  std::vector<ParameterInfo> infos_;
  std::size_t agent_charge_{0}, risk_base_{0}, psi_base_{0}, arpl_base_{0}, psi_choice_base_{0}, tree_base_{0};
};

}  // namespace coulomb
