#include "coulomb/protocol/names.h"

#include <array>
#include <cstdlib>
#include <utility>

namespace coulomb {
namespace {

constexpr std::array<std::pair<VisionId, const char*>, 28> kVisionNames{{
    {VisionId::Ball, "Ball"},
    {VisionId::TmPlayer, "TmPlayer"},
    {VisionId::OpPlayer, "OpPlayer"},
    {VisionId::TmGoalRight, "TmGoalRight"},
    {VisionId::TmGoalLeft, "TmGoalLeft"},
    {VisionId::OpGoalRight, "OpGoalRight"},
    {VisionId::OpGoalLeft, "OpGoalLeft"},
    {VisionId::TmOut, "TmOut"},
    {VisionId::OpOut, "OpOut"},
    {VisionId::LeftOut, "LeftOut"},
    {VisionId::RightOut, "RightOut"},
    {VisionId::MidLine, "MidLine"},
    {VisionId::TmRightCorner, "TmRightCorner"},
    {VisionId::TmLeftCorner, "TmLeftCorner"},
    {VisionId::OpRightCorner, "OpRightCorner"},
    {VisionId::OpLeftCorner, "OpLeftCorner"},
    {VisionId::TmLeftFlagPost, "TmLeftFlagPost"},
    {VisionId::TmCenterFlagPost, "TmCenterFlagPost"},
    {VisionId::TmRightFlagPost, "TmRightFlagPost"},
    {VisionId::Center, "Center"},
    {VisionId::OpLeftFlagPost, "OpLeftFlagPost"},
    {VisionId::OpCenterFlagPost, "OpCenterFlagPost"},
    {VisionId::OpRightFlagPost, "OpRightFlagPost"},
    {VisionId::CoachChair, "CoachChair"},
    {VisionId::Obstacle, "Obstacle"},
    {VisionId::ReturnMarker, "ReturnMarker"},
    {VisionId::HalfTimeColor, "HalfTimeColor"},
    {VisionId::Unknown, "Unknown"},
}};

// A table sized by its enum's Count with a name left out would hold a null pointer: every
// table is checked at compile time instead.
template <std::size_t N>
constexpr bool every_value_named(const std::array<const char*, N>& names) {
  for (const char* n : names)
    if (n == nullptr || n[0] == '\0') return false;
  return true;
}

template <typename E, std::size_t N>
const char* lookup(const std::array<const char*, N>& names, E value) {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? names[i] : "?";
}

template <typename E, std::size_t N>
std::optional<E> reverse(const std::array<const char*, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (name == names[i]) return static_cast<E>(i);
  return std::nullopt;
}

constexpr std::array<const char*, kObjectKindCount> kKindNames{
    "Ball",   "Teammate", "Opponent",   "OwnGoal",    "OppGoal",  "OwnGoalLine",
    "OppGoalLine", "LeftLine", "RightLine", "MidLine", "Corner",   "FlagPost",
    "CenterMark",  "CoachChair", "Obstacle", "VirtualPoint", "Unknown"};
constexpr std::array<const char*, static_cast<int>(RefereeCommand::Count)> kRefereeNames{
    "Stop",           "Start",          "Halt",           "Ready",           "FirstHalf",
    "HalfTime",       "SecondHalf",     "EndGame",        "Cancel",          "GoalMagenta",
    "GoalCyan",       "SubGoalMagenta", "SubGoalCyan",    "Restart",         "KickOffMagenta",
    "KickOffCyan",    "FreeKickMagenta", "FreeKickCyan",  "GoalKickMagenta", "GoalKickCyan",
    "ThrowinMagenta", "ThrowinCyan",    "CornerMagenta",  "CornerCyan",      "PenaltyMagenta",
    "PenaltyCyan",    "DroppedBall",    "Dummy"};
constexpr std::array<const char*, kTeamColorCount> kColorNames{"Magenta", "Cyan"};
constexpr std::array<const char*, kPlayStateCount> kPlayNames{"Halted", "Stopped", "Running", "Ended"};
constexpr std::array<const char*, kSetPieceCount> kSetPieceNames{"None",   "KickOff", "FreeKick", "GoalKick",
                                                    "ThrowIn", "Corner", "Penalty",  "DroppedBall"};
constexpr std::array<const char*, kSetPieceSideCount> kSideNames{"None", "Ours", "Theirs"};
constexpr std::array<const char*, kHalfCount> kHalfNames{"PreGame", "First", "HalfTime", "Second", "Over"};
constexpr std::array<const char*, kBallOwnerCount> kOwnerNames{"Me", "Teammate", "Opponent", "Invisible", "Free"};
constexpr std::array<const char*, kFuzzyClassCount> kFuzzyNames{
    "Close", "TooNear", "SoNear", "Near", "Middle", "SoFar", "Far", "TooFar", "Infinite"};
constexpr std::array<const char*, kObjectSourceCount> kSourceNames{"None", "Vision", "Predicted", "Intranet", "Coach", "Tree"};
constexpr std::array<const char*, kTrackSourceCount> kTrackNames{"None", "Measured", "Replaced", "Predicted"};
constexpr std::array<const char*, kRoleCount> kRoleNames{"Player", "Goalie"};
constexpr std::array<const char*, kLocalizationCount> kLocalizationNames{"arpl", "two-flag", "trilateration", "particle-filter"};
constexpr std::array<const char*, kVectorTypeCount> kVectorNames{"move", "kick"};
constexpr std::array<const char*, kAtomicDecisionCount> kAtomicNames{"Move", "MoveNKick", "MoveNHandleOn",
                                                                     "Stop", "Rotate",    "Kick"};
constexpr std::array<const char*, kPsiReasonCount> kPsiNames{"AtomicMovesOnly", "BallNotHeld", "MoveDominates",
                                                             "ConeBlocked",     "Aiming",      "KickChosen",
                                                             "Stopped",         "LobChosen",   "TowardOwnGoal",
                                                             "Clearance",       "ClearedWide", "LearnedMove",
                                                             "KickedIntoCone"};
constexpr std::array<const char*, kLayerCount> kLayerNames{"Gate", "Transfer", "Predict", "WorldModel", "Decision"};
constexpr std::array<const char*, kChannelCount> kChannelNames{"None", "Vision", "Encoders", "Referee",
                                                   "Intranet", "Motors", "Kicker"};
constexpr std::array<const char*, kFaultKindCount> kFaultNames{"NotANumber",      "Infinite",        "OutOfRange",
                                                  "ImpossibleJump",  "PredictionDiscrepancy",
                                                  "CorruptDatagram", "CorruptCommand",  "Overflow",
                                                  "Exception",       "MissedHeartbeat", "OutOfSequence"};

static_assert(every_value_named(kKindNames), "kKindNames: an enum value has no name");
static_assert(every_value_named(kRefereeNames), "kRefereeNames: an enum value has no name");
static_assert(every_value_named(kColorNames), "kColorNames: an enum value has no name");
static_assert(every_value_named(kPlayNames), "kPlayNames: an enum value has no name");
static_assert(every_value_named(kSetPieceNames), "kSetPieceNames: an enum value has no name");
static_assert(every_value_named(kSideNames), "kSideNames: an enum value has no name");
static_assert(every_value_named(kHalfNames), "kHalfNames: an enum value has no name");
static_assert(every_value_named(kOwnerNames), "kOwnerNames: an enum value has no name");
static_assert(every_value_named(kFuzzyNames), "kFuzzyNames: an enum value has no name");
static_assert(every_value_named(kSourceNames), "kSourceNames: an enum value has no name");
static_assert(every_value_named(kTrackNames), "kTrackNames: an enum value has no name");
static_assert(every_value_named(kRoleNames), "kRoleNames: an enum value has no name");
static_assert(every_value_named(kLocalizationNames), "kLocalizationNames: an enum value has no name");
static_assert(every_value_named(kVectorNames), "kVectorNames: an enum value has no name");
static_assert(every_value_named(kAtomicNames), "kAtomicNames: an enum value has no name");
static_assert(every_value_named(kPsiNames), "kPsiNames: an enum value has no name");
static_assert(every_value_named(kLayerNames), "kLayerNames: an enum value has no name");
static_assert(every_value_named(kChannelNames), "kChannelNames: an enum value has no name");
static_assert(every_value_named(kFaultNames), "kFaultNames: an enum value has no name");

}  // namespace

bool is_vision_id(std::int16_t raw) {
  for (const auto& [v, n] : kVisionNames)
    if (static_cast<std::int16_t>(v) == raw) return true;
  return false;
}

const char* to_string(VisionId id) {
  for (const auto& [v, n] : kVisionNames)
    if (v == id) return n;
  return "?";
}
const char* to_string(ObjectKind v) { return lookup(kKindNames, v); }
const char* to_string(RefereeCommand v) { return lookup(kRefereeNames, v); }
const char* to_string(TeamColor v) { return lookup(kColorNames, v); }
const char* to_string(PlayState v) { return lookup(kPlayNames, v); }
const char* to_string(SetPiece v) { return lookup(kSetPieceNames, v); }
const char* to_string(SetPieceSide v) { return lookup(kSideNames, v); }
const char* to_string(Half v) { return lookup(kHalfNames, v); }
const char* to_string(BallOwner v) { return lookup(kOwnerNames, v); }
const char* to_string(FuzzyDistance v) { return lookup(kFuzzyNames, v); }
const char* to_string(ObjectSource v) { return lookup(kSourceNames, v); }
const char* to_string(TrackSource v) { return lookup(kTrackNames, v); }
const char* to_string(Role v) { return lookup(kRoleNames, v); }
const char* to_string(Localization v) { return lookup(kLocalizationNames, v); }
const char* to_string(VectorType v) { return lookup(kVectorNames, v); }
const char* to_string(AtomicDecision v) { return lookup(kAtomicNames, v); }
const char* to_string(PsiReason v) { return lookup(kPsiNames, v); }
const char* to_string(LayerId v) { return lookup(kLayerNames, v); }
const char* to_string(Channel v) { return lookup(kChannelNames, v); }
const char* to_string(FaultKind v) { return lookup(kFaultNames, v); }

template <> std::optional<ObjectKind> from_string(std::string_view n) { return reverse<ObjectKind>(kKindNames, n); }
template <> std::optional<RefereeCommand> from_string(std::string_view n) { return reverse<RefereeCommand>(kRefereeNames, n); }
template <> std::optional<TeamColor> from_string(std::string_view n) { return reverse<TeamColor>(kColorNames, n); }
template <> std::optional<PlayState> from_string(std::string_view n) { return reverse<PlayState>(kPlayNames, n); }
template <> std::optional<SetPiece> from_string(std::string_view n) { return reverse<SetPiece>(kSetPieceNames, n); }
template <> std::optional<SetPieceSide> from_string(std::string_view n) { return reverse<SetPieceSide>(kSideNames, n); }
template <> std::optional<BallOwner> from_string(std::string_view n) { return reverse<BallOwner>(kOwnerNames, n); }
template <> std::optional<FuzzyDistance> from_string(std::string_view n) { return reverse<FuzzyDistance>(kFuzzyNames, n); }
template <> std::optional<Role> from_string(std::string_view n) { return reverse<Role>(kRoleNames, n); }
template <> std::optional<Localization> from_string(std::string_view n) { return reverse<Localization>(kLocalizationNames, n); }
template <> std::optional<VectorType> from_string(std::string_view n) { return reverse<VectorType>(kVectorNames, n); }
template <> std::optional<AtomicDecision> from_string(std::string_view n) { return reverse<AtomicDecision>(kAtomicNames, n); }
template <> std::optional<LayerId> from_string(std::string_view n) { return reverse<LayerId>(kLayerNames, n); }
template <> std::optional<Channel> from_string(std::string_view n) { return reverse<Channel>(kChannelNames, n); }

std::optional<VisionId> vision_id_from_text(std::string_view text) {
  for (const auto& [v, n] : kVisionNames)
    if (text == n) return v;
  const std::string s(text);
  char* end = nullptr;
  const long number = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() || *end != '\0') return std::nullopt;
  for (const auto& [v, n] : kVisionNames)
    if (static_cast<long>(v) == number) return v;
  return std::nullopt;
}

std::string slot_name(int slot) {
  const ObjectKind kind = kind_of_slot(slot);
  std::string name = to_string(kind);
  if (slot_count(kind) > 1) name += "[" + std::to_string(index_in_kind(slot)) + "]";
  return name;
}

}  // namespace coulomb
