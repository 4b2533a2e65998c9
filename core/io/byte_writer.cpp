#include "io/byte_writer.h"

#include <bit>
#include <cmath>

namespace seedwood::core {

namespace {
constexpr double kPow10[kMaxDecimalDigits + 1] = {1, 10, 100, 1e3, 1e4, 1e5, 1e6};
}  // namespace

DecimalFloat toDecimalFloat(float v) {
  if (!std::isfinite(v)) return {};
  const auto bits = std::bit_cast<uint32_t>(v);
  for (int d = 0; d <= kMaxDecimalDigits; ++d) {
    // v × 10^d is exact in a double (24 + 20 bits); the quotient below is correctly rounded.
    const double m = std::round(static_cast<double>(v) * kPow10[d]);
    if (!(std::fabs(m) <= static_cast<double>(kMaxDecimalMantissa))) return {};
    const auto mi = static_cast<int64_t>(m);
    if (std::bit_cast<uint32_t>(fromDecimalFloat(mi, d)) == bits) return {d, mi};
  }
  return {};
}

float fromDecimalFloat(int64_t mantissa, int digits) {
  return static_cast<float>(static_cast<double>(mantissa) / kPow10[digits]);
}

void ByteWriter::u32(uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

void ByteWriter::varint(uint64_t v) {
  while (v >= 0x80) {
    bytes_.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  bytes_.push_back(static_cast<uint8_t>(v));
}

void ByteWriter::string(std::string_view s) {
  varint(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void ByteWriter::decimalFloat(float v) {
  const DecimalFloat d = toDecimalFloat(v);
  if (d.digits < 0) {
    varint(7);
    u32(std::bit_cast<uint32_t>(v));
  } else {
    varint(zigzag(d.mantissa) * 8 + static_cast<uint64_t>(d.digits));
  }
}

}  // namespace seedwood::core
