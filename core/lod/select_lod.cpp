// Geometric LOD after Di Giacomo et al. 2001 §3 ("LODs according to the size of the elements
// projected to the screen, modulated by a global factor"), with the rules of docs/model.md §2.7:
// projected length and diameter, smoothstep fade before a subtree is dropped, segment counts from
// projected size and bend, and foliage thinned with its area kept. Pinning follows docs/model.md §2.6.
#include "lod/select_lod.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

#include "lod/leaf_thinning.h"

namespace seedwood::core {
namespace {

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

/// Projected pixels per metre at `point`: `pxPerMetre` (G κ scale) / distance.
float pxAt(glm::vec3 point, const LodView& view, float pxPerMetre) {
  return pxPerMetre / std::max(glm::length(point - view.eye), 1e-3f);
}

/// The same at the middle of branch b.
float pxAtMiddle(const Branch& b, const BranchFrame& f, float scale, const LodView& view, float pxPerMetre) {
  return pxAt(branchMiddle(b, f, scale), view, pxPerMetre);
}

/// A tree whose trunk is dropped is dropped whole, foliage included (leafDensity 0).
void dropFoliageWithTrunk(std::vector<BranchLod>& out) {
  if (out.empty() || out[0].scale > 0.0f) return;
  for (BranchLod& o : out) o.leafDensity = 0.0f;
}

}  // namespace

bool trunkDropped(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const LodView& view,
                  float factor, const LodSettings& settings) {
  if (s.branches.empty()) return true;
  return trunkDropped(s.branches[0], branchMiddle(s.branches[0], frames[0], scale), scale, view, factor, settings);
}

bool trunkDropped(const Branch& trunk, glm::vec3 middle, float scale, const LodView& view, float factor,
                  const LodSettings& settings) {
  return keepSizePx(trunk, pxAt(middle, view, factor * view.kappa * scale), settings) <= settings.keepPx;
}

namespace {

void chooseLod(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const LodView& view, float factor,
               const LodSettings& settings, std::span<const uint8_t> mustKeep, std::vector<BranchLod>& out,
               std::vector<BranchIndex>* drawn) {
  if (drawn != nullptr) drawn->clear();
  auto list = [&](size_t i) {
    if (drawn != nullptr && (out[i].scale > 0.0f || lodLeavesDrawn(s, out, i) > 0)) {
      drawn->push_back(static_cast<BranchIndex>(i));
    }
  };
  const size_t n = s.branches.size();
  assert(frames.size() >= n);
  assert(mustKeep.empty() || mustKeep.size() >= n);
  out.resize(n);
  const float pxPerMetre = factor * view.kappa * scale;  // G κ, with the instance scale folded in
  const float minRadial = static_cast<float>(settings.minRadial);
  const float maxRadial = static_cast<float>(settings.maxRadial);
  const float maxRings = static_cast<float>(settings.maxRings);
  const float fullPx = std::max(settings.fullPx, settings.keepPx + 1e-3f);
  // Foliage density is computed for every leaf-bearing branch, dropped ones too: foliage outlives its twigs.
  auto pxAt = [&](const Branch& b, const BranchFrame& f) { return pxAtMiddle(b, f, scale, view, pxPerMetre); };
  // Density ∝ (projected leaf size)²: kept leaves grow to about leafFullPx on screen, keeping the area.
  // The size is the tree's first leaf's (the species' leaf size up to its jitter): reading each branch's
  // own first leaf was a cache miss per branch, most of this function's time.
  const float leafSizeOverFull = s.leaves.empty() ? 0.0f : s.leaves.front().size / settings.leafFullPx;
  // With a cap on the drawn size: the growth the cap allows is maxLeafPx / s, s the true projected leaf
  // length (leaf size × pxAtBranch / G, the pixels here being G-modulated).
  const bool capLeaves = settings.maxLeafPx > 0.0f && !s.leaves.empty();
  const float capTimesFactor = capLeaves ? settings.maxLeafPx * factor / s.leaves.front().size : 0.0f;
  auto setFoliage = [&](const Branch& b, float pxAtBranch, BranchLod& o) {
    o.leafDensity = 1.0f;
    if (b.leafCount == 0) return;
    const float rel = pxAtBranch * leafSizeOverFull;
    float density = rel * rel;
    if (capLeaves) density = std::max(density, leafDensityForGrowth(capTimesFactor / pxAtBranch));
    o.leafDensity = std::clamp(density, settings.minLeafDensity, 1.0f);
  };


  // Pass 1, independent per branch: the local rules of docs/model.md §2.7. smoothstep is exactly 0 at and
  // below τ_keep, so "keep iff s_l ≥ τ_keep" and "fade before dropping" are one expression.
  // Without pins, passes 1 and 3 fuse parents first, and the subtree of a dropped branch is dropped
  // without evaluating its rules (σ_i ≤ σ_parent = 0) except its foliage density: far trees cost little
  // more than their kept branches and leaves. Kept branches get exactly the values of the three-pass form.
  const bool fused = mustKeep.empty();
  for (size_t i = 0; i < n; ++i) {
    const Branch& b = s.branches[i];
    const BranchIndex parent = b.parent;
    if (fused && parent != kNoBranch && out[parent].scale <= 0.0f) {
      BranchLod& o = out[i];
      o.scale = 0.0f;
      o.radial = static_cast<uint8_t>(settings.minRadial);
      o.rings = 1;
      setFoliage(b, b.leafCount > 0 ? pxAt(b, frames[i]) : 0.0f, o);
      o.pinned = 0;
      const BranchLod& m = out[parent];
      const glm::vec3 offset = frames[i].origin - frames[parent].origin;
      o.base = frames[i].origin + (m.base - frames[parent].origin) + (m.scale - 1.0f) * offset;
      if (o.leafDensity > 0.0f && b.leafCount > 0) list(i);
      continue;
    }
    const BranchFrame& f = frames[i];
    const float pxAtBranch = pxAt(b, f);
    const float sl = pxAtBranch * b.length;                                             // s_l,i
    const float sd = pxAtBranch * 0.5f * (b.baseDiameter + b.tipDiameter);              // s_i
    const float bend = std::fabs(b.curvature) * b.length + 4.0f * b.wobble / b.length;  // rad, arc + wobble
    BranchLod& o = out[i];
    o.scale = smoothstep(settings.keepPx, fullPx, keepSizePx(b, pxAtBranch, settings));
    o.radial = static_cast<uint8_t>(std::clamp(std::ceil(sd / settings.radialPx), minRadial, maxRadial));
    o.rings = static_cast<uint8_t>(std::clamp(std::ceil(sl * bend / settings.axialPx), 1.0f, maxRings));
    setFoliage(b, pxAtBranch, o);
    o.pinned = mustKeep.empty() ? 0 : static_cast<uint8_t>(mustKeep[i] != 0);
    if (fused) {  // pass 3 for this branch, its mother being final already
      if (parent == kNoBranch) {
        o.base = f.origin;
        list(i);
        continue;
      }
      const BranchLod& m = out[parent];
      o.scale = std::min(o.scale, m.scale);
      const glm::vec3 offset = f.origin - frames[parent].origin;
      o.base = f.origin + (m.base - frames[parent].origin) + (m.scale - 1.0f) * offset;
      list(i);
    }
  }
  if (fused) {
    dropFoliageWithTrunk(out);
    if (drawn != nullptr && !out.empty() && out[0].scale <= 0.0f) drawn->clear();  // the whole tree is dropped
    return;
  }

  // Pass 2, children before parents: a kept branch keeps its mother (the pinned set is ancestor-closed).
  if (!mustKeep.empty()) {
    for (size_t i = n; i-- > 1;) {
      const BranchIndex p = s.branches[i].parent;
      if (out[i].pinned && p != kNoBranch) out[p].pinned = 1;
    }
  }

  // Pass 3, parents first: a subtree shrinks with its root (σ_i ≤ σ_p), towards the mother's
  // shrunken centreline, so a fading branch carries its children with it and nothing pops.
  for (size_t i = 0; i < n; ++i) {
    const BranchIndex p = s.branches[i].parent;
    BranchLod& o = out[i];
    if (p == kNoBranch) {
      o.base = frames[i].origin;
      if (o.pinned) o.scale = 1.0f;
      continue;
    }
    const BranchLod& m = out[p];
    o.scale = o.pinned ? 1.0f : std::min(o.scale, m.scale);
    // Written so that a mother at full size in place gives exactly frames[i].origin (bit for bit).
    const glm::vec3 offset = frames[i].origin - frames[p].origin;
    o.base = frames[i].origin + (m.base - frames[p].origin) + (m.scale - 1.0f) * offset;
  }
  dropFoliageWithTrunk(out);
  for (size_t i = 0; i < n; ++i) list(i);
}

}  // namespace

void selectLod(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const LodView& view,
               float factor, const LodSettings& settings, std::span<const uint8_t> mustKeep,
               std::vector<BranchLod>& out) {
  chooseLod(s, frames, scale, view, factor, settings, mustKeep, out, nullptr);
}

void selectLod(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const LodView& view,
               float factor, const LodSettings& settings, std::span<const uint8_t> mustKeep,
               std::vector<BranchLod>& out, std::vector<BranchIndex>& drawn) {
  chooseLod(s, frames, scale, view, factor, settings, mustKeep, out, &drawn);
}

}  // namespace seedwood::core
