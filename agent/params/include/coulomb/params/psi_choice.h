#pragma once
// The learned part of ψ (issue 12): where ψ chooses between F_kick and F_move — I hold the
// ball, the atomic decision may kick (MoveNKick, Kick), no own-goal guard decides, and I have
// carried the ball less than 2 m (the rules' limit is 3 m, and no state component sees how far
// it has gone: a learned Move past that point carried it into a foul) — a
// table of choices per ψ state can replace ψ's two parameterised tests (kick_ratio, the cone).
// A ψ state is four components, each read from the ARPL world and ψ's own inputs:
//   goal      Near (opp_goal <= Middle) | Mid (<= SoFar) | Far (farther or unseen)
//   aim       Shot (F_kick into the opponent goal's mouth) | Pass (within 12° of the virtual
//             point) | Other
//   cone      Open | Closed (an opponent or obstacle inside ψ's kick cone, as ψ tests it)
//   pressure  Pressed (nearest opponent <= SoNear) | Marked (<= Near) | Free
// (with the shipped ARPL bounds, 0.26 m and 20 m: Middle ends at 3.9 m, SoFar at 6.8 m,
// SoNear at 1.3 m, Near at 2.3 m; centre distances).
// 3 x 3 x 2 x 3 = 54 states. Each holds one choice: Rule (ψ's tests decide, the default), Move
// (keep the ball on F_move) or Kick (take F_kick without ψ's tests, firing once aimed: lobbed
// over a blocker when a lob clears it, else flat).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace coulomb {

enum class PsiChoice : std::int8_t { Move = -1, Rule = 0, Kick = 1 };
const char* to_string(PsiChoice c);                          // "move", "rule", "kick"
std::optional<PsiChoice> psi_choice_from_string(std::string_view text);

constexpr int kPsiGoalBands = 3, kPsiAims = 3, kPsiCones = 2, kPsiPressures = 3;
constexpr int kPsiChoiceStates = kPsiGoalBands * kPsiAims * kPsiCones * kPsiPressures;

struct PsiChoiceComponents {
  int goal{0}, aim{0}, cone{0}, pressure{0};
};

int psi_choice_state(const PsiChoiceComponents& c);
PsiChoiceComponents psi_choice_components(int state);
std::string psi_choice_state_name(int state);          // "Near.Shot.Open.Free"
int psi_choice_state_of(std::string_view name);         // -1 when no state has that name

}  // namespace coulomb
