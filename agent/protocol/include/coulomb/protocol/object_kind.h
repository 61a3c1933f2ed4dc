#pragma once
// The world's standard object set and its fixed slot layout. Every per-object array in the
// protocol has kSlotCount entries, so messages are fixed-size values.
#include <array>
#include <cstdint>

namespace coulomb {

enum class ObjectKind : std::uint8_t {
  Ball,
  Teammate,
  Opponent,
  OwnGoal,
  OppGoal,
  OwnGoalLine,
  OppGoalLine,
  LeftLine,
  RightLine,
  MidLine,
  Corner,
  FlagPost,
  CenterMark,
  CoachChair,
  Obstacle,
  VirtualPoint,
  Unknown,
  Count
};
constexpr int kObjectKindCount = static_cast<int>(ObjectKind::Count);

constexpr std::array<int, kObjectKindCount> kSlotsPerKind = {
    1,   // Ball
    5,   // Teammate (MSL teams have 5 robots; a spare slot absorbs a misclassified blob)
    6,   // Opponent
    1,   // OwnGoal
    1,   // OppGoal
    1,   // OwnGoalLine
    1,   // OppGoalLine
    1,   // LeftLine
    1,   // RightLine
    1,   // MidLine
    4,   // Corner: own right, own left, opp right, opp left
    6,   // FlagPost: own left/centre/right, opp left/centre/right
    1,   // CenterMark
    1,   // CoachChair
    10,  // Obstacle
    1,   // VirtualPoint
    4,   // Unknown
};

// Slot lookups run in every layer's per-object loop: tables built at compile time.
constexpr std::array<int, kObjectKindCount + 1> kFirstSlot = [] {
  std::array<int, kObjectKindCount + 1> first{};
  for (int k = 0; k < kObjectKindCount; ++k) first[k + 1] = first[k] + kSlotsPerKind[k];
  return first;
}();
constexpr int first_slot(ObjectKind kind) { return kFirstSlot[static_cast<int>(kind)]; }
constexpr int slot_count(ObjectKind kind) { return kSlotsPerKind[static_cast<int>(kind)]; }
constexpr int kSlotCount = kFirstSlot[kObjectKindCount];
constexpr int slot_of(ObjectKind kind, int index) { return first_slot(kind) + index; }

constexpr std::array<ObjectKind, kSlotCount> kSlotKind = [] {
  std::array<ObjectKind, kSlotCount> kinds{};
  for (int k = 0; k < kObjectKindCount; ++k)
    for (int s = kFirstSlot[k]; s < kFirstSlot[k + 1]; ++s) kinds[s] = static_cast<ObjectKind>(k);
  return kinds;
}();
constexpr ObjectKind kind_of_slot(int slot) { return kSlotKind[slot]; }
constexpr int index_in_kind(int slot) { return slot - first_slot(kind_of_slot(slot)); }

// Lines act through their nearest point; everything else is a point object.
constexpr bool is_line(ObjectKind kind) {
  return kind == ObjectKind::OwnGoalLine || kind == ObjectKind::OppGoalLine || kind == ObjectKind::LeftLine ||
         kind == ObjectKind::RightLine || kind == ObjectKind::MidLine;
}

// Polar position relative to the agent: metres, degrees.
struct Polar {
  double distance{0.0};
  double angle{0.0};
};

}  // namespace coulomb
