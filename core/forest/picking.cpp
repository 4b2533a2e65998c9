// Ray picking against capsules along each branch's centreline: one from base to tip for a straight
// branch, a few chained ones for a curved or wobbling branch.
#include "forest/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "skeleton/centerline.h"

namespace seedwood::core {
namespace {

constexpr int kCurvedPieces = 4;  // capsules per curved branch

/// Closest approach between the ray o + t d (t ≥ 0, |d| = 1) and the segment [a, b]: ray parameter,
/// segment point and distance.
struct Approach {
  float t = 0;
  glm::vec3 point{0.0f};
  float distance = 0;
};

Approach closestApproach(const Ray& ray, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 u = b - a;
  const glm::vec3 w = ray.origin - a;
  const float uu = glm::dot(u, u), ud = glm::dot(u, ray.direction);
  const float uw = glm::dot(u, w), dw = glm::dot(ray.direction, w);
  const float denom = uu - ud * ud;  // |d| = 1
  float s = denom > 1e-12f ? (uw - ud * dw) / denom : 0.0f;  // segment parameter, before clamping
  s = uu > 0.0f ? std::clamp(s, 0.0f, 1.0f) : 0.0f;
  const glm::vec3 p = a + s * u;
  const float t = std::max(0.0f, glm::dot(p - ray.origin, ray.direction));
  return Approach{t, p, glm::length(ray.origin + t * ray.direction - p)};
}

}  // namespace

std::optional<PickHit> pickBranch(const Forest& forest, const Ray& ray, float minRadius) {
  std::optional<PickHit> best;
  float bestT = std::numeric_limits<float>::infinity();
  for (uint32_t ti = 0; ti < forest.treeCount(); ++ti) {
    const TreeId id{ti};
    const BoundingSphere sphere = forest.bounds(id);
    const glm::vec3 oc = sphere.center - ray.origin;
    const float along = glm::dot(oc, ray.direction);
    const float r = sphere.radius + minRadius;
    if (glm::dot(oc, oc) - along * along > r * r) continue;
    if (along + r < 0.0f || along - r > bestT) continue;
    const Skeleton& s = forest.skeleton(id);
    const auto frames = forest.frames(id);
    const float scale = forest.scale(id);
    for (BranchIndex i = 0; i < s.branches.size(); ++i) {
      const Branch& b = s.branches[i];
      const float radius = std::max(minRadius, 0.5f * scale * b.baseDiameter);
      const int pieces = (b.curvature == 0.0f && b.wobble == 0.0f) ? 1 : kCurvedPieces;
      glm::vec3 a = frames[i].origin;
      for (int k = 1; k <= pieces; ++k) {
        const float along = b.length * static_cast<float>(k) / static_cast<float>(pieces);
        const glm::vec3 next = frames[i].origin + scale * (frames[i].rotation * centerlinePoint(b, along));
        const Approach ap = closestApproach(ray, a, next);
        a = next;
        if (ap.distance > radius || ap.t >= bestT) continue;
        bestT = ap.t;
        best = PickHit{id, i, ap.point, ap.t};
      }
    }
  }
  return best;
}

}  // namespace seedwood::core
