#pragma once
/// Reads the primitives ByteWriter writes (core/io/byte_writer.h) from untrusted bytes: every read
/// is bounds-checked, a varint must be canonical (no overlong form, at most 64 bits), a string must
/// be valid UTF-8 within a length, a decimal float canonical. The first failure is kept with its
/// byte offset and the JSON pointer of the value being read; later reads then fail too.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace seedwood::core {

/// True if `s` is well-formed UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
[[nodiscard]] bool isValidUtf8(std::string_view s);

/// The first problem found by a ByteReader.
struct ByteError {
  std::size_t offset = 0;  ///< byte offset of the bad value, from the start of what was read
  std::string pointer;     ///< JSON pointer of the value (as in the equivalent JSON file), "" if none
  std::string message;
};

/// A cursor over untrusted bytes.
class ByteReader {
 public:
  /// Reads `bytes`; offsets in errors start at `baseOffset`.
  explicit ByteReader(std::span<const uint8_t> bytes, std::size_t baseOffset = 0)
      : bytes_(bytes), base_(baseOffset) {}

  [[nodiscard]] bool ok() const { return !error_; }
  [[nodiscard]] const std::optional<ByteError>& error() const { return error_; }
  /// Absolute offset of the next byte.
  [[nodiscard]] std::size_t offset() const { return base_ + pos_; }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }
  [[nodiscard]] bool atEnd() const { return pos_ == bytes_.size(); }

  /// Records a failure at the current offset (the first one only); returns false.
  bool fail(std::string_view pointer, std::string message) { return failAt(offset(), pointer, std::move(message)); }
  /// Records a failure at absolute offset `at` (the first one only); returns false.
  bool failAt(std::size_t at, std::string_view pointer, std::string message);

  bool u8(uint8_t& out, std::string_view pointer);
  bool u32(uint32_t& out, std::string_view pointer);
  bool varint(uint64_t& out, std::string_view pointer);
  bool svarint(int64_t& out, std::string_view pointer);
  /// A varint in [0, limit] that is also at most remaining() / minBytesEach, so that a count
  /// cannot make the caller allocate more elements than the input can hold.
  bool count(std::size_t& out, std::size_t limit, std::size_t minBytesEach, std::string_view pointer);
  /// A byte that must be < `n` (an enumeration or a flag).
  bool choice(uint8_t& out, uint8_t n, std::string_view pointer);
  /// A string of at most maxChars UTF-8 characters.
  bool string(std::string& out, std::size_t maxChars, std::string_view pointer);
  /// The next `n` bytes, which must exist.
  bool bytes(std::span<const uint8_t>& out, std::size_t n, std::string_view pointer);
  /// A decimal float in its canonical (shortest) form, or raw float bits after the tag 7.
  bool decimalFloat(float& out, std::string_view pointer);

 private:
  bool need(std::size_t n, std::string_view pointer);

  std::span<const uint8_t> bytes_;
  std::size_t base_ = 0;
  std::size_t pos_ = 0;
  std::optional<ByteError> error_;
};

}  // namespace seedwood::core
