#include "coulomb/gate/intranet_seal.h"

#include <cstring>
#include <fstream>
#include <stdexcept>

#include <sodium.h>
#include <sys/stat.h>

#include "coulomb/core/errors.h"

namespace coulomb {
namespace {

static_assert(kIntranetKeyBytes == crypto_auth_KEYBYTES && kIntranetMacBytes == crypto_auth_BYTES);
constexpr std::array<std::uint8_t, 4> kMagic{'C', 'L', 'I', 'N'};

void init_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::uint64_t read_u64(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

}  // namespace

IntranetKey IntranetKey::load(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(path, 0, "cannot read the intranet key file");
  if (!S_ISREG(st.st_mode)) throw ConfigError(path, 0, "the intranet key is not a regular file");
  if ((st.st_mode & 077) != 0) throw ConfigError(path, 0, "the intranet key file is readable by others (chmod 600 it)");
  std::ifstream in(path, std::ios::binary);
  // 64 digits and a line end at most: anything longer is not a key, and is not read whole.
  std::string text(80, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (!text.empty() && text.back() == '\n') text.pop_back();
  if (!text.empty() && text.back() == '\r') text.pop_back();
  if (text.size() != 2 * kIntranetKeyBytes)
    throw ConfigError(path, 1, "an intranet key is 64 hexadecimal digits (32 bytes)");
  IntranetKey key;
  for (std::size_t i = 0; i < kIntranetKeyBytes; ++i) {
    const int hi = hex_value(text[2 * i]), lo = hex_value(text[2 * i + 1]);
    if (hi < 0 || lo < 0) throw ConfigError(path, 1, "an intranet key is 64 hexadecimal digits (32 bytes)");
    key.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return key;
}

IntranetKey IntranetKey::generate() {
  init_sodium();
  IntranetKey key;
  randombytes_buf(key.bytes.data(), key.bytes.size());
  return key;
}

std::string IntranetKey::file_text() const {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (std::uint8_t b : bytes) {
    text += digits[b >> 4];
    text += digits[b & 0xf];
  }
  return text + "\n";
}

IntranetMac::IntranetMac(const IntranetKey& key) {
  static_assert(sizeof(crypto_auth_hmacsha512256_state) == sizeof keyed_ && alignof(crypto_auth_hmacsha512256_state) <= 8);
  init_sodium();
  crypto_auth_hmacsha512256_state state;
  crypto_auth_hmacsha512256_init(&state, key.bytes.data(), key.bytes.size());
  std::memcpy(keyed_.data(), &state, sizeof state);
  sodium_memzero(&state, sizeof state);
}

IntranetMac::~IntranetMac() { sodium_memzero(keyed_.data(), keyed_.size()); }

void IntranetMac::sign(const std::uint8_t* data, std::size_t size, std::uint8_t* mac) const {
  crypto_auth_hmacsha512256_state state;
  std::memcpy(&state, keyed_.data(), sizeof state);
  crypto_auth_hmacsha512256_update(&state, data, size);
  crypto_auth_hmacsha512256_final(&state, mac);  // which wipes the state
}

bool IntranetMac::verifies(const std::uint8_t* data, std::size_t size, const std::uint8_t* mac) const {
  std::array<std::uint8_t, kIntranetMacBytes> expected;
  sign(data, size, expected.data());
  const bool same = crypto_verify_32(expected.data(), mac) == 0;
  sodium_memzero(expected.data(), expected.size());
  return same;
}

std::vector<std::uint8_t> seal_datagram(const IntranetKey& key, int sender, std::uint64_t sequence, const RawDatagram& datagram) {
  SealedDatagram sealed;
  const std::size_t size = seal_datagram(IntranetMac(key), sender, sequence, datagram, sealed);
  return {sealed.begin(), sealed.begin() + static_cast<std::ptrdiff_t>(size)};
}

namespace {

// Seals into out, which has room for kIntranetHeaderBytes + datagram.size + kIntranetMacBytes.
std::size_t seal_into(const IntranetMac& mac, int sender, std::uint64_t sequence, const RawDatagram& datagram,
                      std::uint8_t* out) {
  if (sender < 0 || sender >= kIntranetSenders) throw std::invalid_argument("intranet sender out of range");
  if (datagram.size > kMaxDatagramBytes) throw std::invalid_argument("intranet datagram longer than its bound");
  std::memcpy(out, kMagic.data(), kMagic.size());
  out[4] = static_cast<std::uint8_t>(kIntranetSealVersion & 0xff);
  out[5] = static_cast<std::uint8_t>(kIntranetSealVersion >> 8);
  out[6] = static_cast<std::uint8_t>(sender);
  out[7] = 0;
  for (int i = 0; i < 8; ++i) out[8 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(sequence >> (8 * i));
  out[16] = static_cast<std::uint8_t>(datagram.size & 0xff);
  out[17] = static_cast<std::uint8_t>(datagram.size >> 8);
  std::memcpy(out + kIntranetHeaderBytes, datagram.bytes.data(), datagram.size);
  const std::size_t signed_bytes = kIntranetHeaderBytes + datagram.size;
  mac.sign(out, signed_bytes, out + signed_bytes);
  return signed_bytes + kIntranetMacBytes;
}

}  // namespace

std::size_t seal_datagram(const IntranetMac& mac, int sender, std::uint64_t sequence, const RawDatagram& datagram,
                          SealedDatagram& out) {
  return seal_into(mac, sender, sequence, datagram, out.data());
}

bool SealedPacket::add(const IntranetMac& mac, int sender, std::uint64_t sequence, const RawDatagram& datagram) {
  if (datagram.size > kMaxDatagramBytes) throw std::invalid_argument("intranet datagram longer than its bound");
  if (kIntranetHeaderBytes + datagram.size + kIntranetMacBytes > packet_.room()) return false;
  packet_.grow(seal_into(mac, sender, sequence, datagram, packet_.end()));
  return true;
}

IntranetOpener::IntranetOpener(const IntranetKey& key) : mac_(key) {}

SealVerdict IntranetOpener::open(const std::uint8_t* data, std::size_t size, RawDatagram& datagram, int& sender) {
  auto verdict = [&](SealVerdict v) {
    ++counts_[static_cast<std::size_t>(v)];
    return v;
  };
  if (size < kIntranetHeaderBytes + kIntranetMacBytes || size > kMaxSealedBytes) return verdict(SealVerdict::Malformed);
  if (std::memcmp(data, kMagic.data(), kMagic.size()) != 0) return verdict(SealVerdict::Malformed);
  const std::uint16_t version = static_cast<std::uint16_t>(data[4] | (data[5] << 8));
  const std::size_t length = static_cast<std::size_t>(data[16] | (data[17] << 8));
  if (version != kIntranetSealVersion || data[6] >= kIntranetSenders || data[7] != 0 ||
      size != kIntranetHeaderBytes + length + kIntranetMacBytes)
    return verdict(SealVerdict::Malformed);
  const std::size_t signed_bytes = kIntranetHeaderBytes + length;
  if (!mac_.verifies(data, signed_bytes, data + signed_bytes)) return verdict(SealVerdict::Forged);
  Window& w = windows_[data[6]];
  const std::uint64_t sequence = read_u64(data + 8);
  if (!w.any || sequence > w.highest) {
    const std::uint64_t shift = w.any ? sequence - w.highest : kReplayWindow;
    w.seen = shift >= static_cast<std::uint64_t>(kReplayWindow) ? 0 : w.seen << shift;
    w.seen |= 1;
    w.highest = sequence;
    w.any = true;
  } else {
    const std::uint64_t behind = w.highest - sequence;
    if (behind >= static_cast<std::uint64_t>(kReplayWindow)) return verdict(SealVerdict::TooOld);
    const std::uint64_t bit = std::uint64_t{1} << behind;
    if ((w.seen & bit) != 0) return verdict(SealVerdict::Replayed);
    w.seen |= bit;
  }
  datagram.size = static_cast<std::uint16_t>(length);
  std::memcpy(datagram.bytes.data(), data + kIntranetHeaderBytes, length);
  sender = data[6];
  return verdict(SealVerdict::Accepted);
}

}  // namespace coulomb
