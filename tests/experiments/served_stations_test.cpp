#include "served_stations.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <regex>
#include <string>

#include "coulomb/gate/refbox_client.h"
#include "coulomb/gate/udp_intranet.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

IntranetKey key_of(std::uint8_t fill) {
  IntranetKey k;
  k.bytes.fill(fill);
  return k;
}

std::uint16_t port_in(const std::string& file, const std::string& element) {
  std::smatch m;
  const std::regex pattern("<" + element + " [^>]*(address|peers)=\"127\\.0\\.0\\.1:([0-9]+)\"");
  EXPECT_TRUE(std::regex_search(file, m, pattern)) << element << " in " << file;
  return static_cast<std::uint16_t>(std::stoi(m[2]));
}

// A base station as the test scripts it, over exactly the sockets coulomb-robot --coach uses.
struct ScriptedStation {
  ScriptedStation(const ServedStations& serve, int team, IntranetKey k)
      : key(k),
        file(serve.station_file(team, "team", 1.0 / 30.0, "unused.key")),
        datagrams_port(port_in(file, "output channel=\"udp-intranet\"")),
        clock({{"127.0.0.1", port_in(file, "simulator")}, {"127.0.0.1", 0}}),
        link(RefboxClient::Config{{"127.0.0.1", port_in(file, "refbox")}, Stamp::from_seconds(0.5), Stamp::from_seconds(0.5)}) {}
  void connect_and_hello() {
    for (int k = 0; k < 1000 && !link.connected(); ++k) {
      link.hold(Stamp{});
      ::usleep(1000);
    }
    clock.hello(intranet.local_port(), link.local_port());
  }
  void send_coach_datagrams(int n) {
    for (int i = 0; i < n; ++i) {
      const RawDatagram d = encode_datagram(CoachDatagram{static_cast<std::uint8_t>(1 + i % 5), StrategyData{}});
      const auto sealed = seal_datagram(key, 0, ++sequence, d);
      out.send_to({"127.0.0.1", datagrams_port}, sealed.data(), sealed.size());
    }
  }
  IntranetKey key;
  std::string file;
  std::uint16_t datagrams_port;
  StationClock clock;
  RefboxClient link;
  UdpSocket intranet = UdpSocket::bound({"127.0.0.1", 0});
  UdpSocket out = UdpSocket::bound({"127.0.0.1", 0});
  std::uint64_t sequence{intranet_sequence_clock()};
};

class ServedStationsTest : public ::testing::Test {
 protected:
  ServedStationsConfig config() {
    ServedStationsConfig c;
    c.deadline = 0.3;
    c.keys = {key_of(1), key_of(2)};
    return c;
  }
  ServedStations serve{config()};
  ScriptedStation magenta{serve, 0, key_of(1)}, cyan{serve, 1, key_of(2)};
};

