#include "coulomb/gate/refbox_wire.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace coulomb {
namespace {

const std::string kOurs = "224.16.32.74";

RefboxMessage parsed(const std::string& text) {
  RefboxParseError error = RefboxParseError::None;
  const auto m = parse_refbox_message(text, error);
  EXPECT_TRUE(m.has_value()) << text;
  return m.value_or(RefboxMessage{});
}

RefboxParseError refused(const std::string& text) {
  RefboxParseError error = RefboxParseError::None;
  EXPECT_FALSE(parse_refbox_message(text, error).has_value()) << text;
  return error;
}

TEST(RefboxWire, EveryCommandOfTheBoxIsReadByItsName) {
  for (int i = 0; i < kRefboxCommandCount; ++i) {
    const auto c = static_cast<RefboxCommand>(i);
    const RefboxMessage m = parsed(std::string("{\"command\":\"") + refbox_command_name(c) + "\",\"targetTeam\":\"\"}");
    EXPECT_EQ(m.command, c) << refbox_command_name(c);
  }
  const RefboxMessage m = parsed(R"({"command":"KICKOFF","targetTeam":"224.16.32.74","robotID":2})");
  EXPECT_EQ(m.command, RefboxCommand::KickOff);
  EXPECT_EQ(m.target_team, kOurs);
  EXPECT_EQ(m.robot_id, 2);
}

TEST(RefboxWire, TeamCommandsNameTheirTeamByAddress) {
  RefboxMessage kickoff = parsed(R"({"command":"KICKOFF","targetTeam":"224.16.32.74"})");
  EXPECT_EQ(to_referee_command(kickoff, TeamColor::Cyan, kOurs), RefereeCommand::KickOffCyan);
  EXPECT_EQ(to_referee_command(kickoff, TeamColor::Magenta, kOurs), RefereeCommand::KickOffMagenta);
  EXPECT_EQ(to_referee_command(kickoff, TeamColor::Cyan, "224.16.32.99"), RefereeCommand::KickOffMagenta);
  RefboxMessage goal = parsed(R"({"command":"GOAL","targetTeam":"224.16.32.99"})");
  EXPECT_EQ(to_referee_command(goal, TeamColor::Magenta, kOurs), RefereeCommand::GoalCyan);
  EXPECT_EQ(to_referee_command(parsed(R"({"command":"DROP_BALL"})"), TeamColor::Magenta, kOurs), RefereeCommand::DroppedBall);
  EXPECT_EQ(to_referee_command(parsed(R"({"command":"PARK"})"), TeamColor::Magenta, kOurs), RefereeCommand::Halt);
  EXPECT_EQ(to_referee_command(parsed(R"({"command":"SECOND_HALF_OVERTIME"})"), TeamColor::Magenta, kOurs),
            RefereeCommand::SecondHalf);
  EXPECT_FALSE(to_referee_command(parsed(R"({"command":"YELLOW_CARD","targetTeam":"224.16.32.74"})"), TeamColor::Magenta,
                                  kOurs).has_value());
}

TEST(RefboxWire, TheBoxsMessageForACommandIsReadAsThatCommandByBothTeams) {
  const std::string magenta = "224.16.32.74", cyan = "224.16.32.75";
  int carried = 0;
  for (int i = 0; i < static_cast<int>(RefereeCommand::Count); ++i) {
    const auto c = static_cast<RefereeCommand>(i);
    const std::optional<RefboxMessage> m = to_refbox_message(c, magenta, cyan);
    if (!m) {
      EXPECT_TRUE(c == RefereeCommand::Ready || c == RefereeCommand::Cancel || c == RefereeCommand::Dummy) << i;
      continue;
    }
    ++carried;
    std::string text = encode_refbox_message(*m);
    ASSERT_EQ(text.back(), '\0');
    text.pop_back();
    const RefboxMessage read = parsed(text);
    EXPECT_EQ(to_referee_command(read, TeamColor::Magenta, magenta), c) << text;
    EXPECT_EQ(to_referee_command(read, TeamColor::Cyan, cyan), c) << text;
  }
  EXPECT_EQ(carried, static_cast<int>(RefereeCommand::Count) - 3);
  RefboxMessage kickoff;
  kickoff.command = RefboxCommand::KickOff;
  kickoff.target_team = magenta;
  kickoff.robot_id = 2;
  EXPECT_EQ(encode_refbox_message(kickoff), std::string(R"({"command":"KICKOFF","robotID":2,"targetTeam":"224.16.32.74"})") + '\0');
}

TEST(RefboxWire, AnythingElseIsRefusedWithItsReason) {
  EXPECT_EQ(refused("not json"), RefboxParseError::NotJson);
  EXPECT_EQ(refused("[1,2]"), RefboxParseError::NotJson);
  EXPECT_EQ(refused(R"({"targetTeam":""})"), RefboxParseError::NoCommand);
  EXPECT_EQ(refused(R"({"command":7})"), RefboxParseError::NoCommand);
  EXPECT_EQ(refused(R"({"command":"DANCE"})"), RefboxParseError::UnknownCommand);
  EXPECT_EQ(refused(R"({"command":"START","robotID":-1})"), RefboxParseError::BadField);
  EXPECT_EQ(refused(R"({"command":"START","robotID":"2"})"), RefboxParseError::BadField);
  EXPECT_EQ(refused(R"({"command":"START","targetTeam":5})"), RefboxParseError::BadField);
  EXPECT_EQ(refused(std::string(2000, '[')), RefboxParseError::NotJson);  // deep nesting: refused, no crash
}

TEST(RefboxWire, TheFramerReassemblesMessagesFromAnyCutOfTheStream) {
  const std::string stream = std::string(R"({"command":"STOP"})") + '\0' + R"({"command":"START"})" + '\0';
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    RefboxFramer f;
    std::vector<std::string> out;
    f.feed(stream.data(), cut, out);
    f.feed(stream.data() + cut, stream.size() - cut, out);
    ASSERT_EQ(out.size(), 2u) << "cut at " << cut;
    EXPECT_EQ(out[0], R"({"command":"STOP"})");
    EXPECT_EQ(out[1], R"({"command":"START"})");
  }
  RefboxFramer bytewise;
  std::vector<std::string> out;
  for (char c : stream) bytewise.feed(&c, 1, out);
  EXPECT_EQ(out.size(), 2u);
}

