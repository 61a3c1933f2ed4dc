#pragma once
// The team intranet on the wire: every datagram (the Transfer layer's intranet bytes,
// intranet.h) travels sealed with the team's key, so a robot takes datagrams from its own team
// only, and each at most once. Format version 2, little-endian; a sealed record is
//   [0..3] "CLIN"  [4..5] version (u16)  [6] sender (u8: 0 the coach, 1..5 the players)
//   [7] 0 (reserved)  [8..15] sequence (u64, per sender, increasing)  [16..17] length n (u16)
//   [18..18+n) the datagram  [18+n..50+n) HMAC-SHA-512/256 (libsodium crypto_auth) of all before
// and a UDP datagram (a packet) holds one or more records back to back, at most
// kMaxIntranetPacketBytes: a cycle's reports leave a robot as one packet, not four, which a
// team's radio link and the kernel both pay per packet (version 1 had one record a packet).
// A receiver keeps, per sender, the highest sequence taken and which of the 64 before it it
// took (the sliding window of IPsec and DTLS): a datagram seen before, or older than the
// window, is refused even when its seal is good. Only a datagram whose seal verifies moves
// the window: a forger cannot push the window past the team's real datagrams.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coulomb/gate/packed_records.h"
#include "coulomb/protocol/raw_percepts.h"

namespace coulomb {

constexpr std::uint16_t kIntranetSealVersion = 2;
constexpr std::size_t kIntranetKeyBytes = 32;
constexpr std::size_t kIntranetMacBytes = 32;
constexpr std::size_t kIntranetHeaderBytes = 18;
constexpr std::size_t kMaxSealedBytes = kIntranetHeaderBytes + kMaxDatagramBytes + kIntranetMacBytes;
constexpr std::size_t kMaxIntranetPacketBytes = kMaxPacketBytes;
static_assert(kMaxSealedBytes <= kMaxIntranetPacketBytes);
constexpr RecordLayout kSealedRecordLayout{kIntranetHeaderBytes, 16, kIntranetMacBytes};
static_assert(kSealedRecordLayout.valid());
constexpr int kIntranetSenders = 6;  // the coach and five players
constexpr int kReplayWindow = 64;

// The team key: a file of 64 hexadecimal digits (and an optional newline), readable by its
// owner only. Throws ConfigError naming the file when it is missing, malformed or readable by
// others (a key the whole robot can read is not a secret).
struct IntranetKey {
  std::array<std::uint8_t, kIntranetKeyBytes> bytes{};
  static IntranetKey load(const std::string& path);
  // A fresh secret from libsodium's generator (the system's entropy): never from a seeded
  // generator, whose draws anyone with the seed could repeat.
  static IntranetKey generate();
  // The key file's text, as load reads it: 64 hexadecimal digits and a newline.
  std::string file_text() const;
};

// HMAC-SHA-512/256 (what crypto_auth computes) under one key, with the key's two padded
// blocks hashed once here rather than for every datagram: that was two of the four SHA-512
// blocks a seal of up to 93 bytes cost (five above). In a served match every report and
// coach datagram is sealed and opened twice, serve opening and sealing it again between.
class IntranetMac {
 public:
  explicit IntranetMac(const IntranetKey& key);
  ~IntranetMac();  // the keyed state is as secret as the key
  IntranetMac(const IntranetMac&) = default;
  IntranetMac& operator=(const IntranetMac&) = default;
  void sign(const std::uint8_t* data, std::size_t size, std::uint8_t* mac) const;  // kIntranetMacBytes
  bool verifies(const std::uint8_t* data, std::size_t size, const std::uint8_t* mac) const;  // in constant time

 private:
  alignas(8) std::array<unsigned char, 416> keyed_{};  // crypto_auth_hmacsha512256_state
};

// The sealed bytes of one datagram; throws std::invalid_argument for a sender out of range.
using SealedDatagram = std::array<std::uint8_t, kMaxSealedBytes>;
std::size_t seal_datagram(const IntranetMac& mac, int sender, std::uint64_t sequence, const RawDatagram& datagram,
                          SealedDatagram& out);  // no allocation: the robot's cycle calls it
std::vector<std::uint8_t> seal_datagram(const IntranetKey& key, int sender, std::uint64_t sequence, const RawDatagram& datagram);

// Sealed records packed into one packet, in the order added.
class SealedPacket {
 public:
  // Seals the datagram onto the packet; false, with nothing written, when it does not fit:
  // send this packet, clear it, and add the datagram again (an empty packet holds any one).
  // Throws std::invalid_argument for a sender out of range.
  bool add(const IntranetMac& mac, int sender, std::uint64_t sequence, const RawDatagram& datagram);
  // As add, a full packet first handed to send(data, size) and another started.
  template <class Send>
  void add(const IntranetMac& mac, int sender, std::uint64_t sequence, const RawDatagram& datagram, Send&& send) {
    if (add(mac, sender, sequence, datagram)) return;
    send(data(), size());
    clear();
    add(mac, sender, sequence, datagram);
  }
  void clear() { packet_.clear(); }
  bool empty() const { return packet_.empty(); }
  const std::uint8_t* data() const { return packet_.data(); }
  std::size_t size() const { return packet_.size(); }

 private:
  PacketBuffer packet_;
};

// A packet's sealed records, in order (packed_records.h): what cannot be delimited is the last,
// and opens as Malformed.
inline PackedRecords sealed_records(const std::uint8_t* data, std::size_t size) {
  return PackedRecords(kSealedRecordLayout, data, size);
}

enum class SealVerdict : std::uint8_t { Accepted, Malformed, Forged, Replayed, TooOld, Count };
constexpr int kSealVerdictCount = static_cast<int>(SealVerdict::Count);

class IntranetOpener {
 public:
  explicit IntranetOpener(const IntranetKey& key);
  // The datagram and its sender when the verdict is Accepted; untouched otherwise.
  SealVerdict open(const std::uint8_t* data, std::size_t size, RawDatagram& datagram, int& sender);
  int count(SealVerdict v) const { return counts_[static_cast<std::size_t>(v)]; }
  const IntranetMac& mac() const { return mac_; }  // the team key's, to seal with as well
  // Every record of a packet opened in turn: take(verdict, datagram, sender) for each, the
  // datagram and sender meaningful when the verdict is Accepted.
  template <class Take>
  void open_packet(const std::uint8_t* data, std::size_t size, Take&& take) {
    auto records = sealed_records(data, size);
    const std::uint8_t* record = nullptr;
    std::size_t n = 0;
    while (records.next(record, n)) {
      RawDatagram datagram;
      int sender = -1;
      const SealVerdict v = open(record, n, datagram, sender);
      take(v, datagram, sender);
    }
  }

 private:
  struct Window {
    bool any{false};
    std::uint64_t highest{0};
    std::uint64_t seen{0};  // bit k: highest - k was taken
  };
  IntranetMac mac_;
  std::array<Window, kIntranetSenders> windows_{};
  std::array<int, kSealVerdictCount> counts_{};
};

}  // namespace coulomb
