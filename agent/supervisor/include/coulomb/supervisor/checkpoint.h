#pragma once
// The agent's "last recorded state" (thesis §2): what a restarted stack resumes from —
// the referee's game state, what the coach last said, the ball's last estimate and the last
// decision. Stored crash-safely (temp file + fsync + rename) as versioned text with a checksum.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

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

// Keeps the newest checkpoint in memory and, when a path is given, on disk. The file is written
// by a thread of its own: a write ends in two fsyncs, whose time the disk decides (here, idle:
// 0.6 ms median, 1.8 ms worst of 200; more on a busy disk or a worn card), and a robot's
// 30 Hz cycle must not wait for its disk. A save while one is being written replaces
// the one still waiting; a robot killed during a write keeps the file before it (the write is
// atomic, coulomb/core/atomic_write.h).
class CheckpointStore {
 public:
  explicit CheckpointStore(std::string path = "");
  ~CheckpointStore();  // the newest checkpoint is on disk before it goes
  CheckpointStore(const CheckpointStore&) = delete;
  CheckpointStore& operator=(const CheckpointStore&) = delete;

  // Throws std::runtime_error with the reason when an earlier write failed (each failure once).
  void save(const AgentCheckpoint& checkpoint);
  // Waits until the newest checkpoint saved is on disk; throws when its write failed.
  void flush();
  // The newest checkpoint: from memory, else from the file (e.g. after a process restart).
  std::optional<AgentCheckpoint> load(std::string* error = nullptr) const;
  const std::string& path() const { return path_; }
  // A branched match: the newest checkpoint of `other`, in memory. Stores that write to disk
  // are not branched (two stacks would share one file): std::logic_error.
  void continue_from(const CheckpointStore& other);

 private:
  void write_in_background();
  void throw_failure();  // under mutex_

  std::string path_;
  std::optional<AgentCheckpoint> latest_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::string> waiting_;  // encoded, not yet being written
  bool writing_{false}, stopping_{false};
  std::string failure_;  // the last write's error, until reported
  std::thread writer_;
};

}  // namespace coulomb
