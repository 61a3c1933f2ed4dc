#include "coulomb/params/theta.h"

#include <cmath>
#include <stdexcept>

#include "coulomb/protocol/names.h"

namespace coulomb {

const char* to_string(PsiParam p) {
  static constexpr std::array<const char*, kPsiParamCount> names{
      "kick_ratio", "cone_half_angle", "cone_clearance", "kick_full", "speed_saturation", "aim_tolerance"};
  const auto i = static_cast<std::size_t>(p);
  return i < names.size() ? names[i] : "?";
}

Theta::Theta(std::vector<std::string> locals, std::vector<std::string> strategies, ThetaBounds bounds,
             std::vector<TreeParamSpec> tree_params)
    : locals_(std::move(locals)), strategies_(std::move(strategies)), bounds_(bounds) {
  auto add = [this](std::string name, ParamFamily family, Bounds b, double initial, bool learnable) {
    infos_.push_back({std::move(name), family, b, learnable});
    values_.push_back(initial);
  };
  for (const auto& local : locals_)
    for (int v = 0; v < kVectorTypeCount; ++v)
      for (int k = 0; k < kObjectKindCount; ++k)
        add("charge." + local + "." + to_string(static_cast<VectorType>(v)) + "." + to_string(static_cast<ObjectKind>(k)),
            ParamFamily::Charge, bounds_.charge, 0.0, true);
  agent_charge_ = values_.size();
  add("agent_charge", ParamFamily::AgentCharge, bounds_.agent_charge, 1.0, true);
  risk_base_ = values_.size();
  for (const auto& strategy : strategies_)
    for (int v = 0; v < kVectorTypeCount; ++v)
      add("risk." + strategy + "." + to_string(static_cast<VectorType>(v)), ParamFamily::Risk, bounds_.risk, 1.0, true);
  psi_base_ = values_.size();
  for (int p = 0; p < kPsiParamCount; ++p)
    add(std::string("psi.") + to_string(static_cast<PsiParam>(p)), ParamFamily::Psi, bounds_.psi[p], bounds_.psi[p].lower,
        true);
  arpl_base_ = values_.size();
  add("arpl.tangent", ParamFamily::Arpl, bounds_.arpl[0], bounds_.arpl[0].lower, false);
  add("arpl.farthest", ParamFamily::Arpl, bounds_.arpl[1], bounds_.arpl[1].upper, false);
  // A choice, not a quantity: the ψ MDP learns these; a continuous search (CMA-ES, a gradient)
  // has no step that turns one choice into another, so none may select them.
  psi_choice_base_ = values_.size();
  for (int s = 0; s < kPsiChoiceStates; ++s)
    add("psi_choice." + psi_choice_state_name(s), ParamFamily::PsiChoice, {-1.0, 1.0}, 0.0, false);
  tree_base_ = values_.size();
  if (tree_params.size() > kMaxTreeParams)
    throw std::invalid_argument(std::to_string(tree_params.size()) + " tree parameters: at most " + std::to_string(kMaxTreeParams));
  for (TreeParamSpec& p : tree_params) {
    if (tree_param_index(p.name) >= 0) throw std::invalid_argument("tree parameter '" + p.name + "' declared twice");
    if (!(p.bounds.lower <= p.bounds.upper)) throw std::invalid_argument("tree parameter '" + p.name + "' has lower bound above upper bound");
    add("tree." + p.name, ParamFamily::Tree, p.bounds, p.bounds.lower, true);
  }
}

bool valid_tree_param_name(std::string_view name) {
  if (name.empty() || name.size() > 48 || name[0] < 'a' || name[0] > 'z') return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.')) return false;
  return true;
}

int Theta::tree_param_index(std::string_view name) const {
  for (std::size_t i = tree_base_; i < infos_.size(); ++i)
    if (std::string_view(infos_[i].name).substr(5) == name) return static_cast<int>(i);
  return -1;
}

bool Theta::same_tree_params(const Theta& other) const {
  for (std::size_t i = tree_base_; i < infos_.size(); ++i)
    if (infos_[i].name != other.infos_[i].name || infos_[i].bounds.lower != other.infos_[i].bounds.lower ||
        infos_[i].bounds.upper != other.infos_[i].bounds.upper)
      return false;
  return true;
}

int Theta::local_index(std::string_view name) const {
  for (std::size_t i = 0; i < locals_.size(); ++i)
    if (locals_[i] == name) return static_cast<int>(i);
  return -1;
}

int Theta::strategy_index(std::string_view name) const {
  for (std::size_t i = 0; i < strategies_.size(); ++i)
    if (strategies_[i] == name) return static_cast<int>(i);
  return -1;
}

int Theta::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < infos_.size(); ++i)
    if (infos_[i].name == name) return static_cast<int>(i);
  return -1;
}

void Theta::set(std::size_t i, double v) {
  const ParameterInfo& p = infos_.at(i);
  if (!std::isfinite(v) || !p.bounds.contains(v))
    throw std::out_of_range(p.name + " = " + std::to_string(v) + " is outside its bounds [" +
                            std::to_string(p.bounds.lower) + ", " + std::to_string(p.bounds.upper) + "]");
  if (p.family == ParamFamily::PsiChoice && v != -1.0 && v != 0.0 && v != 1.0)
    throw std::out_of_range(p.name + " = " + std::to_string(v) + " is not a choice (-1 move, 0 rule, 1 kick)");
  values_[i] = v;
}

void Theta::set_values(const std::vector<double>& values) {
  if (values.size() != values_.size())
    throw std::invalid_argument("theta has " + std::to_string(values_.size()) + " parameters, got " +
                                std::to_string(values.size()));
  // Check every value before changing any: a rejected vector leaves θ as it was.
  for (std::size_t i = 0; i < values.size(); ++i) {
    const bool choice = infos_[i].family == ParamFamily::PsiChoice;
    if (!std::isfinite(values[i]) || !infos_[i].bounds.contains(values[i]) ||
        (choice && values[i] != -1.0 && values[i] != 0.0 && values[i] != 1.0))
      set(i, values[i]);  // throws
  }
  values_ = values;
}

}  // namespace coulomb
