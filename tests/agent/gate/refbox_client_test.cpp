#include "coulomb/gate/refbox_client.h"

#include <gtest/gtest.h>

#include "scripted_box.h"

#include <string>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace coulomb {
namespace {

std::string message(const std::string& command, const std::string& team = "") {
  return "{\"command\":\"" + command + "\",\"targetTeam\":\"" + team + "\"}" + std::string(1, '\0');
}

struct Link {
  explicit Link(std::uint16_t port) : client(RefboxClient::Config{{"127.0.0.1", port}, Stamp::from_seconds(0.5), Stamp::from_seconds(4.0)}) {}
  // Polls (the clock standing at `now`) until `count` messages arrived or a second passed.
  std::vector<RefboxMessage> receive(std::size_t count, Stamp now = Stamp{}) {
    std::vector<RefboxMessage> got;
    for (int k = 0; k < 1000 && got.size() < count; ++k) {
      client.poll(now, got);
      if (got.size() < count) ::usleep(1000);
    }
    return got;
  }
  void connect(ScriptedBox& box, Stamp now = Stamp{}) {
    std::vector<RefboxMessage> none;
    client.poll(now, none);
    ASSERT_TRUE(box.accept_station());
    for (int k = 0; k < 1000 && !client.connected(); ++k) {
      client.poll(now, none);
      ::usleep(1000);
    }
    ASSERT_TRUE(client.connected());
  }
  RefboxClient client;
};

TEST(RefboxClient, EveryCommandArrivesWhenTheBoxSendsThemAllAtOnce) {
  ScriptedBox box;
  Link link(box.port());
  link.connect(box);
  std::string all;
  for (int i = 0; i < kRefboxCommandCount; ++i) all += message(refbox_command_name(static_cast<RefboxCommand>(i)), "224.16.32.74");
  box.write(all);  // coalesced: one segment, 29 messages
  const auto got = link.receive(kRefboxCommandCount);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kRefboxCommandCount));
  for (int i = 0; i < kRefboxCommandCount; ++i) EXPECT_EQ(got[static_cast<std::size_t>(i)].command, static_cast<RefboxCommand>(i));
  EXPECT_EQ(link.client.stats().messages, kRefboxCommandCount);
}

TEST(RefboxClient, AMessageSplitAcrossSegmentsIsReassembled) {
  ScriptedBox box;
  Link link(box.port());
  link.connect(box);
  const std::string m = message("FREEKICK", "224.16.32.74");
  std::vector<RefboxMessage> got;
  for (char c : m) {
    box.write(std::string(1, c));
    ::usleep(200);
    link.client.poll(Stamp{}, got);
  }
  const auto rest = link.receive(got.empty() ? 1 : 0);
  got.insert(got.end(), rest.begin(), rest.end());
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command, RefboxCommand::FreeKick);
}

TEST(RefboxClient, OversizeMalformedAndUnknownMessagesAreCountedNeverDelivered) {
  ScriptedBox box;
  Link link(box.port());
  link.connect(box);
  box.write(std::string(kMaxRefboxMessage + 1, 'x'));
  box.write(std::string(1, '\0') + "garbage" + std::string(1, '\0') + message("DANCE") + message("STOP"));
  const auto got = link.receive(1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command, RefboxCommand::Stop);
  EXPECT_EQ(link.client.stats().oversize, 1);
  EXPECT_EQ(link.client.stats().not_json, 1);
  EXPECT_EQ(link.client.stats().unknown_commands, 1);
}

TEST(RefboxClient, TheWorldstateReachesTheBoxTerminated) {
  ScriptedBox box;
  Link link(box.port());
  link.connect(box);
  RefboxWorldState w;
  w.team_name = "coulomb";
  w.intention = "defend";
  link.client.send_worldstate(w);
  const std::string got = box.read_message();
  EXPECT_NE(got.find("\"type\":\"worldstate\""), std::string::npos) << got;
  EXPECT_NE(got.find("\"teamName\":\"coulomb\""), std::string::npos) << got;
  EXPECT_EQ(link.client.stats().worldstates_sent, 1);
}

TEST(RefboxClient, ADroppedLinkIsJoinedAgainAfterTheBackOff) {
  ScriptedBox box;
  Link link(box.port());
  link.connect(box);
  box.hang_up();
  std::vector<RefboxMessage> none;
  for (int k = 0; k < 1000 && link.client.connected(); ++k) {
    link.client.poll(Stamp::from_seconds(10.0), none);
    ::usleep(1000);
  }
  ASSERT_FALSE(link.client.connected());
  EXPECT_EQ(link.client.stats().disconnects, 1);
  // Not before the back-off (0.5 s after the drop) ...
  link.client.poll(Stamp::from_seconds(10.2), none);
  EXPECT_FALSE(box.station_waiting());
  link.client.send_worldstate(RefboxWorldState{});
  EXPECT_EQ(link.client.stats().worldstates_dropped, 1);  // nothing to send it on
  // ... and after it, the box gets the station back, and its commands flow again.
  link.connect(box, Stamp::from_seconds(10.6));
  EXPECT_EQ(link.client.stats().connects, 2);
  box.write(message("START"));
  const auto got = link.receive(1, Stamp::from_seconds(10.7));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].command, RefboxCommand::Start);
}

TEST(RefboxClient, InLockstepItWaitsForTheMessagesTheBoxCountedAndHoldsThemForTheNextPoll) {
  ScriptedBox box;
  Link link(box.port());
  link.connect(box);
  EXPECT_NE(link.client.local_port(), 0);
  EXPECT_EQ(link.client.framed(), 0u);
  box.write(message("STOP") + message("KICKOFF", "224.16.32.74"));
  ASSERT_TRUE(link.client.wait_for_messages(2, Stamp{}, 1.0));
  EXPECT_EQ(link.client.framed(), 2u);
  // A third the box never sent is waited for only as long as it was told.
  EXPECT_FALSE(link.client.wait_for_messages(3, Stamp{}, 0.05));
  box.write(message("START"));
  link.client.hold(Stamp{});
  ASSERT_TRUE(link.client.wait_for_messages(3, Stamp{}, 1.0));
  std::vector<RefboxMessage> got;
  link.client.poll(Stamp{}, got);  // what the waits held, in the order it came
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].command, RefboxCommand::Stop);
  EXPECT_EQ(got[1].command, RefboxCommand::KickOff);
  EXPECT_EQ(got[2].command, RefboxCommand::Start);
  got.clear();
  link.client.poll(Stamp{}, got);
  EXPECT_TRUE(got.empty());
}

TEST(RefboxClient, AnAddressThatIsNotADottedQuadIsRefused) {
  EXPECT_THROW(RefboxClient(RefboxClient::Config{{"refbox.local", 28098}, Stamp::from_seconds(0.5), Stamp::from_seconds(4.0)}),
               std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
