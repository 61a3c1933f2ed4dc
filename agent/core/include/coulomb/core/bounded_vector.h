#pragma once
// A fixed-capacity vector: the per-cycle path never allocates, so every list that crosses a
// layer boundary has a capacity known at compile time.
#include <array>
#include <cstddef>
#include <stdexcept>

namespace coulomb {

template <typename T, std::size_t N>
class BoundedVector {
 public:
  BoundedVector() = default;
  // Assignment copies the live items only: messages of several KiB (a percept frame holds 24
  // datagram buffers) are reassigned three times every cycle for every robot, most of them
  // near empty. (A copy-constructed one still zeroes its storage first.)
  BoundedVector(const BoundedVector& other) : size_(other.size_) { copy_items(other); }
  BoundedVector& operator=(const BoundedVector& other) {
    if (this != &other) {
      copy_items(other);
      size_ = other.size_;
    }
    return *this;
  }

  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }
  void clear() { size_ = 0; }
  void truncate(std::size_t n) {
    if (n < size_) size_ = n;
  }

  // Returns false (and drops the value) when full: callers report the overflow.
  bool push_back(const T& value) {
    if (size_ == N) return false;
    items_[size_++] = value;
    return true;
  }
  T& operator[](std::size_t i) { return items_[i]; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T& at(std::size_t i) {
    if (i >= size_) throw std::out_of_range("BoundedVector::at");
    return items_[i];
  }
  const T& at(std::size_t i) const {
    if (i >= size_) throw std::out_of_range("BoundedVector::at");
    return items_[i];
  }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }
  T& back() { return items_[size_ - 1]; }

 private:
  void copy_items(const BoundedVector& other) {
    for (std::size_t i = 0; i < other.size_; ++i) items_[i] = other.items_[i];
  }

  std::array<T, N> items_{};
  std::size_t size_{0};
};

}  // namespace coulomb
