#include "coulomb/gate/intranet_seal.h"

#include <gtest/gtest.h>

#include "test_keys.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sodium.h>
#include <sys/stat.h>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

RawDatagram datagram_of(const std::string& text) {
  RawDatagram d;
  d.size = static_cast<std::uint16_t>(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) d.bytes[i] = static_cast<std::uint8_t>(text[i]);
  return d;
}

struct Receiver {
  IntranetOpener opener{key_of(7)};
  SealVerdict take(const std::vector<std::uint8_t>& sealed) {
    RawDatagram d;
    int sender = -1;
    return opener.open(sealed.data(), sealed.size(), d, sender);
  }
};

TEST(IntranetSeal, ATeamDatagramArrivesWithItsSenderAndBytes) {
  const auto sealed = seal_datagram(key_of(7), 3, 1, datagram_of("world report"));
  IntranetOpener opener(key_of(7));
  RawDatagram d;
  int sender = -1;
  ASSERT_EQ(opener.open(sealed.data(), sealed.size(), d, sender), SealVerdict::Accepted);
  EXPECT_EQ(sender, 3);
  EXPECT_EQ(std::string(d.bytes.begin(), d.bytes.begin() + d.size), "world report");
}

// The key's blocks are hashed once, and every seal is still exactly crypto_auth's
// HMAC-SHA-512/256: the wire is the documented one, for peers that seal without coulomb.
TEST(IntranetMac, SignsAsCryptoAuthDoesAtEveryLength) {
  const IntranetKey key = key_of(7);
  const IntranetMac mac(key);
  std::vector<std::uint8_t> message(300);
  for (std::size_t i = 0; i < message.size(); ++i) message[i] = static_cast<std::uint8_t>(i * 37 + 11);
  for (const std::size_t length : {0, 1, 18, 111, 112, 127, 128, 129, 255, 300}) {
    std::array<std::uint8_t, kIntranetMacBytes> ours{}, theirs{};
    mac.sign(message.data(), length, ours.data());
    crypto_auth(theirs.data(), message.data(), length, key.bytes.data());
    EXPECT_EQ(ours, theirs) << length << " bytes";
    EXPECT_TRUE(mac.verifies(message.data(), length, theirs.data()));
    theirs[length % kIntranetMacBytes] ^= 1;
    EXPECT_FALSE(mac.verifies(message.data(), length, theirs.data())) << length << " bytes";
  }
  // Signing leaves the keyed state as it was: the same message signs the same twice.
  std::array<std::uint8_t, kIntranetMacBytes> first{}, second{};
  mac.sign(message.data(), 40, first.data());
  mac.sign(message.data(), 40, second.data());
  EXPECT_EQ(first, second);
}

TEST(IntranetSeal, TheSealIsCryptoAuthOfHeaderAndDatagram) {
  const IntranetKey key = key_of(7);
  const auto sealed = seal_datagram(key, 2, 99, datagram_of("ball owning"));
  const std::size_t signed_bytes = sealed.size() - kIntranetMacBytes;
  EXPECT_EQ(crypto_auth_verify(sealed.data() + signed_bytes, sealed.data(), signed_bytes, key.bytes.data()), 0);
}

TEST(IntranetSeal, ForgedDatagramsAreRefusedEveryOne) {
  Receiver r;
  // Another key (another team), and every single flipped bit of a good datagram.
  EXPECT_EQ(r.take(seal_datagram(key_of(8), 1, 1, datagram_of("hello"))), SealVerdict::Forged);
  const auto good = seal_datagram(key_of(7), 1, 2, datagram_of("hello"));
  int refused = 0;
  for (std::size_t byte = 0; byte < good.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      auto bad = good;
      bad[byte] = static_cast<std::uint8_t>(bad[byte] ^ (1u << bit));
      refused += r.take(bad) != SealVerdict::Accepted ? 1 : 0;
    }
  EXPECT_EQ(refused, static_cast<int>(good.size() * 8));
  EXPECT_EQ(r.opener.count(SealVerdict::Accepted), 0);
  EXPECT_GT(r.opener.count(SealVerdict::Forged), 0);
  EXPECT_EQ(r.take(good), SealVerdict::Accepted);  // the forgeries moved no window
}

