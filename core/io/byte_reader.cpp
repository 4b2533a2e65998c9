#include "io/byte_reader.h"

#include <bit>

#include "io/byte_writer.h"

namespace seedwood::core {

bool isValidUtf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    }
    if (c >= 0xC2 && c <= 0xDF) n = 1, cp = c & 0x1Fu;
    else if (c >= 0xE0 && c <= 0xEF) n = 2, cp = c & 0x0Fu;
    else if (c >= 0xF0 && c <= 0xF4) n = 3, cp = c & 0x07u;
    else return false;
    if (s.size() - i <= n) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    if ((n == 2 && cp < 0x800) || (n == 3 && (cp < 0x10000 || cp > 0x10FFFF)) || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

bool ByteReader::failAt(std::size_t at, std::string_view pointer, std::string message) {
  if (!error_) error_ = ByteError{at, std::string(pointer), std::move(message)};
  return false;
}

bool ByteReader::need(std::size_t n, std::string_view pointer) {
  if (error_) return false;
  if (remaining() < n) {
    return fail(pointer, "truncated: " + std::to_string(n) + " more byte" + (n == 1 ? "" : "s") + " expected, " +
                             std::to_string(remaining()) + " left");
  }
  return true;
}

bool ByteReader::u8(uint8_t& out, std::string_view pointer) {
  if (!need(1, pointer)) return false;
  out = bytes_[pos_++];
  return true;
}

bool ByteReader::u32(uint32_t& out, std::string_view pointer) {
  if (!need(4, pointer)) return false;
  out = 0;
  for (int i = 0; i < 4; ++i) out |= static_cast<uint32_t>(bytes_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
  pos_ += 4;
  return true;
}

bool ByteReader::varint(uint64_t& out, std::string_view pointer) {
  if (error_) return false;
  const std::size_t start = pos_;
  uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (pos_ >= bytes_.size()) {
      pos_ = start;
      return fail(pointer, "truncated: a varint runs past the end");
    }
    const uint8_t b = bytes_[pos_++];
    if (shift == 63 && b > 1) return failAt(base_ + start, pointer, "varint larger than 64 bits");
    v |= static_cast<uint64_t>(b & 0x7F) << shift;
    if (!(b & 0x80)) {
      if (b == 0 && pos_ - start > 1) return failAt(base_ + start, pointer, "overlong varint (a trailing zero group)");
      out = v;
      return true;
    }
  }
  return failAt(base_ + start, pointer, "varint longer than 10 bytes");
}

bool ByteReader::svarint(int64_t& out, std::string_view pointer) {
  uint64_t v = 0;
  if (!varint(v, pointer)) return false;
  out = unzigzag(v);
  return true;
}

bool ByteReader::count(std::size_t& out, std::size_t limit, std::size_t minBytesEach, std::string_view pointer) {
  const std::size_t at = offset();
  uint64_t v = 0;
  if (!varint(v, pointer)) return false;
  if (v > limit) return failAt(at, pointer, "count " + std::to_string(v) + " is more than the " + std::to_string(limit) + " allowed");
  if (minBytesEach > 0 && v > remaining() / minBytesEach) {
    return failAt(at, pointer, "count " + std::to_string(v) + " needs at least " + std::to_string(v * minBytesEach) +
                                   " bytes, only " + std::to_string(remaining()) + " left");
  }
  out = static_cast<std::size_t>(v);
  return true;
}

bool ByteReader::choice(uint8_t& out, uint8_t n, std::string_view pointer) {
  const std::size_t at = offset();
  uint8_t v = 0;
  if (!u8(v, pointer)) return false;
  if (v >= n) return failAt(at, pointer, "must be in [0, " + std::to_string(n - 1) + "], got " + std::to_string(v));
  out = v;
  return true;
}

bool ByteReader::string(std::string& out, std::size_t maxChars, std::string_view pointer) {
  const std::size_t at = offset();
  uint64_t n = 0;
  if (!varint(n, pointer)) return false;
  if (n > maxChars * 4) {
    return failAt(at, pointer, "string of " + std::to_string(n) + " bytes, more than " + std::to_string(maxChars) +
                                   " characters can take");
  }
  std::span<const uint8_t> b;
  if (!bytes(b, static_cast<std::size_t>(n), pointer)) return false;
  std::string s(reinterpret_cast<const char*>(b.data()), b.size());
  if (!isValidUtf8(s)) return failAt(at, pointer, "string is not valid UTF-8");
  std::size_t chars = 0;
  for (const char c : s) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  if (chars > maxChars) {
    return failAt(at, pointer, "must be at most " + std::to_string(maxChars) + " characters, got " + std::to_string(chars));
  }
  out = std::move(s);
  return true;
}

bool ByteReader::bytes(std::span<const uint8_t>& out, std::size_t n, std::string_view pointer) {
  if (!need(n, pointer)) return false;
  out = bytes_.subspan(pos_, n);
  pos_ += n;
  return true;
}

bool ByteReader::decimalFloat(float& out, std::string_view pointer) {
  const std::size_t at = offset();
  uint64_t tag = 0;
  if (!varint(tag, pointer)) return false;
  const int digits = static_cast<int>(tag & 7);
  float v = 0;
  if (digits == 7) {
    if (tag != 7) return failAt(at, pointer, "invalid number tag " + std::to_string(tag));
    uint32_t bits = 0;
    if (!u32(bits, pointer)) return false;
    v = std::bit_cast<float>(bits);
    if (toDecimalFloat(v).digits >= 0) return failAt(at, pointer, "non-canonical number: raw bits of a decimal value");
  } else {
    const int64_t m = unzigzag(tag >> 3);
    if (digits > kMaxDecimalDigits || m > kMaxDecimalMantissa || m < -kMaxDecimalMantissa) {
      return failAt(at, pointer, "invalid number tag " + std::to_string(tag));
    }
    v = fromDecimalFloat(m, digits);
    const DecimalFloat canonical = toDecimalFloat(v);
    if (canonical.digits != digits || canonical.mantissa != m) return failAt(at, pointer, "non-canonical number");
  }
  out = v;
  return true;
}

}  // namespace seedwood::core
