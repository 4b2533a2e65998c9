// Gradient noise: Perlin, "Improving Noise", SIGGRAPH 2002 (quintic fade, hashed lattice gradients).
// The permutation is generated once from a fixed SplitMix64 seed, never from the platform's RNG.
#include "math/noise.h"

#include <array>
#include <cmath>

#include "math/rng.h"

namespace seedwood::core {
namespace {

struct Permutation {
  std::array<uint8_t, 512> p{};
  Permutation() {
    std::array<uint8_t, 256> base{};
    for (int i = 0; i < 256; ++i) base[i] = static_cast<uint8_t>(i);
    Rng rng(0x5EED'600D'F00Dull);
    for (int i = 255; i > 0; --i) {
      const uint32_t j = rng.below(static_cast<uint32_t>(i + 1));
      std::swap(base[i], base[j]);
    }
    for (int i = 0; i < 512; ++i) p[i] = base[i & 255];
  }
};

const Permutation& perm() {
  static const Permutation table;
  return table;
}

float fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }
float lerp(float a, float b, float t) { return a + t * (b - a); }

// Gradients in {±1, ±2, ..., ±8}/8 keep 1D noise from being too regular. Looked up rather than
// branched on: the sign bit is random, so a branch on it mispredicts half the time (the mesher calls
// this per ring). −g·x and (−g)·x are the same float, so the values are those of the branching form.
constexpr std::array<float, 16> kGradient1 = [] {
  std::array<float, 16> g{};
  for (int h = 0; h < 16; ++h) {
    const float m = static_cast<float>((h & 7) + 1) * 0.125f;
    g[static_cast<size_t>(h)] = (h & 8) ? -m : m;
  }
  return g;
}();

float grad1(uint8_t h, float x) { return kGradient1[h & 15] * x; }

float grad2(uint8_t h, float x, float y) {
  switch (h & 7) {
    case 0: return x + y;
    case 1: return -x + y;
    case 2: return x - y;
    case 3: return -x - y;
    case 4: return x;
    case 5: return -x;
    case 6: return y;
    default: return -y;
  }
}

}  // namespace

float noise1(float x) {
  const float fx = std::floor(x);
  const int xi = static_cast<int>(static_cast<int64_t>(fx) & 255);
  const float t = x - fx;
  const auto& p = perm().p;
  const float a = grad1(p[xi], t);
  const float b = grad1(p[xi + 1], t - 1.0f);
  // Max of the raw value is 0.5 for unit gradients; scale to about [-1, 1].
  return 2.0f * lerp(a, b, fade(t));
}

float noise2(float x, float y) {
  const float fx = std::floor(x), fy = std::floor(y);
  const int xi = static_cast<int>(static_cast<int64_t>(fx) & 255);
  const int yi = static_cast<int>(static_cast<int64_t>(fy) & 255);
  const float tx = x - fx, ty = y - fy;
  const auto& p = perm().p;
  const uint8_t aa = p[p[xi] + yi], ab = p[p[xi] + yi + 1];
  const uint8_t ba = p[p[xi + 1] + yi], bb = p[p[xi + 1] + yi + 1];
  const float u = fade(tx), v = fade(ty);
  const float x0 = lerp(grad2(aa, tx, ty), grad2(ba, tx - 1.0f, ty), u);
  const float x1 = lerp(grad2(ab, tx, ty - 1.0f), grad2(bb, tx - 1.0f, ty - 1.0f), u);
  const float n = lerp(x0, x1, v);
  return n > 1.0f ? 1.0f : (n < -1.0f ? -1.0f : n);
}

float fbm1(float x, int octaves) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * noise1(x);
    norm += amp;
    amp *= 0.5f;
    x = x * 2.0f + 17.31f;
  }
  return norm > 0.0f ? sum / norm : 0.0f;
}

}  // namespace seedwood::core
