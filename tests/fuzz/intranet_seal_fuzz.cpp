// Any bytes at the intranet port: split into records that cover them exactly, each refused
// with a verdict or (sealed with the key) accepted, and then exactly what sealing it gives.
#include <cstring>

#include "coulomb/gate/intranet_seal.h"

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  coulomb::IntranetKey key;
  key.bytes.fill(0x5a);
  static coulomb::IntranetOpener opener(key);  // the window persists across inputs, as on a robot
  // A packet: every record opened in turn, each inside the packet and past the one before.
  auto records = coulomb::sealed_records(data, size);
  const std::uint8_t* record = nullptr;
  std::size_t n = 0;
  const std::uint8_t* end = data;
  while (records.next(record, n)) {
    if (record != end || n == 0 || record + n > data + size) __builtin_trap();
    end = record + n;
    coulomb::RawDatagram datagram;
    int sender = -1;
    if (opener.open(record, n, datagram, sender) != coulomb::SealVerdict::Accepted) continue;
    std::uint64_t sequence = 0;
    for (int i = 7; i >= 0; --i) sequence = (sequence << 8) | record[8 + i];
    const auto again = coulomb::seal_datagram(key, sender, sequence, datagram);
    if (again.size() != n || std::memcmp(again.data(), record, n) != 0) __builtin_trap();
  }
  if (end != data + size) __builtin_trap();  // every byte in some record
  return 0;
}
