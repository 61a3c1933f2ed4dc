#include "coulomb/learning/learner_state.h"

#include <gtest/gtest.h>

#include <limits>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

// The error's text, which starts with "FILE:LINE:".
std::string error_of(const LearnerState& s, const std::string& key, long expected = -1) {
  try {
    s.get(key, expected);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(LearnerState, EveryNumberReadsBackBitForBit) {
  LearnerState s;
  s.put("theta", {0.1, -2.5e-7, std::numeric_limits<double>::denorm_min(), 1e300});
  std::mt19937_64 rng(42);
  rng.discard(7);
  s.put("rng", rng);
  const LearnerState back = LearnerState::parse(s.text(), "state.txt");
  EXPECT_EQ(back.get("theta", 4), s.get("theta", 4));
  std::mt19937_64 restored;
  back.get("rng", restored);
  EXPECT_EQ(restored, rng);
  EXPECT_EQ(back.text(), s.text());
}

TEST(LearnerState, ABadEntryIsReportedAtItsOwnLine) {
  const LearnerState s = LearnerState::parse("a 1 2\nb 0x10\nc 1e-400\nd 1 nan\ne 1 2 3\n", "state.txt");
  EXPECT_EQ(s.get("a", 2), (std::vector<double>{1, 2}));
  EXPECT_EQ(error_of(s, "b").rfind("state.txt:2:", 0), 0u) << error_of(s, "b");  // hexadecimal
  EXPECT_EQ(error_of(s, "c").rfind("state.txt:3:", 0), 0u) << error_of(s, "c");  // underflow
  EXPECT_EQ(error_of(s, "d").rfind("state.txt:4:", 0), 0u) << error_of(s, "d");  // not finite
  EXPECT_EQ(error_of(s, "e", 2).rfind("state.txt:5:", 0), 0u) << error_of(s, "e", 2);  // wrong length
  // A missing entry is reported after the last line, where it would have been.
  EXPECT_EQ(error_of(s, "f").rfind("state.txt:6:", 0), 0u) << error_of(s, "f");
}

TEST(LearnerState, ARepeatedOrKeylessLineIsRefusedWhereItStands) {
  for (const auto& [text, line] : std::vector<std::pair<std::string, int>>{{"a 1\na 2\n", 2}, {"a 1\n\n b 2\n", 3}}) {
    try {
      LearnerState::parse(text, "state.txt");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("state.txt:" + std::to_string(line) + ":", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace coulomb
