#include "coulomb/transfer/intranet.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>
#include <random>

namespace coulomb {
namespace {

// CRC-16/CCITT-FALSE a bit at a time, straight from its definition: the reference the codec's
// table-driven checksum is held to.
std::uint16_t reference_crc16(const std::uint8_t* data, std::size_t n) {
  std::uint16_t crc = 0xffff;
  for (std::size_t i = 0; i < n; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int bit = 0; bit < 8; ++bit) crc = static_cast<std::uint16_t>((crc & 0x8000) ? (crc << 1) ^ 0x1021 : crc << 1);
  }
  return crc;
}

std::uint16_t trailer(const RawDatagram& d) {
  return static_cast<std::uint16_t>(d.bytes[d.size - 2u] | (d.bytes[d.size - 1u] << 8));
}

TEST(Intranet, TheChecksumIsCrc16CcittFalse) {
  const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  EXPECT_EQ(reference_crc16(check, sizeof check), 0x29b1);  // the standard check value

  // Every length up to a whole datagram, so every tail after the eight-byte steps is covered.
  std::mt19937_64 rng(7);
  std::array<std::uint8_t, kMaxDatagramBytes> bytes{};
  for (int trial = 0; trial < 50; ++trial) {
    for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(rng());
    for (std::size_t n = 0; n <= bytes.size(); ++n)
      ASSERT_EQ(intranet_crc16(bytes.data(), n), reference_crc16(bytes.data(), n)) << "length " << n;
  }
  // And what the codec sends ends in it.
  for (int trial = 0; trial < 400; ++trial) {
    PlayerWorldData world;
    world.ball_seen = (rng() & 1) != 0;
    world.ball = {static_cast<double>(rng() % 1200) / 100.0, static_cast<double>(rng() % 360) - 180.0};
    for (LineSighting& line : world.lines) line.nearest = {static_cast<double>(rng() % 900) / 100.0, 12.5};
    const RawDatagram samples[] = {
        encode_datagram(PlayerDatagram{static_cast<std::uint8_t>(1 + rng() % 5), world}),
        encode_datagram(PlayerDatagram{2, BallOwningData{(rng() & 1) != 0}}),
        encode_datagram(CoachDatagram{3, StrategyData{static_cast<std::uint8_t>(rng())}}),
        encode_datagram(CoachDatagram{0, BravityCoeffData{static_cast<double>(rng() % 100) / 10.0, 1.0}}),
    };
    for (const RawDatagram& d : samples) {
      ASSERT_GE(d.size, 7u);
      EXPECT_EQ(trailer(d), reference_crc16(d.bytes.data(), d.size - 2u)) << "size " << d.size;
    }
  }
}

TEST(Intranet, PlayerDatagramsRoundTrip) {
  PlayerDatagram d{3, DecisionVectorData{7, {1.25, -33.5}}};
  const auto decoded = decode_datagram(encode_datagram(d));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->sender, AgentType::Player);
  const auto& p = std::get<PlayerDatagram>(decoded->value);
  EXPECT_EQ(p.player_number, 3);
  const auto& v = std::get<DecisionVectorData>(p.payload);
  EXPECT_EQ(v.local, 7);
  EXPECT_EQ(v.decision_vector.distance, 1.25);
  EXPECT_EQ(v.decision_vector.angle, -33.5);
}

TEST(Intranet, APlayersWorldReportCarriesItsBallItsLinesAndItsOwnEyesOwner) {
  PlayerWorldData world;
  world.ball_seen = true;
  world.ball = {2.5, -10.0};
  world.lines[0] = LineSighting{true, true, {0.3, 175.0}};
  world.lines[2] = LineSighting{true, false, {4.0, 88.0}};
  world.owner = BallOwner::Opponent;
  const RawDatagram raw = encode_datagram(PlayerDatagram{1, world}, AgentType::Goalie);
  EXPECT_LE(raw.size, kMaxDatagramBytes);  // the largest datagram there is: 93 of 96 bytes
  const auto decoded = decode_datagram(raw);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->sender, AgentType::Goalie);
  const auto& back = std::get<PlayerWorldData>(std::get<PlayerDatagram>(decoded->value).payload);
  EXPECT_TRUE(back.ball_seen);
  EXPECT_EQ(back.ball.angle, -10.0);
  EXPECT_TRUE(back.lines[0].seen);
  EXPECT_TRUE(back.lines[0].beyond);
  EXPECT_EQ(back.lines[0].nearest.angle, 175.0);
  EXPECT_FALSE(back.lines[1].seen);
  EXPECT_TRUE(back.lines[2].seen);
  EXPECT_FALSE(back.lines[2].beyond);
  EXPECT_EQ(back.lines[2].nearest.distance, 4.0);
  EXPECT_EQ(back.owner, BallOwner::Opponent);
}

