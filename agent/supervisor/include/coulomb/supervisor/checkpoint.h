#pragma once
// The agent's "last recorded state" (thesis §2): what a restarted stack resumes from —
// the referee's game state, what the coach last said, the ball's last estimate and the last
// decision. Stored crash-safely (temp file + fsync + rename) as versioned text with a checksum.
#include <optional>
#include <string>

#include "coulomb/core/stamp.h"
#include "coulomb/protocol/datagrams.h"
#include "coulomb/protocol/motion_command.h"
#include "coulomb/protocol/object_kind.h"
#include "coulomb/protocol/referee.h"

namespace coulomb {

constexpr int kCheckpointFormatVersion = 2;  // 2: the game holds the last relayed referee session and serial; 1 is still read

struct AgentCheckpoint {
  std::int64_t cycle{0};
  Stamp stamp{};
  GameState game;
  std::uint8_t coach_strategy{0};
  BravityCoeffData bravity{};
  VirtualPointData virtual_point{};
  bool ball_known{false};
  Polar ball{};
  int strategy{0};
  int local{0};
  AtomicDecision atomic{AtomicDecision::Stop};

  bool operator==(const AgentCheckpoint& o) const;
};

std::string encode_checkpoint(const AgentCheckpoint& checkpoint);
// nullopt (with a reason) for a wrong version, a missing field or a checksum mismatch.
std::optional<AgentCheckpoint> decode_checkpoint(const std::string& text, std::string* error = nullptr);

// Keeps the newest checkpoint in memory and, when a path is given, on disk.
class CheckpointStore {
 public:
  explicit CheckpointStore(std::string path = "") : path_(std::move(path)) {}
  void save(const AgentCheckpoint& checkpoint);
  // The newest checkpoint: from memory, else from the file (e.g. after a process restart).
  std::optional<AgentCheckpoint> load(std::string* error = nullptr) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::optional<AgentCheckpoint> latest_;
};

}  // namespace coulomb
