#pragma once
/// FNV-1a 64-bit hashing of raw bytes, used for golden skeleton hashes and cache keys.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace seedwood::core {

/// Incremental FNV-1a (64-bit). Feeding the same bytes in the same order gives the same value everywhere.
class Hasher {
public:
  void bytes(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) {
      h_ ^= p[i];
      h_ *= 0x100000001B3ull;
    }
  }
  /// Hashes the object representation of a trivially copyable value (floats hash their bits).
  template <class T>
    requires std::is_trivially_copyable_v<T>
  void value(const T& v) {
    unsigned char buf[sizeof(T)];
    std::memcpy(buf, &v, sizeof(T));
    bytes(buf, sizeof(T));
  }
  [[nodiscard]] uint64_t digest() const { return h_; }

private:
  uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace seedwood::core