TEST(Intranet, CoachDatagramsRoundTrip) {
  CoachDatagram d{0, CoachWorldData{true, {4.5, 170.0}, BallOwner::Opponent}};
  const auto decoded = decode_datagram(encode_datagram(d));
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->sender, AgentType::Coach);
  const auto& w = std::get<CoachWorldData>(std::get<CoachDatagram>(decoded->value).payload);
  EXPECT_TRUE(w.ball_seen);
  EXPECT_EQ(w.ball.distance, 4.5);
  EXPECT_EQ(w.owner, BallOwner::Opponent);
}

TEST(Intranet, TheCoachsRelayOfTheRefereeBoxCarriesItsNewestCommandsNumbered) {
  RefereeCommandData relay;
  relay.serial = 41;
  for (RefereeCommand c : {RefereeCommand::Stop, RefereeCommand::FreeKickCyan, RefereeCommand::Start})
    relay.recent.push_back(c);
  const auto decoded = decode_datagram(encode_datagram(CoachDatagram{0, relay}));
  ASSERT_TRUE(decoded.has_value());
  const auto& back = std::get<RefereeCommandData>(std::get<CoachDatagram>(decoded->value).payload);
  EXPECT_EQ(back.serial, 41);
  ASSERT_EQ(back.recent.size(), 3u);
  EXPECT_EQ(back.recent[1], RefereeCommand::FreeKickCyan);
  EXPECT_EQ(back.recent[2], RefereeCommand::Start);
}

TEST(Intranet, ARelayWithNoCommandIsRefused) {
  const char* why = nullptr;
  EXPECT_FALSE(decode_datagram(encode_datagram(CoachDatagram{0, RefereeCommandData{}}), &why).has_value());
  EXPECT_STREQ(why, "relayed referee commands out of range");
}

TEST(Intranet, EveryFlippedByteIsRefused) {
  const RawDatagram good = encode_datagram(CoachDatagram{2, BravityCoeffData{1.5, 0.5}});
  for (std::size_t i = 0; i < good.size; ++i) {
    RawDatagram bad = good;
    bad.bytes[i] ^= 0x5a;
    const char* why = nullptr;
    EXPECT_FALSE(decode_datagram(bad, &why).has_value()) << "byte " << i;
    EXPECT_NE(why, nullptr);
  }
}

TEST(Intranet, TruncatedAndOverlongDatagramsAreRefused) {
  RawDatagram d = encode_datagram(PlayerDatagram{1, BallOwningData{true}});
  RawDatagram shorter = d;
  shorter.size = 3;
  EXPECT_FALSE(decode_datagram(shorter).has_value());
  RawDatagram longer = d;
  longer.size = static_cast<std::uint16_t>(d.size + 4);
  EXPECT_FALSE(decode_datagram(longer).has_value());
  RawDatagram huge = d;
  huge.size = 60000;
  EXPECT_FALSE(decode_datagram(huge).has_value());
}

TEST(Intranet, NonFiniteNumbersAreRefusedEvenWithAValidChecksum) {
  const RawDatagram d =
      encode_datagram(CoachDatagram{1, VirtualPointData{true, {std::numeric_limits<double>::quiet_NaN(), 0.0}}});
  const char* why = nullptr;
  EXPECT_FALSE(decode_datagram(d, &why).has_value());
  EXPECT_STREQ(why, "truncated payload or a number out of range");
}

TEST(Intranet, ValuesOutsideTheirPhysicalRangeAreRefused) {
  EXPECT_FALSE(decode_datagram(encode_datagram(CoachDatagram{1, BravityCoeffData{-1.0, 1.0}})).has_value());
  EXPECT_FALSE(decode_datagram(encode_datagram(CoachDatagram{1, VirtualPointData{true, {-2.0, 0.0}}})).has_value());
  EXPECT_FALSE(decode_datagram(encode_datagram(CoachDatagram{1, CoachWorldData{true, {3.0, 900.0}, BallOwner::Free}}))
                   .has_value());
  EXPECT_TRUE(decode_datagram(encode_datagram(CoachDatagram{1, BravityCoeffData{0.0, 10.0}})).has_value());
}

}  // namespace
}  // namespace coulomb
