#pragma once
// Little-endian fields in a fixed buffer, for the wire formats (the device datagrams, the
// intranet). A writer that runs out of room and a reader that runs past the end or meets a
// non-finite number stop being ok(); callers check once at the end, so a defect is never
// half-used.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace coulomb {

class ByteWriter {
 public:
  ByteWriter(std::uint8_t* buffer, std::size_t capacity) : buffer_(buffer), capacity_(capacity) {}
  bool ok() const { return ok_; }
  std::size_t size() const { return size_; }

  void u8(std::uint8_t v) {
    if (size_ >= capacity_) {
      ok_ = false;
      return;
    }
    buffer_[size_++] = v;
  }
  void u16(std::uint16_t v) { unsigned_bytes(v, 2); }
  void u32(std::uint32_t v) { unsigned_bytes(v, 4); }
  void i16(std::int16_t v) { unsigned_bytes(static_cast<std::uint16_t>(v), 2); }
  void i64(std::int64_t v) { unsigned_bytes(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    unsigned_bytes(bits, 8);
  }
  // Writes a u16 at `offset` (already written), e.g. a length known only at the end.
  void patch_u16(std::size_t offset, std::uint16_t v) {
    if (offset + 2 > size_) {
      ok_ = false;
      return;
    }
    buffer_[offset] = static_cast<std::uint8_t>(v & 0xff);
    buffer_[offset + 1] = static_cast<std::uint8_t>(v >> 8);
  }

 private:
  void unsigned_bytes(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) u8(static_cast<std::uint8_t>((v >> (8 * i)) & 0xff));
  }
  std::uint8_t* buffer_;
  std::size_t capacity_;
  std::size_t size_{0};
  bool ok_{true};
};

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t begin, std::size_t end) : data_(data), pos_(begin), end_(end) {}
  bool ok() const { return ok_; }
  bool at_end() const { return pos_ == end_; }
  std::size_t remaining() const { return end_ - pos_; }
  void fail() { ok_ = false; }

  std::uint8_t u8() {
    if (pos_ >= end_) {
      ok_ = false;
      return 0;
    }
    return data_[pos_++];
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(unsigned_bytes(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(unsigned_bytes(4)); }
  std::int16_t i16() { return static_cast<std::int16_t>(static_cast<std::uint16_t>(unsigned_bytes(2))); }
  std::int64_t i64() { return static_cast<std::int64_t>(unsigned_bytes(8)); }
  // Every number on the wire is finite: a NaN or an infinity is a defect.
  double f64() {
    const std::uint64_t bits = unsigned_bytes(8);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) ok_ = false;
    return v;
  }
  double in_range(double lo, double hi) {
    const double v = f64();
    if (!(v >= lo && v <= hi)) ok_ = false;
    return v;
  }
  bool boolean() {
    const std::uint8_t v = u8();
    if (v > 1) ok_ = false;
    return v == 1;
  }

 private:
  std::uint64_t unsigned_bytes(int n) {
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return v;
  }
  const std::uint8_t* data_;
  std::size_t pos_, end_;
  bool ok_{true};
};

}  // namespace coulomb
