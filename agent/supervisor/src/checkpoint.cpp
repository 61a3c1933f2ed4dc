#include "coulomb/supervisor/checkpoint.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "coulomb/core/atomic_write.h"
#include "coulomb/core/number_text.h"

namespace coulomb {
namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace

bool AgentCheckpoint::operator==(const AgentCheckpoint& o) const {
  return encode_checkpoint(*this) == encode_checkpoint(o);
}

std::string encode_checkpoint(const AgentCheckpoint& c) {
  std::ostringstream body;
  body << "coulomb-checkpoint " << kCheckpointFormatVersion << "\n";
  body << "cycle " << c.cycle << "\n";
  body << "stamp_us " << c.stamp.micros << "\n";
  body << "game " << int(c.game.last_command) << " " << int(c.game.play) << " " << int(c.game.set_piece) << " "
       << int(c.game.side) << " " << int(c.game.half) << " " << c.game.goals_for << " " << c.game.goals_against << " "
       << c.game.relayed_session << " " << c.game.relayed_serial << "\n";
  body << "coach_strategy " << int(c.coach_strategy) << "\n";
  body << "bravity " << exact_number_text(c.bravity.move) << " " << exact_number_text(c.bravity.kick) << "\n";
  body << "virtual_point " << int(c.virtual_point.active) << " " << exact_number_text(c.virtual_point.point.distance) << " "
       << exact_number_text(c.virtual_point.point.angle) << "\n";
  body << "ball " << int(c.ball_known) << " " << exact_number_text(c.ball.distance) << " " << exact_number_text(c.ball.angle) << "\n";
  body << "decision " << c.strategy << " " << c.local << " " << int(c.atomic) << "\n";
  const std::string text = body.str();
  char sum[40];
  std::snprintf(sum, sizeof sum, "checksum %016" PRIx64 "\n", fnv1a(text));
  return text + sum;
}

std::optional<AgentCheckpoint> decode_checkpoint(const std::string& text, std::string* error) {
  auto refuse = [&](const std::string& why) -> std::optional<AgentCheckpoint> {
    if (error != nullptr) *error = why;
    return std::nullopt;
  };
  const auto pos = text.rfind("checksum ");
  if (pos == std::string::npos) return refuse("no checksum line");
  const std::string body = text.substr(0, pos);
  char expected[40];
  std::snprintf(expected, sizeof expected, "checksum %016" PRIx64 "\n", fnv1a(body));
  if (text.substr(pos) != expected) return refuse("checksum mismatch");

  std::map<std::string, std::string> fields;
  std::istringstream in(body);
  std::string line;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space == std::string::npos) return refuse("malformed line '" + line + "'");
    fields[line.substr(0, space)] = line.substr(space + 1);
  }
  const std::string version = fields["coulomb-checkpoint"];
  if (version != std::to_string(kCheckpointFormatVersion) && version != "1")
    return refuse("unsupported checkpoint version '" + fields["coulomb-checkpoint"] + "'");
  for (const char* key : {"cycle", "stamp_us", "game", "coach_strategy", "bravity", "virtual_point", "ball", "decision"})
    if (!fields.count(key)) return refuse(std::string("missing field '") + key + "'");

  AgentCheckpoint c;
  int cmd = -1, play = -1, piece = -1, side = -1, half = -1, coach = -1, vp_active = 0, ball_known = 0, atomic = -1;
  std::istringstream(fields["cycle"]) >> c.cycle;
  std::istringstream(fields["stamp_us"]) >> c.stamp.micros;
  {
    // Exactly its numbers: version 1 had no relayed session and serial (none applied yet).
    std::istringstream game(fields["game"]);
    game >> cmd >> play >> piece >> side >> half >> c.game.goals_for >> c.game.goals_against;
    if (version != "1") game >> c.game.relayed_session >> c.game.relayed_serial;
    std::string rest;
    if (game.fail() || game >> rest) return refuse("field 'game' does not hold its " + std::string(version == "1" ? "7" : "9") + " numbers");
  }
  std::istringstream(fields["coach_strategy"]) >> coach;
  std::istringstream(fields["bravity"]) >> c.bravity.move >> c.bravity.kick;
  std::istringstream(fields["virtual_point"]) >> vp_active >> c.virtual_point.point.distance >> c.virtual_point.point.angle;
  std::istringstream(fields["ball"]) >> ball_known >> c.ball.distance >> c.ball.angle;
  std::istringstream(fields["decision"]) >> c.strategy >> c.local >> atomic;
  for (const char* key : {"cycle", "stamp_us", "game", "coach_strategy", "bravity", "virtual_point", "ball", "decision"}) {
    std::istringstream probe(fields[key]);
    std::string token;
    while (probe >> token)
      if (token.find_first_not_of("0123456789+-.eE") != std::string::npos && token != "inf" && token != "nan")
        return refuse(std::string("field '") + key + "' is not numeric");
  }
  if (cmd < 0 || cmd >= static_cast<int>(RefereeCommand::Count) || play < 0 || play >= kPlayStateCount ||
      piece < 0 || piece >= kSetPieceCount || side < 0 || side >= kSetPieceSideCount ||
      half < 0 || half >= kHalfCount || c.game.relayed_serial < -1 || c.game.relayed_serial > 65535 || coach < 0 || coach > 255 || atomic < 0 ||
      atomic >= kAtomicDecisionCount)
    return refuse("a field is out of range");
  c.game.last_command = static_cast<RefereeCommand>(cmd);
  c.game.play = static_cast<PlayState>(play);
  c.game.set_piece = static_cast<SetPiece>(piece);
  c.game.side = static_cast<SetPieceSide>(side);
  c.game.half = static_cast<Half>(half);
  c.coach_strategy = static_cast<std::uint8_t>(coach);
  c.virtual_point.active = vp_active != 0;
  c.ball_known = ball_known != 0;
  c.atomic = static_cast<AtomicDecision>(atomic);
  return c;
}

