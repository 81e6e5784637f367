#pragma once
// A 64-bit FNV-1a hash of bytes, for recognising content (scenarios, stems) in checkpoints.
// Not cryptographic: it tells a changed input from the same one, nothing more.
#include <cstdint>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace stemsim {

class ContentHash {
 public:
  ContentHash& add(std::string_view bytes) {
    for (const char c : bytes) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= 0x100000001b3ull;
    }
    return *this;
  }
  /// Adds a field and a separator, so ("ab", "c") and ("a", "bc") differ.
  ContentHash& field(std::string_view bytes) {
    add(bytes);
    return add(std::string_view("\0", 1));
  }
  std::uint64_t value() const { return h_; }
  std::string hex() const { return fmt::format("{:016x}", h_); }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace stemsim
