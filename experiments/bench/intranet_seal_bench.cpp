// The team intranet's seal, per datagram: HMAC-SHA-512/256 with the key's blocks hashed once
// (IntranetMac, what the channels and serve use) against libsodium's one-shot crypto_auth,
// which hashes them again for every datagram.
#include <benchmark/benchmark.h>
#include <sodium.h>

#include <optional>
#include <vector>

#include "coulomb/gate/intranet_seal.h"

namespace {

constexpr std::size_t kReportBytes = 80;  // a player's report: at most 96 (kMaxDatagramBytes)

coulomb::IntranetKey bench_key() {
  coulomb::IntranetKey key;
  for (std::size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = static_cast<std::uint8_t>(i * 13 + 5);
  return key;
}

coulomb::RawDatagram report() {
  coulomb::RawDatagram d;
  d.size = kReportBytes;
  for (std::size_t i = 0; i < kReportBytes; ++i) d.bytes[i] = static_cast<std::uint8_t>(i);
  return d;
}

void BM_SealWithKeyedMac(benchmark::State& state) {
  const coulomb::IntranetMac mac(bench_key());
  const coulomb::RawDatagram d = report();
  coulomb::SealedDatagram out;
  std::uint64_t sequence = 0;
  for (auto _ : state) benchmark::DoNotOptimize(coulomb::seal_datagram(mac, 2, ++sequence, d, out));
}

void BM_CryptoAuthOneShot(benchmark::State& state) {
  const coulomb::IntranetKey key = bench_key();
  coulomb::SealedDatagram sealed;
  const std::size_t signed_bytes = coulomb::seal_datagram(coulomb::IntranetMac(key), 2, 1, report(), sealed) - coulomb::kIntranetMacBytes;
  std::array<std::uint8_t, coulomb::kIntranetMacBytes> mac{};
  for (auto _ : state) {
    crypto_auth(mac.data(), sealed.data(), signed_bytes, key.bytes.data());
    benchmark::DoNotOptimize(mac);
  }
}

void BM_OpenASealedReport(benchmark::State& state) {
  constexpr std::size_t kBatch = 1024;  // sealed beforehand, each with the next sequence
  const coulomb::IntranetKey key = bench_key();
  const coulomb::IntranetMac mac(key);
  std::vector<coulomb::SealedDatagram> sealed(kBatch);
  std::vector<std::size_t> sizes(kBatch);
  for (std::size_t i = 0; i < kBatch; ++i) sizes[i] = coulomb::seal_datagram(mac, 2, i + 1, report(), sealed[i]);
  std::optional<coulomb::IntranetOpener> opener;
  coulomb::RawDatagram out;
  int sender = -1;
  std::size_t next = kBatch;
  for (auto _ : state) {
    if (next == kBatch) {  // a new receiver, whose window has seen none of them
      opener.emplace(key);
      next = 0;
    }
    if (opener->open(sealed[next].data(), sizes[next], out, sender) != coulomb::SealVerdict::Accepted) state.SkipWithError("refused");
    ++next;
  }
}

}  // namespace

BENCHMARK(BM_SealWithKeyedMac);
BENCHMARK(BM_CryptoAuthOneShot);
BENCHMARK(BM_OpenASealedReport);
BENCHMARK_MAIN();