CheckpointStore::CheckpointStore(std::string path) : path_(std::move(path)) {
  if (!path_.empty()) writer_ = std::thread([this] { write_in_background(); });
}

CheckpointStore::~CheckpointStore() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  writer_.join();  // it writes what is waiting first
}

void CheckpointStore::throw_failure() {
  if (failure_.empty()) return;
  const std::string why = std::move(failure_);
  failure_.clear();
  throw std::runtime_error(why);
}

void CheckpointStore::save(const AgentCheckpoint& checkpoint) {
  latest_ = checkpoint;
  if (path_.empty()) return;
  std::string text = encode_checkpoint(checkpoint);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    waiting_ = std::move(text);
    throw_failure();
  }
  changed_.notify_all();
}

void CheckpointStore::flush() {
  if (path_.empty()) return;
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return !waiting_ && !writing_; });
  throw_failure();
}

void CheckpointStore::write_in_background() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return waiting_ || stopping_; });
    if (!waiting_) return;  // stopping, and nothing left to write
    std::string text = std::move(*waiting_);
    waiting_.reset();
    writing_ = true;
    lock.unlock();
    std::string error;
    try {
      write_file_atomically(path_, text);
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();
    writing_ = false;
    failure_ = error;  // a later write that succeeded makes an earlier failure moot
    changed_.notify_all();
  }
}

void CheckpointStore::continue_from(const CheckpointStore& other) {
  if (!path_.empty() || !other.path_.empty())
    throw std::logic_error("a checkpoint store that writes to disk cannot be branched: " + (path_.empty() ? other.path_ : path_));
  latest_ = other.latest_;
}

std::optional<AgentCheckpoint> CheckpointStore::load(std::string* error) const {
  if (latest_) return latest_;
  if (path_.empty()) {
    if (error != nullptr) *error = "no checkpoint taken yet";
    return std::nullopt;
  }
  std::ifstream in(path_, std::ios::binary);
  if (!in) {
    if (error != nullptr) *error = "cannot open " + path_;
    return std::nullopt;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return decode_checkpoint(buffer.str(), error);
}

}  // namespace coulomb
