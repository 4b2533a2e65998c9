// Bounding sphere of a tree for per-tree frustum culling (MODEL.md §2.7): an arc of length l is
// within l of its start, the wobble adds at most √2 · wobble, the bark and the leaves add their size.
#include "lod/tree_bounds.h"

#include <algorithm>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace seedwood::core {

float maxLeafReach(const Skeleton& s) {
  float leafReach = 0;
  for (const Leaf& leaf : s.leaves) leafReach = std::max(leafReach, leaf.size + leaf.width);
  return leafReach;
}

BoundingSphere treeBounds(const Skeleton& s, std::span<const BranchFrame> frames, float scale) {
  return treeBounds(s, frames, scale, maxLeafReach(s));
}

BoundingSphere treeBounds(const Skeleton& s, std::span<const BranchFrame> frames, float scale, float leafReach) {
  if (s.branches.empty()) return {};
  auto reach = [&](const Branch& b) {
    return scale * (b.length + 1.5f * b.wobble + b.baseDiameter + (b.leafCount > 0 ? leafReach : 0.0f));
  };
  glm::vec3 lo(frames[0].origin), hi(frames[0].origin);
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const float r = reach(s.branches[i]);
    lo = glm::min(lo, frames[i].origin - glm::vec3(r));
    hi = glm::max(hi, frames[i].origin + glm::vec3(r));
  }
  BoundingSphere out{0.5f * (lo + hi), 0.0f};
  for (size_t i = 0; i < s.branches.size(); ++i) {
    out.radius = std::max(out.radius, glm::length(frames[i].origin - out.center) + reach(s.branches[i]));
  }
  return out;
}

}  // namespace seedwood::core