TEST(IntranetSeal, TruncatedAndOversizedDatagramsAreMalformed) {
  Receiver r;
  const auto good = seal_datagram(key_of(7), 1, 1, datagram_of("hello"));
  for (std::size_t n = 0; n < good.size(); ++n)
    EXPECT_EQ(r.take(std::vector<std::uint8_t>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n))),
              SealVerdict::Malformed)
        << n;
  auto longer = good;
  longer.push_back(0);
  EXPECT_EQ(r.take(longer), SealVerdict::Malformed);
  EXPECT_EQ(r.take(std::vector<std::uint8_t>(kMaxSealedBytes + 1, 0)), SealVerdict::Malformed);
  EXPECT_EQ(r.opener.count(SealVerdict::Accepted), 0);
}

TEST(IntranetSeal, AReplayIsRefusedAndReorderingWithinTheWindowIsNot) {
  Receiver r;
  const auto d = datagram_of("x");
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 10, d)), SealVerdict::Accepted);
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 10, d)), SealVerdict::Replayed);
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 12, d)), SealVerdict::Accepted);
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 11, d)), SealVerdict::Accepted);  // overtaken on the way
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 11, d)), SealVerdict::Replayed);
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 12 + kReplayWindow, d)), SealVerdict::Accepted);
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 2, 12, d)), SealVerdict::TooOld);  // left the window
  // Each sender has its own window.
  EXPECT_EQ(r.take(seal_datagram(key_of(7), 0, 10, d)), SealVerdict::Accepted);
  EXPECT_EQ(r.opener.count(SealVerdict::Replayed), 2);
  EXPECT_EQ(r.opener.count(SealVerdict::TooOld), 1);
}

// The records a packet splits into, each opened: the verdicts in order.
std::vector<SealVerdict> open_packet(IntranetOpener& opener, const std::uint8_t* data, std::size_t size) {
  std::vector<SealVerdict> verdicts;
  opener.open_packet(data, size, [&](SealVerdict v, const RawDatagram&, int) { verdicts.push_back(v); });
  return verdicts;
}

TEST(IntranetPacket, RecordsPackedInOrderOpenEachAsIfSentAlone) {
  const IntranetMac mac(key_of(7));
  SealedPacket packet;
  ASSERT_TRUE(packet.add(mac, 3, 1, datagram_of("world")));
  ASSERT_TRUE(packet.add(mac, 3, 2, datagram_of("owning")));
  ASSERT_TRUE(packet.add(mac, 0, 9, datagram_of("")));
  // Byte for byte the three seals one after another.
  std::vector<std::uint8_t> alone;
  for (const auto& part : {seal_datagram(key_of(7), 3, 1, datagram_of("world")), seal_datagram(key_of(7), 3, 2, datagram_of("owning")),
                           seal_datagram(key_of(7), 0, 9, datagram_of(""))})
    alone.insert(alone.end(), part.begin(), part.end());
  ASSERT_EQ(packet.size(), alone.size());
  EXPECT_TRUE(std::equal(alone.begin(), alone.end(), packet.data()));
  IntranetOpener opener(key_of(7));
  EXPECT_EQ(open_packet(opener, packet.data(), packet.size()),
            (std::vector<SealVerdict>{SealVerdict::Accepted, SealVerdict::Accepted, SealVerdict::Accepted}));
  // The whole packet again: every record a replay.
  EXPECT_EQ(open_packet(opener, packet.data(), packet.size()),
            (std::vector<SealVerdict>{SealVerdict::Replayed, SealVerdict::Replayed, SealVerdict::Replayed}));
}

TEST(IntranetPacket, APacketHoldsWhatFitsAndRefusesTheRecordThatWouldNot) {
  const IntranetMac mac(key_of(7));
  RawDatagram full;
  full.size = kMaxDatagramBytes;
  SealedPacket packet;
  std::size_t held = 0;
  while (packet.add(mac, 1, held + 1, full)) ++held;
  EXPECT_EQ(held, kMaxIntranetPacketBytes / kMaxSealedBytes);
  EXPECT_EQ(packet.size(), held * kMaxSealedBytes);
  EXPECT_LE(packet.size(), kMaxIntranetPacketBytes);
  // The overloaded add sends the full packet and starts the next with the datagram.
  std::vector<std::size_t> sent;
  packet.add(mac, 1, held + 1, full, [&](const std::uint8_t*, std::size_t size) { sent.push_back(size); });
  EXPECT_EQ(sent, std::vector<std::size_t>{held * kMaxSealedBytes});
  EXPECT_EQ(packet.size(), kMaxSealedBytes);
}

