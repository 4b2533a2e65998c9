// Generalized cylinders (Bloomenthal 1985 style sweeps) along each branch's centreline arc, with a
// tapered radius and a tip cap; leaves as single quads oriented by phyllotaxis and droop.
#include "mesh/build_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "skeleton/centerline.h"

namespace seedwood::core {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

void appendBranch(const Branch& b, const BranchFrame& f, float scale, int radial, int rings, uint32_t color,
                  MeshPart& out) {
  const auto base = static_cast<uint32_t>(out.vertices.size());
  const float meanD = 0.5f * (b.baseDiameter + b.tipDiameter);
  const float vScale = 1.0f / (std::numbers::pi_v<float> * std::max(meanD, 1e-4f));
  for (int j = 0; j <= rings; ++j) {
    const float s = b.length * static_cast<float>(j) / static_cast<float>(rings);
    const glm::vec3 center = f.origin + scale * (f.rotation * centerlinePoint(b, s));
    const glm::mat3 frame = f.rotation * centerlineRotation(b, s);
    const float r = 0.5f * scale * (b.baseDiameter + (b.tipDiameter - b.baseDiameter) * (s / b.length));
    for (int k = 0; k <= radial; ++k) {
      const float a = kTwoPi * static_cast<float>(k) / static_cast<float>(radial);
      const glm::vec3 n = frame[0] * std::cos(a) + frame[1] * std::sin(a);
      out.vertices.push_back({center + r * n, n, glm::vec2(static_cast<float>(k) / static_cast<float>(radial), s * vScale), color});
    }
  }
  const auto stride = static_cast<uint32_t>(radial + 1);
  for (int j = 0; j < rings; ++j) {
    for (int k = 0; k < radial; ++k) {
      const uint32_t a = base + static_cast<uint32_t>(j) * stride + static_cast<uint32_t>(k);
      const uint32_t c = a + stride;
      out.indices.insert(out.indices.end(), {a, a + 1, c + 1, a, c + 1, c});
    }
  }
  // Tip cap: a fan to one point so twigs do not look hollow.
  const glm::mat3 tipFrame = f.rotation * centerlineRotation(b, b.length);
  const glm::vec3 tipAxis = tipFrame[2];
  const glm::vec3 tip = f.origin + scale * (f.rotation * centerlinePoint(b, b.length)) +
                        (0.5f * scale * b.tipDiameter) * tipAxis;
  const auto tipIndex = static_cast<uint32_t>(out.vertices.size());
  out.vertices.push_back({tip, tipAxis, glm::vec2(0.5f, b.length * vScale), color});
  const uint32_t last = base + static_cast<uint32_t>(rings) * stride;
  for (int k = 0; k < radial; ++k) {
    out.indices.insert(out.indices.end(), {last + static_cast<uint32_t>(k), last + static_cast<uint32_t>(k) + 1, tipIndex});
  }
}

void appendLeaf(const Leaf& leaf, const Branch& b, const BranchFrame& f, float scale, float droop, float grow,
                MeshPart& out) {
  const glm::vec3 p = f.origin + scale * (f.rotation * centerlinePoint(b, leaf.along));
  const glm::mat3 frame = f.rotation * centerlineRotation(b, leaf.along);
  const glm::vec3 t = frame[2];
  const glm::vec3 radial = frame[0] * std::cos(leaf.azimuth) + frame[1] * std::sin(leaf.azimuth);
  glm::vec3 dir = std::cos(leaf.pitch) * t + std::sin(leaf.pitch) * radial;
  dir = glm::normalize(std::cos(droop) * dir + std::sin(droop) * glm::vec3(0.0f, 0.0f, -1.0f) + 1e-6f * radial);
  glm::vec3 side = glm::cross(dir, t);
  const float sideLen = glm::length(side);
  side = sideLen > 1e-4f ? side / sideLen : frame[0];
  glm::vec3 normal = glm::normalize(glm::cross(side, dir));
  if (normal.z < 0.0f) normal = -normal;
  const float len = scale * leaf.size * grow;
  const glm::vec3 half = (0.5f * scale * leaf.width * grow) * side;
  const auto base = static_cast<uint32_t>(out.vertices.size());
  const glm::vec3 tip = p + len * dir;
  out.vertices.push_back({p - half, normal, glm::vec2(0, 0), leaf.color});
  out.vertices.push_back({p + half, normal, glm::vec2(1, 0), leaf.color});
  out.vertices.push_back({tip + half, normal, glm::vec2(1, 1), leaf.color});
  out.vertices.push_back({tip - half, normal, glm::vec2(0, 1), leaf.color});
  out.indices.insert(out.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace

void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, const MeshDetail& detail,
               Mesh& out) {
  const int maxRadial = std::clamp(detail.radialSegments, 3, 32);
  const int rings = std::clamp(detail.lengthSegments, 1, 16);
  const float trunkD = s.branches.empty() ? 1.0f : s.branches[0].baseDiameter;
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const Branch& b = s.branches[i];
    // Thin branches need fewer sides: scale the count with the diameter relative to the trunk.
    const float rel = std::sqrt(b.baseDiameter / trunkD);
    const int radial = std::clamp(static_cast<int>(std::ceil(static_cast<float>(maxRadial) * rel)), 3, maxRadial);
    const bool straight = b.curvature == 0.0f && b.wobble == 0.0f;
    appendBranch(b, frames[i], scale, radial, straight ? 1 : rings, s.barkColor, out.bark);
  }
  const float density = std::clamp(detail.leafDensity, 1e-3f, 1.0f);
  const float grow = 1.0f / std::sqrt(density);  // keep the total leaf area
  for (size_t j = 0; j < s.leaves.size(); ++j) {
    // Low-discrepancy thinning: the kept set only grows as density rises, so leaves never swap.
    const float key = std::fmod(static_cast<float>(j) * 0.618034f, 1.0f);
    if (key >= density) continue;
    const Leaf& leaf = s.leaves[j];
    appendLeaf(leaf, s.branches[leaf.branch], frames[leaf.branch], scale, s.leafDroop, grow, out.leaves);
  }
}

}  // namespace seedwood::core
