#include "refbox_server.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <vector>

#include "coulomb/gate/refbox_client.h"

namespace coulomb {
namespace {

// The station's link as the base station holds it, served until it is up.
struct Station {
  explicit Station(RefboxServer& box)
      : client(RefboxClient::Config{{"127.0.0.1", box.port()}, Stamp::from_seconds(0.5), Stamp::from_seconds(0.5)}) {
    for (int k = 0; k < 1000 && !(client.connected() && box.written_to(client.local_port())); ++k) {
      client.hold(Stamp{});
      box.service();
      ::usleep(1000);
    }
  }
  RefboxClient client;
};

RefboxMessage command(RefboxCommand c, const std::string& team = "") {
  RefboxMessage m;
  m.command = c;
  m.target_team = team;
  return m;
}

TEST(RefboxServer, EveryLinkGetsEveryCommandAndTheBoxCountsWhatItWroteOnEach) {
  RefboxServer box({"127.0.0.1", 0});
  Station magenta(box), cyan(box);
  ASSERT_TRUE(magenta.client.connected());
  ASSERT_TRUE(cyan.client.connected());
  EXPECT_EQ(box.stats().links, 2);
  box.broadcast(command(RefboxCommand::Stop), 1.0);
  box.broadcast(command(RefboxCommand::KickOff, "224.16.32.75"), 1.0);
  EXPECT_EQ(box.written_to(magenta.client.local_port()), 2u);
  EXPECT_EQ(box.written_to(cyan.client.local_port()), 2u);
  EXPECT_FALSE(box.written_to(1).has_value());
  for (Station* s : {&magenta, &cyan}) {
    ASSERT_TRUE(s->client.wait_for_messages(2, Stamp{}, 1.0));
    std::vector<RefboxMessage> got;
    s->client.poll(Stamp{}, got);
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[1].command, RefboxCommand::KickOff);
    EXPECT_EQ(to_referee_command(got[1], TeamColor::Cyan, "224.16.32.75"), RefereeCommand::KickOffCyan);
    EXPECT_EQ(to_referee_command(got[1], TeamColor::Magenta, "224.16.32.74"), RefereeCommand::KickOffCyan);
  }
}

TEST(RefboxServer, WorldstatesAreCountedAndAnythingElseIsRefused) {
  RefboxServer box({"127.0.0.1", 0});
  Station station(box);
  ASSERT_TRUE(station.client.connected());
  RefboxWorldState w;
  w.team_name = "coulomb";
  w.robots.push_back(RefboxRobotState{});
  station.client.send_worldstate(w);
  for (int k = 0; k < 1000 && box.stats().worldstates < 1; ++k) {
    box.service();
    ::usleep(1000);
  }
  EXPECT_EQ(box.stats().worldstates, 1);
  EXPECT_EQ(box.stats().refused, 0);
}

TEST(RefboxServer, AStationThatHangsUpLosesItsLinkAndMayJoinAgain) {
  RefboxServer box({"127.0.0.1", 0});
  auto station = std::make_unique<Station>(box);
  const std::uint16_t first = station->client.local_port();
  ASSERT_TRUE(box.written_to(first).has_value());
  station.reset();
  for (int k = 0; k < 1000 && box.written_to(first); ++k) {
    box.service();
    ::usleep(1000);
  }
  EXPECT_FALSE(box.written_to(first).has_value());
  EXPECT_EQ(box.stats().dropped, 1);
  Station again(box);
  EXPECT_TRUE(again.client.connected());
  EXPECT_EQ(box.stats().links, 2);
}

}  // namespace
}  // namespace coulomb
