#pragma once
// The one place that spells every protocol enum: XML files, snapshots, JSON and logs all use
// these names, so a file written by one tool is read by every other.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "coulomb/protocol/arpl_world.h"
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/fault_report.h"
#include "coulomb/protocol/localization.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/protocol/object_kind.h"
#include "coulomb/protocol/prediction.h"
#include "coulomb/protocol/referee.h"
#include "coulomb/protocol/vision_object.h"

namespace coulomb {

const char* to_string(VisionId id);
const char* to_string(ObjectKind kind);
const char* to_string(RefereeCommand command);
const char* to_string(TeamColor color);
const char* to_string(PlayState state);
const char* to_string(SetPiece piece);
const char* to_string(SetPieceSide side);
const char* to_string(Half half);
const char* to_string(BallOwner owner);
const char* to_string(FuzzyDistance fuzzy);
const char* to_string(ObjectSource source);
const char* to_string(TrackSource source);
const char* to_string(Role role);
const char* to_string(Localization localization);
const char* to_string(VectorType type);
const char* to_string(AtomicDecision atomic);
const char* to_string(PsiReason reason);
const char* to_string(LayerId layer);
const char* to_string(Channel channel);
const char* to_string(FaultKind kind);

// Parses a name as spelt by to_string; nullopt for anything else.
template <typename E>
std::optional<E> from_string(std::string_view name);

// True when `raw` is the number of a VisionTunnel id (program 5.5), as a wire may carry it.
bool is_vision_id(std::int16_t raw);

// VisionTunnel ids may be given by name ("Ball") or by the thesis's number ("100").
std::optional<VisionId> vision_id_from_text(std::string_view text);

// "Opponent[2]" for slot names in traces; the index is omitted for single-slot kinds.
std::string slot_name(int slot);

}  // namespace coulomb
