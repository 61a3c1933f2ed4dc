#include "coulomb/gate/udp_intranet.h"

#include <gtest/gtest.h>

#include "test_keys.h"

#include <unistd.h>

#include <iterator>
#include <utility>
#include <vector>

#include "coulomb/protocol/datagrams.h"

namespace coulomb {
namespace {

// An intranet datagram as the Transfer layer's codec lays out its header (intranet.h):
// 'C', version, sender AgentType, data type, player number; then a payload byte.
RawDatagram team_datagram(AgentType sender, std::uint8_t type, std::uint8_t player, std::uint8_t payload) {
  RawDatagram d;
  const std::uint8_t bytes[] = {'C', 1, static_cast<std::uint8_t>(sender), type, player, payload};
  d.size = sizeof bytes;
  for (std::size_t i = 0; i < sizeof bytes; ++i) d.bytes[i] = bytes[i];
  return d;
}

constexpr auto kWorld = static_cast<std::uint8_t>(PlayerDataType::World);
constexpr auto kOwning = static_cast<std::uint8_t>(PlayerDataType::BallOwning);

struct Listener {
  explicit Listener(const IntranetKey& key) : input(UdpIntranetInput::Config{{"127.0.0.1", 0}, key, 128}) { input.open(); }
  // Loopback queues a datagram within sendto; the pause only guards a loaded machine.
  static void settle() { usleep(20000); }
  void read() {
    percepts = RawPercepts{};
    faults.clear();
    input.read(Stamp::from_seconds(1.0), percepts, faults);
  }
  int faults_of(FaultKind kind) const {
    int n = 0;
    for (const FaultReport& f : faults) n += f.kind == kind && f.channel == Channel::Intranet ? 1 : 0;
    return n;
  }
  UdpEndpoint endpoint() const { return {"127.0.0.1", input.local_port()}; }
  UdpIntranetInput input;
  RawPercepts percepts;
  FaultReports faults;
};

// A sender whose sequence clock the test sets.
struct Sender {
  Sender(const IntranetKey& key, std::vector<UdpEndpoint> peers, std::uint64_t clock_start)
      : clock(clock_start), output(UdpIntranetOutput::Config{{"127.0.0.1", 0}, std::move(peers), key, [this] { return clock; }}) {
    output.open();
  }
  void send(std::initializer_list<RawDatagram> datagrams) {
    ActuatorCommand c;
    for (const RawDatagram& d : datagrams) c.intranet.push_back(d);
    output.write(c);
  }
  std::uint64_t clock;
  UdpIntranetOutput output;
};

bool same_bytes(const RawDatagram& a, const RawDatagram& b) {
  return a.size == b.size && std::equal(a.bytes.begin(), a.bytes.begin() + a.size, b.bytes.begin());
}

TEST(UdpIntranet, APlayersReportReachesEveryPeerSealedAndOpened) {
  Listener coach(key_of(7)), mate(key_of(7));
  Sender player3(key_of(7), {coach.endpoint(), mate.endpoint()}, 100);
  const RawDatagram world = team_datagram(AgentType::Player, kWorld, 3, 42);
  const RawDatagram owning = team_datagram(AgentType::Player, kOwning, 3, 1);
  player3.send({world, owning});
  Listener::settle();
  for (Listener* l : {&coach, &mate}) {
    l->read();
    ASSERT_EQ(l->percepts.datagrams.size(), 2u);
    EXPECT_TRUE(same_bytes(l->percepts.datagrams[0], world));
    EXPECT_TRUE(same_bytes(l->percepts.datagrams[1], owning));
    EXPECT_TRUE(l->faults.empty());
    EXPECT_EQ(l->input.count(SealVerdict::Accepted), 2);
  }
}

TEST(UdpIntranet, ForgedReplayedTruncatedAndImpersonatingDatagramsAreRefusedEachAFault) {
  Listener robot(key_of(7));
  UdpSocket sniffer = UdpSocket::bound({"127.0.0.1", 0});
  Sender mate(key_of(7), {{"127.0.0.1", sniffer.local_port()}}, 100);
  mate.send({team_datagram(AgentType::Player, kWorld, 2, 5)});
  Listener::settle();
  std::array<std::uint8_t, kMaxSealedBytes> captured{};
  bool truncated = false;
  const std::size_t n = sniffer.receive(captured.data(), captured.size(), truncated).value();

  UdpSocket attacker = UdpSocket::bound({"127.0.0.1", 0});
  attacker.send_to(robot.endpoint(), captured.data(), n);      // the real datagram: taken
  attacker.send_to(robot.endpoint(), captured.data(), n);      // replayed: refused
  attacker.send_to(robot.endpoint(), captured.data(), n - 1);  // truncated: refused
  Sender outsider(key_of(9), {robot.endpoint()}, 200);        // another team's key
  outsider.send({team_datagram(AgentType::Player, kWorld, 2, 5)});
  // A holder of the key sealing as player 2 what says it is player 4's.
  const std::vector<std::uint8_t> impostor = seal_datagram(key_of(7), 2, 300, team_datagram(AgentType::Player, kWorld, 4, 5));
  attacker.send_to(robot.endpoint(), impostor.data(), impostor.size());
  const std::uint8_t garbage[] = {1, 2, 3};
  attacker.send_to(robot.endpoint(), garbage, sizeof garbage);
  Listener::settle();
  robot.read();
  EXPECT_EQ(robot.percepts.datagrams.size(), 1u);
  EXPECT_EQ(robot.faults_of(FaultKind::OutOfSequence), 1);   // the replay
  EXPECT_EQ(robot.faults_of(FaultKind::CorruptDatagram), 4);  // truncated, forged, impostor, garbage
  EXPECT_EQ(robot.input.count(SealVerdict::Replayed), 1);
  EXPECT_EQ(robot.input.count(SealVerdict::Forged), 1);
}

TEST(UdpIntranet, OfOneKindOfNewsFromOneSenderTheLastToArriveIsKept) {
  Listener robot(key_of(7));
  Sender mate(key_of(7), {robot.endpoint()}, 100);
  Sender coach(key_of(7), {robot.endpoint()}, 100);
  mate.send({team_datagram(AgentType::Player, kWorld, 3, 1)});
  mate.send({team_datagram(AgentType::Player, kWorld, 3, 2), team_datagram(AgentType::Player, kOwning, 3, 0)});
  // The coach's world for player 2 and for player 4 are different news.
  const auto coach_world = static_cast<std::uint8_t>(CoachDataType::World);
  coach.send({team_datagram(AgentType::Coach, coach_world, 2, 8), team_datagram(AgentType::Coach, coach_world, 4, 9)});
  Listener::settle();
  robot.read();
  ASSERT_EQ(robot.percepts.datagrams.size(), 4u);
  EXPECT_TRUE(same_bytes(robot.percepts.datagrams[0], team_datagram(AgentType::Player, kWorld, 3, 2)));
  EXPECT_TRUE(same_bytes(robot.percepts.datagrams[1], team_datagram(AgentType::Player, kOwning, 3, 0)));
  EXPECT_TRUE(same_bytes(robot.percepts.datagrams[2], team_datagram(AgentType::Coach, coach_world, 2, 8)));
  EXPECT_TRUE(same_bytes(robot.percepts.datagrams[3], team_datagram(AgentType::Coach, coach_world, 4, 9)));
  EXPECT_TRUE(robot.faults.empty());
}

TEST(UdpIntranet, DatagramsOvertakenOnTheWayWithinTheWindowAreStillTaken) {
  Listener robot(key_of(7));
  UdpSocket relay = UdpSocket::bound({"127.0.0.1", 0});
  Sender mate(key_of(7), {{"127.0.0.1", relay.local_port()}}, 1'000'000);
  const auto kDecision = static_cast<std::uint8_t>(PlayerDataType::DecisionVector);
  mate.send({team_datagram(AgentType::Player, kWorld, 3, 1), team_datagram(AgentType::Player, kOwning, 3, 1),
             team_datagram(AgentType::Player, kDecision, 3, 1)});  // sequences one apart, whatever the clock
  Listener::settle();
  // One packet of three records, sent on as three packets out of order.
  std::array<std::uint8_t, kMaxIntranetPacketBytes> packet{};
  bool truncated = false;
  const std::size_t size = relay.receive(packet.data(), packet.size(), truncated).value();
  std::vector<std::pair<const std::uint8_t*, std::size_t>> sealed;
  auto records = sealed_records(packet.data(), size);
  const std::uint8_t* record = nullptr;
  std::size_t n = 0;
  while (records.next(record, n)) sealed.emplace_back(record, n);
  ASSERT_EQ(sealed.size(), 3u);
  for (std::size_t i : {2u, 0u, 1u}) relay.send_to(robot.endpoint(), sealed[i].first, sealed[i].second);
  Listener::settle();
  robot.read();
  EXPECT_EQ(robot.input.count(SealVerdict::Accepted), 3);
  EXPECT_EQ(robot.percepts.datagrams.size(), 3u);
  EXPECT_TRUE(robot.faults.empty());
}

TEST(UdpIntranet, ACyclesDatagramsLeaveAsOnePacketToEachPeer) {
  UdpSocket coach = UdpSocket::bound({"127.0.0.1", 0}), mate = UdpSocket::bound({"127.0.0.1", 0});
  Sender player3(key_of(7), {{"127.0.0.1", coach.local_port()}, {"127.0.0.1", mate.local_port()}}, 100);
  const auto kDecision = static_cast<std::uint8_t>(PlayerDataType::DecisionVector);
  player3.send({team_datagram(AgentType::Player, kWorld, 3, 1), team_datagram(AgentType::Player, kOwning, 3, 1),
                team_datagram(AgentType::Player, kDecision, 3, 1)});
  Listener::settle();
  for (UdpSocket* peer : {&coach, &mate}) {
    std::array<std::uint8_t, kMaxIntranetPacketBytes> packet{};
    bool truncated = false;
    const std::size_t size = peer->receive(packet.data(), packet.size(), truncated).value();
    IntranetOpener opener(key_of(7));
    int accepted = 0;
    opener.open_packet(packet.data(), size, [&](SealVerdict v, const RawDatagram&, int sender) {
      accepted += v == SealVerdict::Accepted && sender == 3 ? 1 : 0;
    });
    EXPECT_EQ(accepted, 3);
    EXPECT_FALSE(peer->receive(packet.data(), packet.size(), truncated).has_value());  // and nothing more
  }
}

TEST(UdpIntranet, AGoodRecordIsTakenAndTheBrokenRestOfItsPacketIsOneFault) {
  Listener robot(key_of(7));
  std::vector<std::uint8_t> packet = seal_datagram(key_of(7), 2, 40, team_datagram(AgentType::Player, kWorld, 2, 5));
  const std::uint8_t garbage[] = {'C', 'L', 'I', 'N', 2, 0, 2, 0, 41};
  packet.insert(packet.end(), std::begin(garbage), std::end(garbage));
  UdpSocket attacker = UdpSocket::bound({"127.0.0.1", 0});
  attacker.send_to(robot.endpoint(), packet.data(), packet.size());
  Listener::settle();
  robot.read();
  EXPECT_EQ(robot.percepts.datagrams.size(), 1u);
  EXPECT_EQ(robot.faults_of(FaultKind::CorruptDatagram), 1);
  EXPECT_EQ(robot.input.count(SealVerdict::Malformed), 1);
}

TEST(UdpIntranet, TheReadBudgetCountsRecordsNotPackets) {
  UdpIntranetInput input(UdpIntranetInput::Config{{"127.0.0.1", 0}, key_of(7), 2});
  input.open();
  SealedPacket packet;
  const IntranetMac mac(key_of(7));
  for (std::uint8_t player = 1; player <= 5; ++player)  // five players' news: none replaces another
    ASSERT_TRUE(packet.add(mac, player, 100 + player, team_datagram(AgentType::Player, kWorld, player, 1)));
  UdpSocket attacker = UdpSocket::bound({"127.0.0.1", 0});
  attacker.send_to({"127.0.0.1", input.local_port()}, packet.data(), packet.size());
  Listener::settle();
  RawPercepts percepts;
  FaultReports faults;
  input.read(Stamp::from_seconds(1.0), percepts, faults);
  EXPECT_EQ(percepts.datagrams.size(), 2u);
  EXPECT_EQ(input.count(SealVerdict::Accepted), 2);  // the other three never opened
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::Overflow);
}

TEST(UdpIntranet, APeerTheNetworkCannotReachCostsItsDatagramNeverTheCycle) {
  Listener robot(key_of(7));
  // 192.0.2.0/24 is reserved for documentation: no route to it here, or a send into the void.
  Sender s(key_of(7), {{"192.0.2.1", 9}, robot.endpoint()}, 1);
  EXPECT_NO_THROW(s.send({team_datagram(AgentType::Player, kWorld, 3, 1)}));
  Listener::settle();
  robot.read();
  EXPECT_EQ(robot.percepts.datagrams.size(), 1u);
}

TEST(UdpIntranet, ARestartedSenderIsHeardAtOnceSinceItsSequenceFollowsTheClock) {
  Listener robot(key_of(7));
  {
    Sender before(key_of(7), {robot.endpoint()}, 5'000'000);
    before.send({team_datagram(AgentType::Player, kWorld, 3, 1)});
  }
  Sender after(key_of(7), {robot.endpoint()}, 6'000'000);  // the same robot, started again later
  after.send({team_datagram(AgentType::Player, kWorld, 3, 2)});
  Sender counting_from_zero(key_of(7), {robot.endpoint()}, 0);  // what a plain counter would do
  counting_from_zero.send({team_datagram(AgentType::Player, kOwning, 3, 0)});
  Listener::settle();
  robot.read();
  ASSERT_EQ(robot.percepts.datagrams.size(), 1u);
  EXPECT_TRUE(same_bytes(robot.percepts.datagrams[0], team_datagram(AgentType::Player, kWorld, 3, 2)));
  EXPECT_EQ(robot.input.count(SealVerdict::TooOld), 1);
}

TEST(UdpIntranet, ADatagramNamingNoSenderIsTheStacksBugAndThrows) {
  Listener robot(key_of(7));
  Sender s(key_of(7), {robot.endpoint()}, 1);
  EXPECT_THROW(s.send({team_datagram(static_cast<AgentType>(9), kWorld, 3, 1)}), std::invalid_argument);
  EXPECT_THROW(s.send({team_datagram(AgentType::Player, kWorld, 0, 1)}), std::invalid_argument);
  EXPECT_THROW(UdpIntranetOutput(UdpIntranetOutput::Config{{"127.0.0.1", 0}, {}, key_of(7), nullptr}), std::invalid_argument);
  // A peer named twice would take each datagram twice, the second a replay.
  EXPECT_THROW(UdpIntranetOutput(UdpIntranetOutput::Config{{"127.0.0.1", 0}, {robot.endpoint(), robot.endpoint()}, key_of(7), nullptr}),
               std::invalid_argument);
}

}  // namespace
}  // namespace coulomb