TEST_F(ServedStationsTest, AStationHearsItsReportsAndTheBoxThenAnswersWithItsDatagrams) {
  magenta.connect_and_hello();
  cyan.connect_and_hello();
  ASSERT_TRUE(serve.wait_for_stations(2.0).empty());
  EXPECT_NE(magenta.file.find("color=\"Magenta\""), std::string::npos);
  EXPECT_NE(cyan.file.find("address=\"224.16.32.75\" color=\"Cyan\""), std::string::npos);

  std::array<std::vector<RawDatagram>, 2> reports;
  reports[0].push_back(encode_datagram(PlayerDatagram{2, BallOwningData{true}}));
  RefereeCommands issued;
  issued.push_back(RefereeCommand::KickOffMagenta);
  const Stamp now = Stamp::from_seconds(1.0);
  serve.begin(now, reports, issued);

  for (ScriptedStation* s : {&magenta, &cyan}) {
    const auto tick = s->clock.wait_for_tick(1.0);
    ASSERT_TRUE(tick.has_value());
    EXPECT_EQ(tick->stamp, now);
    EXPECT_EQ(tick->box_messages, 1u);  // the kick-off, on each station's own link
    ASSERT_TRUE(s->link.wait_for_messages(tick->box_messages, Stamp{}, 1.0));
    std::vector<RefboxMessage> box;
    s->link.poll(Stamp{}, box);
    ASSERT_EQ(box.size(), 1u);
    EXPECT_EQ(to_referee_command(box[0], s == &magenta ? TeamColor::Magenta : TeamColor::Cyan,
                                 s == &magenta ? "224.16.32.74" : "224.16.32.75"),
              RefereeCommand::KickOffMagenta);
  }
  // Magenta's player report, sealed under the player's own name.
  ASSERT_TRUE(magenta.intranet.wait_readable(1.0));
  std::array<std::uint8_t, kMaxSealedBytes + 1> buffer{};
  bool truncated = false;
  const auto n = magenta.intranet.receive(buffer.data(), buffer.size(), truncated);
  ASSERT_TRUE(n.has_value());
  IntranetOpener opener(key_of(1));
  RawDatagram report;
  int sender = -1;
  ASSERT_EQ(opener.open(buffer.data(), *n, report, sender), SealVerdict::Accepted);
  EXPECT_EQ(sender, 2);
  EXPECT_EQ(report.size, reports[0][0].size);
  EXPECT_FALSE(cyan.intranet.receive(buffer.data(), buffer.size(), truncated).has_value());

  magenta.send_coach_datagrams(3);
  magenta.clock.done(now, 3);
  // Cyan stays silent: its cycle is lost at the deadline.
  std::array<StationCycle, 2> out;
  serve.finish(out);
  EXPECT_TRUE(out[0].answered);
  EXPECT_EQ(out[0].sent.size(), 3u);
  EXPECT_FALSE(out[1].answered);
  EXPECT_TRUE(out[1].sent.empty());
  EXPECT_EQ(serve.lost(), 1u);
  EXPECT_EQ(serve.refused(), 0u);
}

TEST_F(ServedStationsTest, ALostCyclesLateDatagramsAndAFloodNeverCountForACycle) {
  magenta.connect_and_hello();
  cyan.connect_and_hello();
  ASSERT_TRUE(serve.wait_for_stations(2.0).empty());
  std::array<std::vector<RawDatagram>, 2> reports;
  std::array<StationCycle, 2> out;
  const Stamp first = Stamp::from_seconds(1.0), second = Stamp::from_seconds(1.0 + 1.0 / 30.0);
  serve.begin(first, reports, {});
  ASSERT_TRUE(magenta.clock.wait_for_tick(1.0).has_value());
  magenta.clock.done(first, 0);
  serve.finish(out);  // Cyan silent
  ASSERT_FALSE(out[1].answered);
  // Cyan answers the first cycle after its deadline: none of it is the second cycle's.
  ASSERT_TRUE(cyan.clock.wait_for_tick(1.0).has_value());
  cyan.send_coach_datagrams(2);
  cyan.clock.done(first, 2);
  ::usleep(20000);  // loopback queues within sendto; the pause only guards a loaded machine
  serve.begin(second, reports, {});
  EXPECT_EQ(serve.late(), 2u);
  const auto tick = cyan.clock.wait_for_tick(1.0);
  ASSERT_TRUE(tick.has_value());
  EXPECT_EQ(tick->stamp, second);
  cyan.send_coach_datagrams(1);
  cyan.clock.done(second, 1);
  // Magenta floods: more than a cycle may hold, so its cycle is lost whole.
  ASSERT_TRUE(magenta.clock.wait_for_tick(1.0).has_value());
  magenta.send_coach_datagrams(100);
  magenta.clock.done(second, 100);
  serve.finish(out);
  EXPECT_TRUE(out[1].answered);
  EXPECT_EQ(out[1].sent.size(), 1u);
  EXPECT_FALSE(out[0].answered);
  EXPECT_TRUE(out[0].sent.empty());
  EXPECT_GE(serve.refused(), 36u);
  EXPECT_EQ(serve.lost(), 2u);
}

}  // namespace
}  // namespace coulomb
