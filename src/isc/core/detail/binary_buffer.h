#pragma once
// Byte buffers for isc's binary files (cache entries, banks): a Writer that
// appends values in native byte order, and a Reader over a checked buffer
// that throws IoError on any read past its end, so that a truncated or
// forged file is refused instead of read out of bounds.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "isc/core/exceptions.h"

namespace isc::detail {

class Writer {
 public:
  template <typename T>
  void put(const T& value) {
    bytes(&value, sizeof(T));
  }
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const char*>(data);
    buffer_.insert(buffer_.end(), p, p + size);
  }
  void text(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  void floats(const std::vector<float>& v) {
    put(static_cast<std::int32_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(float));
  }
  std::vector<char>& buffer() { return buffer_; }

 private:
  std::vector<char> buffer_;
};

/// Reads from a checked buffer; any read past its end throws.
class Reader {
 public:
  Reader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <typename T>
  T get() {
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  const char* take(std::size_t n) {
    if (n > size_ - at_) throw IoError("truncated");
    const char* p = data_ + at_;
    at_ += n;
    return p;
  }
  std::string text() {
    const auto n = get<std::uint32_t>();
    return std::string(take(n), n);
  }
  /// A count, then that many floats, each finite (else IoError).
  std::vector<float> floats() {
    const auto count = get<std::int32_t>();
    if (count < 0 || static_cast<std::uint64_t>(count) > size_ - at_) throw IoError("floats");
    std::vector<float> v(static_cast<std::size_t>(count));
    if (count > 0) std::memcpy(v.data(), take(v.size() * sizeof(float)), v.size() * sizeof(float));
    for (float x : v)
      if (!std::isfinite(x)) throw IoError("non-finite value");
    return v;
  }
  bool done() const { return at_ == size_; }

 private:
  const char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace isc::detail
