// The base station on loopback: one player of its team on the intranet, sealed with the team
// key, and a scripted referee box.
#include "coulomb/coach/base_station.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <optional>
#include <string>

#include "../gate/scripted_box.h"
#include "../gate/test_keys.h"
#include "coulomb/gate/udp_intranet.h"
#include "coulomb/params/team_file.h"
#include "coulomb/transfer/intranet.h"

namespace coulomb {
namespace {

void settle() { usleep(20000); }  // loopback queues within sendto; this guards a loaded machine

std::string box_message(const std::string& command, const std::string& team = "") {
  return "{\"command\":\"" + command + "\",\"targetTeam\":\"" + team + "\"}" + std::string(1, '\0');
}

class BaseStationTest : public ::testing::Test {
 protected:
  static constexpr const char* kAddress = "224.16.32.74";
  static constexpr std::uint32_t kSession = 77;

  // The station hears on a port of its own and speaks to the player's port; the player
  // sends to the station's port.
  void start(std::optional<std::uint16_t> box_port = std::nullopt) {
    player_in.open();
    auto gate = std::make_unique<Gate>();
    auto in = std::make_unique<UdpIntranetInput>(UdpIntranetInput::Config{{"127.0.0.1", 0}, key, 128});
    station_in = in.get();
    gate->add_input(std::move(in));
    gate->add_output(std::make_unique<UdpIntranetOutput>(
        UdpIntranetOutput::Config{{"127.0.0.1", 0}, {{"127.0.0.1", player_in.local_port()}}, key, {}}));
    CoachConfig config;
    config.team_name = "coulomb";
    config.team_address = kAddress;
    if (box_port) config.refbox = UdpEndpoint{"127.0.0.1", *box_port};
    station = std::make_unique<BaseStation>(config, team, FieldSize{}, std::move(gate), kSession);
    station->open();
    player_out = std::make_unique<UdpIntranetOutput>(
        UdpIntranetOutput::Config{{"127.0.0.1", 0}, {{"127.0.0.1", station_in->local_port()}}, key, {}});
    player_out->open();
  }

  // Player 2 at (-3, 1) facing the opponent goal, seeing the ball on the centre mark.
  void report_from_player_2(UdpIntranetOutput& out) {
    const LinePose pose{Vec2(-3.0, 1.0), 0.0};
    PlayerWorldData world;
    const std::array<Vec2, kReportedLineCount> nearest{Vec2(-9.0, 1.0), Vec2(9.0, 1.0), Vec2(-3.0, 6.0), Vec2(-3.0, -6.0)};
    for (std::size_t i = 0; i < nearest.size(); ++i) world.lines[i] = LineSighting{true, false, seen_from(pose, nearest[i])};
    world.ball_seen = true;
    world.ball = seen_from(pose, Vec2(0.0, 0.0));
    ActuatorCommand c;
    c.intranet.push_back(encode_datagram(PlayerDatagram{2, world}));
    c.intranet.push_back(encode_datagram(PlayerDatagram{2, BallOwningData{false}}));
    out.write(c);
    settle();
  }

  // What reached the player from its coach since the last call.
  std::vector<CoachDatagram> heard_by_player() {
    settle();
    RawPercepts p;
    FaultReports faults;
    player_in.read(Stamp::from_seconds(1.0), p, faults);
    EXPECT_TRUE(faults.empty());
    std::vector<CoachDatagram> got;
    for (const RawDatagram& d : p.datagrams) {
      const auto decoded = decode_datagram(d);
      EXPECT_TRUE(decoded.has_value());
      if (decoded && decoded->sender == AgentType::Coach) got.push_back(std::get<CoachDatagram>(decoded->value));
    }
    return got;
  }

  // Cycles the station 10 ms apart until it has relayed `n` commands (at most a second).
  void cycle_until_relayed(std::uint64_t n, double& t) {
    for (int k = 0; k < 100 && station->stats().relayed < n; ++k) {
      settle();
      station->cycle(Stamp::from_seconds(t += 0.01));
    }
  }
  // The relay the player hears from the station's next cycle, if it sends one.
  std::optional<RefereeCommandData> relay_of_next_cycle(double& t) {
    heard_by_player();
    station->cycle(Stamp::from_seconds(t += 0.01));
    std::optional<RefereeCommandData> relay;
    for (const CoachDatagram& d : heard_by_player())
      if (const auto* r = std::get_if<RefereeCommandData>(&d.payload)) relay = *r;
    return relay;
  }

  TeamFile team = load_team_file(std::string(COULOMB_SOURCE_DIR) + "/configs/teams/baseline.xml");
  IntranetKey key = key_of(7);
  UdpIntranetInput player_in{UdpIntranetInput::Config{{"127.0.0.1", 0}, key, 128}};
  UdpIntranetInput* station_in{nullptr};
  std::unique_ptr<BaseStation> station;
  std::unique_ptr<UdpIntranetOutput> player_out;
};

TEST_F(BaseStationTest, APlayersSealedReportPlacesItAndItIsToldTheBallInItsOwnFrame) {
  start();
  report_from_player_2(*player_out);
  station->cycle(Stamp::from_seconds(1.0));
  EXPECT_EQ(station->stats().reports, 2u);
  const auto pose = station->coach().pose_of(2);
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x(), -3.0, 1e-9);
  EXPECT_NEAR(pose->position.y(), 1.0, 1e-9);

