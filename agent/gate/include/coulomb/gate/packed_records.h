#pragma once
// Several of a wire format's records in one UDP datagram (a packet), back to back, each
// delimited by the u16 little-endian length field its header carries: the team intranet's
// sealed records (intranet_seal.h) and the device datagrams (device_wire.h). The kernel and a
// radio link pay per packet, so a cycle's records travel in one.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace coulomb {

// Under an Ethernet or Wi-Fi MTU of 1500 less the IPv4 and UDP headers (1472), with room for
// a tunnel's: a packet is never fragmented on the way.
constexpr std::size_t kMaxPacketBytes = 1400;

// Where a format's record keeps its length: a record is header + length + trailer bytes.
struct RecordLayout {
  std::size_t header_bytes;
  std::size_t length_offset;  // of the u16, inside the header
  std::size_t trailer_bytes;  // after the payload (a seal's MAC)
  constexpr bool valid() const { return header_bytes > 0 && length_offset + 2 <= header_bytes; }
};

// A packet's records, in order. What cannot be delimited (a header cut short, a length past
// the packet's end, a packet over kMaxPacketBytes) is yielded whole as the last record, which
// the format's decoder refuses: a receiver counts one refusal for it and reads nothing after
// it. Every record is at least a header long, so a packet yields a bounded number.
class PackedRecords {
 public:
  // The layout is a constant of its format (kSealedRecordLayout, kDeviceRecordLayout), checked there.
  PackedRecords(const RecordLayout& layout, const std::uint8_t* data, std::size_t size)
      : layout_(layout), data_(data), left_(size) {}
  // The next record; false after the last.
  bool next(const std::uint8_t*& record, std::size_t& size) {
    if (left_ == 0) return false;
    record = data_;
    size = left_;
    if (left_ <= kMaxPacketBytes && left_ >= layout_.header_bytes) {
      const std::size_t length =
          static_cast<std::size_t>(data_[layout_.length_offset] | (data_[layout_.length_offset + 1] << 8));
      const std::size_t whole = layout_.header_bytes + length + layout_.trailer_bytes;
      if (whole <= left_) size = whole;
    }
    data_ += size;
    left_ -= size;
    return true;
  }

 private:
  RecordLayout layout_;
  const std::uint8_t* data_;
  std::size_t left_;
};

// A packet being filled, records appended whole.
class PacketBuffer {
 public:
  // false, with nothing written, when the record does not fit: send this packet, clear it,
  // and append again (an empty packet holds any record of a format whose largest fits).
  bool append(const std::uint8_t* record, std::size_t size) {
    if (size > bytes_.size() - size_) return false;
    std::memcpy(bytes_.data() + size_, record, size);
    size_ += size;
    return true;
  }
  void clear() { size_ = 0; }
  bool empty() const { return size_ == 0; }
  const std::uint8_t* data() const { return bytes_.data(); }
  std::size_t size() const { return size_; }
  std::size_t room() const { return bytes_.size() - size_; }
  std::uint8_t* end() { return bytes_.data() + size_; }
  void grow(std::size_t n) { size_ += n; }  // n bytes written at end(), at most room()

 private:
  std::array<std::uint8_t, kMaxPacketBytes> bytes_{};
  std::size_t size_{0};
};

}  // namespace coulomb
