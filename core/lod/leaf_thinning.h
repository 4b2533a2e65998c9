#pragma once
/// Foliage thinning for LOD (docs/model.md §2.7, "leaves thinned with area kept"): which leaves a density
/// keeps, how large each is drawn, as continuous functions of the density. Shared by the mesher and
/// the triangle counter so the count is exact.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "lod/branch_lod.h"
#include "skeleton/skeleton.h"

namespace seedwood::core {

/// Width of the thinning key over which a leaf fades in (its size weight goes 0 → 1), so no leaf pops.
inline constexpr float kLeafFade = 0.1f;

/// Low-discrepancy thinning key of leaf j (index into Skeleton::leaves), in [0, 1): the kept set only
/// grows as the density rises, so leaves never swap. Used by the MeshDetail form, and per branch for the
/// offset of LeafOrder.
[[nodiscard]] inline float leafKey(size_t j) {
  // fmod(x, 1) without the libm call: for 0 ≤ x < 2^63 the fractional part x − trunc(x) is exact, so
  // this equals std::fmod(x, 1.0f) bit for bit.
  const float x = static_cast<float>(j) * 0.618034f;
  return x - static_cast<float>(static_cast<int64_t>(x));
}

/// The fade threshold t of a density in (0, 1]: a leaf with key k is drawn iff leafWeight(t, k) > 0.
[[nodiscard]] inline float leafThreshold(float density) {
  return std::clamp(density, 1e-4f, 1.0f) * (1.0f + kLeafFade);
}

/// Size weight in [0, 1] of a leaf with key k at threshold t (≤ 0: not drawn).
[[nodiscard]] inline float leafWeight(float t, float key) { return std::min((t - key) / kLeafFade, 1.0f); }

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

/// Largest drawn size of a leaf at a density, over its own size: leafGrow times the largest weight
/// min(t / kLeafFade, 1) (below t = kLeafFade every drawn leaf is still fading in). 1 at density 1.
[[nodiscard]] inline float leafDrawnGrowth(float density) {
  return leafGrow(density) * std::min(leafThreshold(density) / kLeafFade, 1.0f);
}

/// The smallest density whose largest drawn leaf is at most `growth` times its own size
/// (leafDrawnGrowth(d) ≤ growth), in closed form: with t the threshold, the mean squared weight is
/// t − 2 kLeafFade / 3 for t ≥ kLeafFade and t³ / (3 kLeafFade²) below, so the largest drawn growth is
/// 1 / sqrt(t − 2 kLeafFade / 3), resp. sqrt(3 / t). Returns 1 for growth up to 1.04, where the upper end
/// of the fade (t > 1) makes the closed form inexact.
[[nodiscard]] inline float leafDensityForGrowth(float growth) {
  if (!(growth > 1.04f)) return 1.0f;
  const float inv2 = 1.0f / (growth * growth);
  const float t = inv2 >= kLeafFade / 3.0f ? inv2 + 2.0f * kLeafFade / 3.0f : 3.0f * inv2;
  return std::min(t / (1.0f + kLeafFade), 1.0f);
}

/// The thinning order of one branch's N leaves in the LOD form. Keys are evenly spaced, o + m/N for
/// m = 0..N−1, with a golden offset o = leafKey(branch)/N in [0, 1/N) per branch, and key m belongs to
/// the branch's local leaf (m · stride) mod N, the stride being the integer nearest N/φ coprime with N.
/// So the leaves under a threshold are a prefix of m (counted in closed form, walked at the cost of
/// the leaves drawn), spread along the branch; and keys stay uniform across branches, so a density
/// below one leaf per branch keeps leaves on that fraction of the branches, with no floor per twig.
struct LeafOrder {
  uint32_t count = 0;
  float offset = 0;
  uint32_t stride = 1;

  LeafOrder(uint32_t leafCount, size_t branch)
      : count(leafCount), offset(offsetOf(leafCount, branch)), stride(strideOf(leafCount)) {}

  /// Key of rank m of a branch whose keys start at `offset`.
  [[nodiscard]] static float keyOf(float offset, uint32_t count, uint32_t m) {
    return offset + static_cast<float>(m) / static_cast<float>(count);
  }
  /// Local index (from Branch::firstLeaf) of the leaf of rank m.
  [[nodiscard]] uint32_t leaf(uint32_t m) const {
    return static_cast<uint32_t>(static_cast<uint64_t>(m) * stride % count);
  }
  /// Ranks drawn at threshold t: 0..kept−1. At the boundary rounding may draw a rank at size 0 or leave
  /// out one whose weight is within rounding of 0: nothing visible either way.
  [[nodiscard]] static uint32_t kept(float t, uint32_t count, size_t branch) {
    const float x = t * static_cast<float>(count) - leafKey(branch);  // (t − offset) · count, no division
    if (!(x > 0.0f)) return 0;
    return std::min(count, static_cast<uint32_t>(std::ceil(x)));
  }
  /// The golden offset of a branch's keys (without the stride's search, for callers that need keys only).
  [[nodiscard]] static float offsetOf(uint32_t count, size_t branch) {
    return count == 0 ? 0.0f : leafKey(branch) / static_cast<float>(count);
  }

 private:
  static uint32_t strideOf(uint32_t count) {
    const auto gcd = [](uint32_t a, uint32_t b) {
      while (b != 0) a = std::exchange(b, a % b);
      return a;
    };
    const auto golden = static_cast<uint32_t>(static_cast<uint64_t>(count) * 618034u / 1000000u);
    for (uint32_t d = 0; d <= count; ++d) {  // terminates: gcd(1, N) = 1
      if (golden + d >= 1 && gcd(golden + d, count) == 1) return golden + d;
      if (golden >= d + 1 && gcd(golden - d, count) == 1) return golden - d;
    }
    return 1;
  }
};

/// Leaves the LOD form draws for branch i: its density's prefix of LeafOrder, also when the bark is dropped;
/// none when leafDensity is 0 (the whole tree is dropped).
[[nodiscard]] inline uint32_t lodLeavesDrawn(const Skeleton& s, std::span<const BranchLod> lod, size_t i) {
  const Branch& b = s.branches[i];
  if (b.leafCount == 0 || !(lod[i].leafDensity > 0.0f)) return 0;
  return LeafOrder::kept(leafThreshold(lod[i].leafDensity), b.leafCount, i);
}

}  // namespace seedwood::core
