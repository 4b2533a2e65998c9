#pragma once
/// Per-branch geometric LOD by projected size, modulated by the global factor G (docs/model.md §2.7).
#include <cstdint>
#include <span>
#include <vector>

#include <seedwood/lod/branch_lod.h>
#include <seedwood/lod/lod_view.h>
#include <seedwood/skeleton/forward_kinematics.h>
#include <seedwood/skeleton/skeleton.h>

namespace seedwood::core {

/// Thresholds of the LOD rules, in projected pixels (docs/model.md §2.7, §9 defaults).
struct LodSettings {
  float keepPx = 1.5f;          ///< τ_keep: a subtree is dropped when its root's keep size (keepSizePx) is below
  float fullPx = 4.0f;          ///< τ_full: full size (σ = 1) from this keep size up
  float thinPx = 1.0f;          ///< τ_thin: a branch thinner than this on screen is judged by its coverage
  float radialPx = 4.0f;        ///< τ_r: projected diameter per radial segment
  float axialPx = 2.0f;         ///< τ_a: projected length × bend (px · rad) per axial segment
  int minRadial = 3;            ///< 3..32
  int maxRadial = 16;           ///< minRadial..32
  int maxRings = 8;             ///< 1..16
  float leafFullPx = 6.0f;      ///< leaves projected at least this long keep every leaf; below, density ∝ (s/τ)²
  float minLeafDensity = 0.002f; ///< (0, 1]: the thinnest foliage kept (its leaves grow to keep the area)
  /// Largest on-screen length a thinned leaf may grow to, px (0: no cap, the paper's rule). Thinned leaves
  /// are drawn at about leafFullPx / G on screen whatever their distance, so a low G (a small budget) draws
  /// near trees with a few oversized leaves. With a cap, a branch keeps at least
  /// leafDensityForGrowth(maxLeafPx / s) of its leaves (s: the leaf's true projected length, at G = 1), so
  /// no leaf is drawn larger than max(s, maxLeafPx); the budget then takes the triangles from elsewhere.
  float maxLeafPx = 0.0f;
  bool operator==(const LodSettings&) const = default;
};

/// The size the keep and fade rules test, in pixels: docs/model.md §2.7's projected length s_l, times
/// min(1, s_d / τ_thin) with s_d the projected mean diameter ([D]: a twig a fraction of a pixel thick covers
/// that fraction, so it fades with its coverage; its leaves stay, see BranchLod::leafDensity).
/// `pxPerMetre` is G κ scale / distance at the branch. Pure.
[[nodiscard]] inline float keepSizePx(const Branch& b, float pxPerMetre, const LodSettings& settings) {
  const float length = pxPerMetre * b.length;
  const float diameter = pxPerMetre * 0.5f * (b.baseDiameter + b.tipDiameter);
  return diameter < settings.thinPx ? length * (diameter / settings.thinPx) : length;
}

/// Whether selectLod would drop the trunk, hence the whole tree, without pins: one branch's work. Pure.
[[nodiscard]] bool trunkDropped(const Skeleton& s, std::span<const BranchFrame> frames, float scale,
                                const LodView& view, float factor, const LodSettings& settings);
/// The same from the trunk and its world middle point (branchMiddle of its frame): a forest can test
/// thousands of trees from a compact per-tree record without reading their skeletons and frames.
[[nodiscard]] bool trunkDropped(const Branch& trunk, glm::vec3 middle, float scale, const LodView& view, float factor,
                                const LodSettings& settings);
/// The world point halfway along branch b's straightened axis, where its projected size is measured. Pure.
[[nodiscard]] inline glm::vec3 branchMiddle(const Branch& b, const BranchFrame& f, float scale) {
  return f.origin + (0.5f * scale * b.length) * f.rotation[2];
}

/// Chooses the LOD of every branch of one posed tree into `out` (resized, capacity reused; no other
/// allocation). `frames` come from forwardKinematics with the same `scale`; `factor` is G (> 0).
/// `mustKeep` is empty or one flag per branch (non-zero: physical or in transition); a flagged branch
/// and its ancestors are never dropped and keep σ = 1. Invariant: out[i].scale ≤ out[parent].scale
/// unless i is pinned. A dropped branch (scale 0) has meaningful `scale` and `base` only; its segment
/// counts and leaf density are unspecified (nothing is emitted for it). Pure and deterministic.
void selectLod(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const LodView& view,
               float factor, const LodSettings& settings, std::span<const uint8_t> mustKeep,
               std::vector<BranchLod>& out);
/// The same, also listing in `drawn` (cleared, capacity reused) the branches that draw something, bark
/// (scale > 0) or at least one leaf (lodLeavesDrawn > 0), in index order: a far tree draws a few dozen of
/// its hundreds of branches, and the mesher's forms taking `drawn` visit only those.
void selectLod(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const LodView& view,
               float factor, const LodSettings& settings, std::span<const uint8_t> mustKeep,
               std::vector<BranchLod>& out, std::vector<BranchIndex>& drawn);

}  // namespace seedwood::core
