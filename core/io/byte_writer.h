#pragma once
/// Appends the primitive values of Seedwood's binary formats (binary species, seed packs) to a
/// byte vector: bytes, little-endian words, LEB128 varints, zigzag varints, strings and exact
/// decimal floats. Layout of each primitive: docs/seed-format.md ("Primitives").
#include <cstdint>
#include <string_view>
#include <vector>

namespace seedwood::core {

/// Most decimal digits a decimal float may have after the point (see encodeDecimalFloat).
inline constexpr int kMaxDecimalDigits = 6;
/// Largest |mantissa| of a decimal float: 2^40, so mantissa × 8 + digits fits a 64-bit varint.
inline constexpr int64_t kMaxDecimalMantissa = int64_t{1} << 40;

/// The decimal form of a float: `v == float(mantissa / 10^digits)` bit for bit, with the fewest
/// digits; `digits` is -1 when no such form exists within kMaxDecimalDigits and kMaxDecimalMantissa
/// (−0, NaN, infinities, values like 1/3). Pure and deterministic (IEEE double arithmetic only).
struct DecimalFloat {
  int digits = -1;
  int64_t mantissa = 0;
};
[[nodiscard]] DecimalFloat toDecimalFloat(float v);
/// float(mantissa / 10^digits), correctly rounded; precondition: 0 <= digits <= kMaxDecimalDigits.
[[nodiscard]] float fromDecimalFloat(int64_t mantissa, int digits);

/// Zigzag map of a signed integer to an unsigned one (0, -1, 1, -2 … → 0, 1, 2, 3 …).
[[nodiscard]] constexpr uint64_t zigzag(int64_t v) {
  return (static_cast<uint64_t>(v) << 1) ^ static_cast<uint64_t>(v >> 63);
}
/// Inverse of zigzag.
[[nodiscard]] constexpr int64_t unzigzag(uint64_t v) {
  return static_cast<int64_t>(v >> 1) ^ -static_cast<int64_t>(v & 1);
}

/// A growing little-endian byte buffer.
class ByteWriter {
 public:
  void u8(uint8_t v) { bytes_.push_back(v); }
  /// 4 bytes, least significant first.
  void u32(uint32_t v);
  /// LEB128: 7 bits per byte, least significant group first, high bit set on all but the last.
  void varint(uint64_t v);
  /// zigzag(v) as a varint.
  void svarint(int64_t v) { varint(zigzag(v)); }
  /// varint byte length, then the bytes.
  void string(std::string_view s);
  /// Raw bytes.
  void bytes(const uint8_t* data, std::size_t n) { bytes_.insert(bytes_.end(), data, data + n); }
  /// A float, exact: varint(zigzag(mantissa) × 8 + digits) when it has a decimal form, else the
  /// varint 7 followed by the float's IEEE-754 bits as a u32.
  void decimalFloat(float v);

  [[nodiscard]] const std::vector<uint8_t>& data() const { return bytes_; }
  [[nodiscard]] std::vector<uint8_t>& data() { return bytes_; }
  [[nodiscard]] std::size_t size() const { return bytes_.size(); }

 private:
  std::vector<uint8_t> bytes_;
};

}  // namespace seedwood::core