  const std::vector<CoachDatagram> heard = heard_by_player();
  const CoachWorldData* world = nullptr;
  int strategies = 0;
  for (const CoachDatagram& d : heard) {
    if (d.target_player == 2)
      if (const auto* w = std::get_if<CoachWorldData>(&d.payload)) world = w;
    strategies += std::holds_alternative<StrategyData>(d.payload) ? 1 : 0;
  }
  ASSERT_NE(world, nullptr);
  EXPECT_TRUE(world->ball_seen);
  EXPECT_NEAR(world->ball.distance, std::hypot(3.0, 1.0), 1e-9);
  EXPECT_EQ(strategies, CoachAgent::kPlayers);  // every player is told the strategy
  EXPECT_EQ(station->stats().datagrams_sent, 2u * CoachAgent::kPlayers);
}

TEST_F(BaseStationTest, AReportSealedWithAnotherKeyIsRefusedAndPlacesNobody) {
  start();
  UdpIntranetOutput forger(UdpIntranetOutput::Config{{"127.0.0.1", 0}, {{"127.0.0.1", station_in->local_port()}}, key_of(9), {}});
  forger.open();
  report_from_player_2(forger);
  station->cycle(Stamp::from_seconds(1.0));
  EXPECT_EQ(station->stats().reports, 0u);
  EXPECT_EQ(station->stats().faults, 2u);
  EXPECT_FALSE(station->coach().pose_of(2).has_value());
}

TEST_F(BaseStationTest, RelaysTheBoxsCommandsNumberedAndReportsTheTeamsWorldToTheBox) {
  ScriptedBox box;
  start(box.port());
  station->cycle(Stamp::from_seconds(0.0));  // connects
  ASSERT_TRUE(box.accept_station());
  report_from_player_2(*player_out);
  box.write(box_message("STOP") + box_message("FREEKICK", kAddress) + box_message("START") + box_message("WELCOME"));
  double t = 0.0;
  cycle_until_relayed(3, t);
  EXPECT_EQ(station->stats().relayed, 3u);
  EXPECT_EQ(station->stats().not_relayed, 1u);  // WELCOME means nothing to a player

  const std::optional<RefereeCommandData> relay = relay_of_next_cycle(t);
  ASSERT_TRUE(relay.has_value());
  EXPECT_EQ(relay->session, kSession);
  EXPECT_EQ(relay->serial, 3);
  ASSERT_EQ(relay->recent.size(), 3u);
  EXPECT_EQ(relay->recent[0], RefereeCommand::Stop);
  EXPECT_EQ(relay->recent[1], RefereeCommand::FreeKickMagenta);  // ours: the box named our address
  EXPECT_EQ(relay->recent[2], RefereeCommand::Start);

  const std::string worldstate = box.read_message();
  EXPECT_NE(worldstate.find("\"type\":\"worldstate\""), std::string::npos) << worldstate;
  EXPECT_NE(worldstate.find("\"teamName\":\"coulomb\""), std::string::npos) << worldstate;

  // After the relay's second, the commands go out once a second, for a robot that was down.
  const auto relays_heard = [&] {
    int n = 0;
    for (const CoachDatagram& d : heard_by_player()) n += std::holds_alternative<RefereeCommandData>(d.payload) ? 1 : 0;
    return n;
  };
  relays_heard();
  station->cycle(Stamp::from_seconds(t + 1.5));
  EXPECT_EQ(relays_heard(), 1);
  station->cycle(Stamp::from_seconds(t + 1.6));
  EXPECT_EQ(relays_heard(), 0);
  station->cycle(Stamp::from_seconds(t + 2.6));
  EXPECT_EQ(relays_heard(), 1);
}

TEST_F(BaseStationTest, TheNewestFourCommandsAreRelayedWhenMoreArrive) {
  ScriptedBox box;
  start(box.port());
  station->cycle(Stamp::from_seconds(0.0));
  ASSERT_TRUE(box.accept_station());
  box.write(box_message("STOP") + box_message("KICKOFF", "10.0.0.1") + box_message("START") + box_message("STOP") +
            box_message("GOAL", kAddress) + box_message("KICKOFF", "10.0.0.1"));
  double t = 0.0;
  cycle_until_relayed(6, t);
  const std::optional<RefereeCommandData> relay = relay_of_next_cycle(t);
  ASSERT_TRUE(relay.has_value());
  EXPECT_EQ(relay->serial, 6);
  ASSERT_EQ(relay->recent.size(), kRelayedRefereeCommands);
  EXPECT_EQ(relay->recent[0], RefereeCommand::Start);
  EXPECT_EQ(relay->recent[2], RefereeCommand::GoalMagenta);
  EXPECT_EQ(relay->recent[3], RefereeCommand::KickOffCyan);  // another address: the opponent's
}

}  // namespace
}  // namespace coulomb
