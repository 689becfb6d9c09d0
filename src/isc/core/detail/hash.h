#pragma once
// A 64-bit FNV-1a hash, for content keys and checksums (not for security:
// it detects accidental damage and tells inputs apart, it does not resist a
// deliberate forgery).

#include <cstddef>
#include <cstdint>
#include <string>

namespace isc {

class Fnv1a64 {
 public:
  Fnv1a64& add(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      state_ ^= p[i];
      state_ *= 0x100000001b3ULL;
    }
    return *this;
  }
  Fnv1a64& add(const std::string& text) {
    add(text.data(), text.size());
    const char separator = '\0';  // "ab"+"c" differs from "a"+"bc"
    return add(&separator, 1);
  }
  std::uint64_t value() const { return state_; }
  /// 16 lowercase hex digits.
  std::string hex() const {
    static const char* digits = "0123456789abcdef";
    std::string out(16, '0');
    for (int i = 0; i < 16; ++i) out[static_cast<std::size_t>(i)] = digits[(state_ >> (60 - 4 * i)) & 0xF];
    return out;
  }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace isc