TEST(RefboxWire, AMessageOverTheBoundWithoutItsTerminatorIsDroppedWhole) {
  RefboxFramer f;
  std::vector<std::string> out;
  const std::string huge(kMaxRefboxMessage + 10, 'x');
  f.feed(huge.data(), huge.size() / 2, out);
  f.feed(huge.data() + huge.size() / 2, huge.size() - huge.size() / 2, out);
  const std::string rest = std::string("tail of the same message") + '\0' + R"({"command":"STOP"})" + '\0';
  f.feed(rest.data(), rest.size(), out);
  ASSERT_EQ(out.size(), 1u);  // neither the huge message nor its tail
  EXPECT_EQ(out[0], R"({"command":"STOP"})");
  EXPECT_EQ(f.take_oversize(), 1);
  EXPECT_EQ(f.take_oversize(), 0);
}

TEST(RefboxWire, TheWorldstateHasTheKeysTheBoxChecksAndOneTerminator) {
  RefboxWorldState w;
  w.age_ms = 12;
  w.team_name = "coulomb";
  w.intention = "attack";
  w.robots.push_back({2, 1.0, -2.0, 0.5, 0.1, 0.2, 0.3, true});
  w.balls.push_back({0.5, 0.5, 0.11, 1.0, 0.0, 0.0, 0.9});
  w.obstacles.push_back({3.0, 1.0, 0.0, 0.0, 0.25, 0.7});
  const std::string text = encode_worldstate(w);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\0');
  EXPECT_EQ(text.find('\0'), text.size() - 1);
  for (const char* key : {"\"type\":\"worldstate\"", "\"ageMs\":12", "\"teamName\":\"coulomb\"", "\"intention\":\"attack\"",
                          "\"robots\":[", "\"balls\":[", "\"obstacles\":["})
    EXPECT_NE(text.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace coulomb
