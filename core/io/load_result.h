#pragma once
/// What core/io returns instead of throwing: a value or the errors that prevented it, each naming
/// the file, the JSON pointer inside it and the reason.
#include <cassert>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace seedwood::core {

/// One problem found while loading: where (file, JSON pointer; "" = the whole file) and why.
struct LoadError {
  std::string file;
  std::string pointer;
  std::string message;
  /// "FILE: /pointer: message", or "FILE: message" when the pointer is empty.
  [[nodiscard]] std::string format() const {
    return pointer.empty() ? file + ": " + message : file + ": " + pointer + ": " + message;
  }
  bool operator==(const LoadError&) const = default;
};

/// A loaded value, or a non-empty list of errors (never both, never a half-filled value).
/// `warnings` (e.g. unknown fields) may be present either way.
template <class T>
class Expected {
 public:
  /// A success holding `value`.
  Expected(T value) : state_(std::move(value)) {}  // NOLINT: implicit on purpose, `return value;`
  /// A failure; precondition: `errors` is not empty.
  [[nodiscard]] static Expected failure(std::vector<LoadError> errors) {
    assert(!errors.empty());
    return Expected(Errors{std::move(errors)});
  }

  /// True when a value is held.
  [[nodiscard]] bool ok() const { return state_.index() == 0; }
  /// Same as ok().
  explicit operator bool() const { return ok(); }
  /// The value; precondition: ok().
  [[nodiscard]] const T& value() const& { assert(ok()); return std::get<0>(state_); }
  /// The value; precondition: ok().
  [[nodiscard]] T& value() & { assert(ok()); return std::get<0>(state_); }
  /// The value, moved out; precondition: ok().
  [[nodiscard]] T&& value() && { assert(ok()); return std::get<0>(std::move(state_)); }
  /// The errors; empty when ok().
  [[nodiscard]] const std::vector<LoadError>& errors() const {
    static const std::vector<LoadError> kNone;
    return ok() ? kNone : std::get<1>(state_).list;
  }

  std::vector<LoadError> warnings;  ///< non-fatal findings ("unknown field, ignored"), in document order

 private:
  struct Errors {
    std::vector<LoadError> list;
  };
  explicit Expected(Errors errors) : state_(std::move(errors)) {}
  std::variant<T, Errors> state_;
};

/// All messages of `errors`, one format() per line (each line ends with '\n').
[[nodiscard]] inline std::string formatErrors(const std::vector<LoadError>& errors) {
  std::string out;
  for (const LoadError& e : errors) out += e.format() + "\n";
  return out;
}

}  // namespace seedwood::core
