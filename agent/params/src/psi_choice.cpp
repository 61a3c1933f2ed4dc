#include "coulomb/params/psi_choice.h"

#include <array>

namespace coulomb {
namespace {

constexpr std::array<const char*, kPsiGoalBands> kGoalNames{"Near", "Mid", "Far"};
constexpr std::array<const char*, kPsiAims> kAimNames{"Shot", "Pass", "Other"};
constexpr std::array<const char*, kPsiCones> kConeNames{"Open", "Closed"};
constexpr std::array<const char*, kPsiPressures> kPressureNames{"Pressed", "Marked", "Free"};

}  // namespace

const char* to_string(PsiChoice c) {
  switch (c) {
    case PsiChoice::Move: return "move";
    case PsiChoice::Rule: return "rule";
    case PsiChoice::Kick: return "kick";
  }
  return "?";
}

std::optional<PsiChoice> psi_choice_from_string(std::string_view text) {
  for (PsiChoice c : {PsiChoice::Move, PsiChoice::Rule, PsiChoice::Kick})
    if (text == to_string(c)) return c;
  return std::nullopt;
}

int psi_choice_state(const PsiChoiceComponents& c) {
  return ((c.goal * kPsiAims + c.aim) * kPsiCones + c.cone) * kPsiPressures + c.pressure;
}

PsiChoiceComponents psi_choice_components(int state) {
  PsiChoiceComponents c;
  c.pressure = state % kPsiPressures;
  state /= kPsiPressures;
  c.cone = state % kPsiCones;
  state /= kPsiCones;
  c.aim = state % kPsiAims;
  c.goal = state / kPsiAims;
  return c;
}

std::string psi_choice_state_name(int state) {
  if (state < 0 || state >= kPsiChoiceStates) return "?";
  const PsiChoiceComponents c = psi_choice_components(state);
  return std::string(kGoalNames[static_cast<std::size_t>(c.goal)]) + "." + kAimNames[static_cast<std::size_t>(c.aim)] + "." +
         kConeNames[static_cast<std::size_t>(c.cone)] + "." + kPressureNames[static_cast<std::size_t>(c.pressure)];
}

int psi_choice_state_of(std::string_view name) {
  for (int s = 0; s < kPsiChoiceStates; ++s)
    if (name == psi_choice_state_name(s)) return s;
  return -1;
}

}  // namespace coulomb
