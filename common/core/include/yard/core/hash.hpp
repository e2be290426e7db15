#pragma once
/// FNV-1a 64: a stable digest, identical on every platform, for yard and snapshot hashes.

#include <cstdint>
#include <string_view>
#include <type_traits>

namespace yard::core {

class Fnv1a {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      state_ ^= p[i];
      state_ *= 0x100000001b3ULL;
    }
  }
  /// Integers are fed little-endian byte by byte so the digest does not depend on the host.
  template <typename T>
  requires std::is_integral_v<T> || std::is_enum_v<T>
  void value(T v) {
    auto u = static_cast<std::uint64_t>(v);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      const auto byte = static_cast<unsigned char>((u >> (8 * i)) & 0xFFU);
      bytes(&byte, 1);
    }
  }
  void text(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }
  [[nodiscard]] std::uint64_t digest() const { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ULL;
};

}  // namespace yard::core
