#include "coulomb/supervisor/checkpoint.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace coulomb {
namespace {

// The file's last line: FNV-1a (64 bits) of everything before it, in hex.
std::string checksum_line(const std::string& body) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : body) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char line[40];
  std::snprintf(line, sizeof line, "checksum %016llx\n", static_cast<unsigned long long>(h));
  return line;
}

AgentCheckpoint sample() {
  AgentCheckpoint c;
  c.cycle = 1234;
  c.stamp = Stamp::from_seconds(41.1);
  c.game.play = PlayState::Running;
  c.game.half = Half::Second;
  c.game.goals_for = 2;
  c.game.goals_against = 3;
  c.game.last_command = RefereeCommand::Start;
  c.game.relayed_session = 4000000000u;
  c.game.relayed_serial = 65535;
  c.coach_strategy = 4;
  c.bravity = {1.25, 0.1 + 0.2};  // not exactly representable: must survive the round trip
  c.virtual_point = {true, {2.5, -100.0}};
  c.ball_known = true;
  c.ball = {3.3, 12.5};
  c.strategy = 2;
  c.local = 7;
  c.atomic = AtomicDecision::MoveNKick;
  return c;
}

TEST(Checkpoint, EncodesAndDecodesExactly) {
  const auto back = decode_checkpoint(encode_checkpoint(sample()));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, sample());
  EXPECT_EQ(back->bravity.kick, 0.1 + 0.2);
}

TEST(Checkpoint, RefusesATamperedOrTruncatedFile) {
  const std::string text = encode_checkpoint(sample());
  std::string why;
  std::string tampered = text;
  tampered[text.find("1234")] = '9';
  EXPECT_FALSE(decode_checkpoint(tampered, &why).has_value());
  EXPECT_EQ(why, "checksum mismatch");
  EXPECT_FALSE(decode_checkpoint(text.substr(0, text.size() / 2), &why).has_value());
  EXPECT_FALSE(decode_checkpoint("", &why).has_value());
}

TEST(Checkpoint, AVersion1FileIsReadWithNoRelayedCommandApplied) {
  // A robot updated across the format change resumes from the checkpoint its old build wrote.
  std::string body = encode_checkpoint(sample());
  body = body.substr(0, body.rfind("checksum "));
  body.replace(body.find("coulomb-checkpoint 2"), 20, "coulomb-checkpoint 1");
  body.replace(body.find(" 4000000000 65535\n"), 18, "\n");
  const std::string v1 = body + checksum_line(body);
  const auto back = decode_checkpoint(v1);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->game.relayed_serial, -1);
  EXPECT_EQ(back->game.goals_against, 3);
}

TEST(Checkpoint, AGameLineWithTooFewOrTooManyNumbersIsRefused) {
  std::string body = encode_checkpoint(sample());
  body = body.substr(0, body.rfind("checksum "));
  const std::string line = "4000000000 65535\n";
  for (const std::string& instead : {std::string("65535\n"), std::string("4000000000 65535 1\n"), std::string("4000000000 x\n")}) {
    std::string bad = body;
    bad.replace(bad.find(line), line.size(), instead);
    std::string why;
    EXPECT_FALSE(decode_checkpoint(bad + checksum_line(bad), &why).has_value()) << instead;
    EXPECT_NE(why.find("game"), std::string::npos) << why;
  }
}

TEST(CheckpointStore, WritesInTheBackgroundAndFlushWaitsForTheNewest) {
  const auto dir = std::filesystem::temp_directory_path() / ("coulomb-ckpt-bg-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "agent.ckpt").string();
  CheckpointStore store(path);
  AgentCheckpoint c = sample();
  for (int i = 0; i < 50; ++i) {  // a burst: the writer may skip to the newest
    c.cycle = i;
    store.save(c);
  }
  EXPECT_EQ(store.load()->cycle, 49);  // from memory at once
  store.flush();
  const auto on_disk = CheckpointStore(path).load();
  ASSERT_TRUE(on_disk.has_value());
  EXPECT_EQ(on_disk->cycle, 49);
  std::filesystem::remove_all(dir);
}

TEST(CheckpointStore, AWriteThatFailedIsReportedByTheNextSaveOrFlush) {
  CheckpointStore store("/nonexistent-folder-coulomb/agent.ckpt");
  store.save(sample());
  EXPECT_THROW(store.flush(), std::runtime_error);
  store.save(sample());  // failed again, in the background
  try {
    store.flush();
    ADD_FAILURE() << "the second failed write was not reported";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nonexistent-folder-coulomb"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(store.flush());  // each failure once
  EXPECT_TRUE(store.load().has_value());  // the checkpoint is still taken, in memory
}

TEST(CheckpointStore, WritesCrashSafelyAndReloadsFromDisk) {
  const auto dir = std::filesystem::temp_directory_path() / ("coulomb-ckpt-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "agent.ckpt").string();
  {
    CheckpointStore store(path);
    store.save(sample());
  }
  // Only the final file is left: no temp file beside it.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
  const CheckpointStore fresh(path);  // a new process: nothing in memory
  const auto loaded = fresh.load();
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(*loaded, sample());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coulomb
