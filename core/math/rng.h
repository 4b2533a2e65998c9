#pragma once
/// Portable deterministic random numbers (SplitMix64, Steele et al. 2014).
/// The same seed gives the same sequence on every compiler and standard library:
/// no std::*_distribution is used anywhere in Seedwood.
#include <cstdint>

namespace seedwood::core {

/// Mixes a 64-bit value into a well-distributed one (the SplitMix64 finalizer). Pure.
[[nodiscard]] constexpr uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Derives an independent child stream seed from a parent seed and an index, so adding
/// child n+1 never changes the numbers drawn by children 0..n. Pure.
[[nodiscard]] constexpr uint64_t deriveSeed(uint64_t parent, uint64_t index) {
  return mix64(parent ^ mix64(index + 0x632BE59BD9B4E019ull));
}

/// SplitMix64 generator: 64 bits of state, passed by value or reference explicitly.
class Rng {
public:
  constexpr explicit Rng(uint64_t seed) : state_(seed) {}

  /// Next raw 64-bit value.
  constexpr uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Skips the next n values in one step (SplitMix64's state only counts): the same as n calls of next().
  constexpr void discard(uint64_t n) { state_ += n * 0x9E3779B97F4A7C15ull; }
  /// Uniform float in [0, 1) from the top 24 bits (exact, no rounding up to 1).
  constexpr float uniform() { return static_cast<float>(next() >> 40) * (1.0f / 16777216.0f); }
  /// Uniform float in [lo, hi).
  constexpr float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform float in [-1, 1).
  constexpr float symmetric() { return uniform() * 2.0f - 1.0f; }
  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias below 2^-32 for small n).
  constexpr uint32_t below(uint32_t n) {
    return static_cast<uint32_t>(((next() >> 32) * static_cast<uint64_t>(n)) >> 32);
  }

private:
  uint64_t state_;
};

}  // namespace seedwood::core
