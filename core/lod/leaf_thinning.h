#pragma once
/// Foliage thinning for LOD (MODEL.md §2.7, "leaves thinned with area kept"): which leaves a density
/// keeps, how large each is drawn, as continuous functions of the density. Shared by the mesher and
/// the triangle counter so the count is exact.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace seedwood::core {

/// Width of the thinning key over which a leaf fades in (its size weight goes 0 → 1), so no leaf pops.
inline constexpr float kLeafFade = 0.1f;

/// Low-discrepancy thinning key of leaf j (index into Skeleton::leaves), in [0, 1): the kept set only
/// grows as the density rises, so leaves never swap.
[[nodiscard]] inline float leafKey(size_t j) {
  // fmod(x, 1) without the libm call: for 0 ≤ x < 2^63 the fractional part x − trunc(x) is exact, so
  // this equals std::fmod(x, 1.0f) bit for bit.
  const float x = static_cast<float>(j) * 0.618034f;
  return x - static_cast<float>(static_cast<int64_t>(x));
}

/// The fade threshold t of a density in (0, 1]: leaf j is drawn iff leafWeight(t, j) > 0.
[[nodiscard]] inline float leafThreshold(float density) {
  return std::clamp(density, 1e-3f, 1.0f) * (1.0f + kLeafFade);
}

/// Size weight in [0, 1] of leaf j at threshold t (≤ 0: not drawn).
[[nodiscard]] inline float leafWeight(float t, size_t j) { return std::min((t - leafKey(j)) / kLeafFade, 1.0f); }

/// Growth of every drawn leaf at a density so the expected foliage area does not depend on it:
/// 1 / sqrt(mean of weight² over uniform keys); exactly 1 at density 1.
[[nodiscard]] inline float leafGrow(float density) {
  if (density >= 1.0f) return 1.0f;
  auto areaUpTo = [](float x) {  // ∫_{-inf}^{x} clamp(u / kLeafFade, 0, 1)² du
    if (x <= 0.0f) return 0.0f;
    if (x < kLeafFade) return x * x * x / (3.0f * kLeafFade * kLeafFade);
    return kLeafFade / 3.0f + (x - kLeafFade);
  };
  const float t = leafThreshold(density);
  return 1.0f / std::sqrt(areaUpTo(t) - areaUpTo(t - 1.0f));
}

}  // namespace seedwood::core
