#include "coulomb/env/play_frame.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace coulomb {
namespace {

PlayFrame sample() {
  PlayFrame f;
  f.t = 12.345678;
  f.ball = {1.23456, -2.5, 0.4321, 3.0001, -0.0004, 1.25};
  f.score = {2, 1};
  f.half = 2;
  f.playing = true;
  f.last_command = RefereeCommand::Start;
  f.issued.push_back(RefereeCommand::Stop);
  f.issued.push_back(RefereeCommand::FreeKickCyan);
  f.holder = 3;
  f.touch = 3;
  f.kicker = -1;
  f.contacts = (std::uint64_t{1} << pair_index(0, 9)) | (std::uint64_t{1} << pair_index(2, 7));
  RefereeCall c;
  c.foul = Foul::Pushing;
  c.offender = 2;
  c.victim = 7;
  c.x = 1.00049;
  c.y = -3.2;
  c.restart = SetPiece::FreeKick;
  c.impulse = 41.26;
  f.calls.push_back(c);
  for (int r = 0; r < kFrameRobots; ++r) f.robots[static_cast<std::size_t>(r)] = {0.1 * r + 1e-5, -0.2 * r, 0.3, 1.0 / 3, -2.0 / 7, 0.5};
  quantize(f);
  return f;
}

std::string to_json(const PlayFrame& f) {
  std::string line = "{";
  append_frame_json(f, line);
  line += ",\"robots\":[";
  for (int r = 0; r < kFrameRobots; ++r) {
    line += r ? ",{" : "{";
    append_robot_json(f.robots[static_cast<std::size_t>(r)], line);
    line += "}";
  }
  return line + "]}";
}

TEST(PlayFrame, WhatTheLogWritesReadsBackToTheSameFrame) {
  const PlayFrame f = sample();
  const std::string text = to_json(f);
  const PlayFrame back = parse_frame_json(nlohmann::json::parse(text));
  EXPECT_EQ(to_json(back), text);
  EXPECT_EQ(back.t, f.t);
  EXPECT_EQ(back.ball, f.ball);
  EXPECT_EQ(back.contacts, f.contacts);
  EXPECT_EQ(back.calls.size(), 1u);
  EXPECT_EQ(back.calls[0].victim, 7);
  EXPECT_EQ(back.robots[9].vy, f.robots[9].vy);
  EXPECT_EQ(back.issued.size(), 2u);
}

TEST(PlayFrame, AServedMatchsLostCommandsAndStationCyclesReadBack) {
  PlayFrame f = sample();
  EXPECT_EQ(to_json(f).find("lost"), std::string::npos);  // an in-process match's frame has neither
  f.lost = static_cast<std::uint16_t>((1u << 2) | (1u << 9));
  f.stations_lost = 2;  // Cyan's
  const std::string text = to_json(f);
  EXPECT_NE(text.find("\"lost\":[2,9]"), std::string::npos) << text;
  EXPECT_NE(text.find("\"stations_lost\":[1]"), std::string::npos) << text;
  const PlayFrame back = parse_frame_json(nlohmann::json::parse(text));
  EXPECT_EQ(back.lost, f.lost);
  EXPECT_EQ(back.stations_lost, 2);
  std::string bad = text;
  bad.replace(bad.find("\"stations_lost\":[1]"), 19, "\"stations_lost\":[2]");
  EXPECT_THROW(parse_frame_json(nlohmann::json::parse(bad)), std::invalid_argument);
}

TEST(PlayFrame, QuantisedValuesAreExactlyWhatTheirDecimalsReadBackAs) {
  for (double v : {0.1, 1.0005, -2.3456789, 1e-7, 123.4565})
    EXPECT_EQ(quantize(v, 1000.0), std::strtod(std::to_string(quantize(v, 1000.0)).c_str(), nullptr));
  EXPECT_EQ(quantize(std::numeric_limits<double>::quiet_NaN(), 1000.0), 0.0);
}

TEST(PlayFrame, MalformedRecordsAreRefused) {
  const std::string good = to_json(sample());
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return nlohmann::json::parse(t);
  };
  EXPECT_THROW(parse_frame_json(broken("\"holder\":3", "\"holder\":10")), std::invalid_argument);
  EXPECT_THROW(parse_frame_json(broken("\"foul\":\"Pushing\"", "\"foul\":\"Biting\"")), std::invalid_argument);
  EXPECT_THROW(parse_frame_json(broken("[0,9]", "[9,0]")), std::invalid_argument);
  EXPECT_THROW(parse_frame_json(broken("\"ball\":[", "\"ball\":[1,")), std::invalid_argument);
  EXPECT_ANY_THROW(parse_frame_json(broken("\"play\":1", "\"play\":\"yes\"")));
  EXPECT_ANY_THROW(parse_frame_json(nlohmann::json::parse("{\"t\":1}")));
}

}  // namespace
}  // namespace coulomb