TEST(IntranetPacket, AGoodRecordIsTakenAndWhatFollowsItBrokenIsOneRefusal) {
  const auto good = seal_datagram(key_of(7), 2, 5, datagram_of("decision"));
  const auto next = seal_datagram(key_of(7), 2, 6, datagram_of("report"));
  // Cut anywhere inside the second record: the first still opens, the rest is one Malformed.
  for (std::size_t cut = 1; cut < next.size(); ++cut) {
    std::vector<std::uint8_t> packet(good);
    packet.insert(packet.end(), next.begin(), next.begin() + static_cast<std::ptrdiff_t>(cut));
    IntranetOpener opener(key_of(7));
    EXPECT_EQ(open_packet(opener, packet.data(), packet.size()),
              (std::vector<SealVerdict>{SealVerdict::Accepted, SealVerdict::Malformed}))
        << cut;
  }
  // A record whose length field lies short: the packet is split out of step, and every piece
  // is refused (the first fails its seal, what follows is no record), none taken.
  std::vector<std::uint8_t> liar(good);
  liar[16] = 2;
  liar[17] = 0;
  liar.insert(liar.end(), next.begin(), next.end());
  IntranetOpener opener(key_of(7));
  const auto verdicts = open_packet(opener, liar.data(), liar.size());
  ASSERT_GE(verdicts.size(), 2u);
  EXPECT_EQ(verdicts.front(), SealVerdict::Forged);  // 52 bytes as the header says, the MAC not this one
  for (std::size_t k = 1; k < verdicts.size(); ++k) EXPECT_EQ(verdicts[k], SealVerdict::Malformed) << k;
  EXPECT_EQ(opener.count(SealVerdict::Accepted), 0);
  // Over the packet bound: one refusal, whatever it holds.
  std::vector<std::uint8_t> huge;
  while (huge.size() <= kMaxIntranetPacketBytes) huge.insert(huge.end(), good.begin(), good.end());
  IntranetOpener fresh(key_of(7));
  EXPECT_EQ(open_packet(fresh, huge.data(), huge.size()), std::vector<SealVerdict>{SealVerdict::Malformed});
  EXPECT_TRUE(open_packet(fresh, huge.data(), 0).empty());
}

class KeyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("coulomb-key-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& text, mode_t mode) {
    const std::string path = (dir_ / "team.key").string();
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    ::chmod(path.c_str(), mode);
    return path;
  }
  std::filesystem::path dir_;
};

TEST_F(KeyFile, AKeyIs64HexDigitsReadableByItsOwnerOnly) {
  const IntranetKey k = IntranetKey::load(write(std::string(62, '0') + "1f\n", 0600));
  EXPECT_EQ(k.bytes[31], 0x1f);
  EXPECT_EQ(k.bytes[0], 0x00);
  EXPECT_THROW(IntranetKey::load(write(std::string(64, '0'), 0644)), ConfigError);  // others may read it
  EXPECT_THROW(IntranetKey::load(write(std::string(63, '0'), 0600)), ConfigError);
  EXPECT_THROW(IntranetKey::load(write(std::string(64, 'g'), 0600)), ConfigError);
  EXPECT_THROW(IntranetKey::load(write(std::string(100000, '0'), 0600)), ConfigError);
  EXPECT_THROW(IntranetKey::load((dir_ / "missing.key").string()), ConfigError);
  EXPECT_THROW(IntranetKey::load(dir_.string()), ConfigError);  // a folder
}

TEST_F(KeyFile, AGeneratedKeyIsFreshAndItsFileTextLoadsBackToIt) {
  const IntranetKey a = IntranetKey::generate(), b = IntranetKey::generate();
  EXPECT_NE(a.bytes, b.bytes);  // 2^-256 to fail by chance
  EXPECT_EQ(a.file_text().size(), 65u);
  EXPECT_EQ(IntranetKey::load(write(a.file_text(), 0600)).bytes, a.bytes);
}

}  // namespace
}  // namespace coulomb
