// Generalized cylinders (Bloomenthal 1985 style sweeps) along each branch's centreline arc, with a
// tapered radius and a tip cap; leaves as single quads oriented by phyllotaxis and droop.
#include "mesh/build_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lod/leaf_thinning.h"
#include "skeleton/centerline.h"

namespace seedwood::core {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
constexpr int kMaxRadial = 32;

// One ring of a sweep: a flat loop over k, field by field, that the compiler vectorizes across k.
void writeRing(MeshVertex* __restrict ring, const float* __restrict cosA, const float* __restrict sinA,
               const float* __restrict uA, int count, glm::vec3 center, glm::vec3 e0, glm::vec3 e1, float r,
               float vCoord, uint32_t color) {
  for (int k = 0; k < count; ++k) {
    const float nx = e0.x * cosA[k] + e1.x * sinA[k];
    const float ny = e0.y * cosA[k] + e1.y * sinA[k];
    const float nz = e0.z * cosA[k] + e1.z * sinA[k];
    MeshVertex& o = ring[k];
    o.position.x = center.x + r * nx;
    o.position.y = center.y + r * ny;
    o.position.z = center.z + r * nz;
    o.normal.x = nx;
    o.normal.y = ny;
    o.normal.z = nz;
    o.uv.x = uA[k];
    o.uv.y = vCoord;
  }
  // The integer field in its own loop: mixed with the floats it stops GCC 12 vectorizing the one above.
  for (int k = 0; k < count; ++k) ring[k].color = color;
}

void appendBranch(const Branch& b, const BranchFrame& f, float scale, int radial, int rings, uint32_t color,
                  MeshPart& out) {
  const auto base = static_cast<uint32_t>(out.vertices.size());
  const float meanD = 0.5f * (b.baseDiameter + b.tipDiameter);
  const float vScale = 1.0f / (std::numbers::pi_v<float> * std::max(meanD, 1e-4f));
  // The ring's cosines once per branch, not once per vertex (same values, so same bits).
  float cosA[kMaxRadial + 1], sinA[kMaxRadial + 1], uA[kMaxRadial + 1];
  for (int k = 0; k <= radial; ++k) {
    const float a = kTwoPi * static_cast<float>(k) / static_cast<float>(radial);
    cosA[k] = std::cos(a);
    sinA[k] = std::sin(a);
    uA[k] = static_cast<float>(k) / static_cast<float>(radial);
  }
  // Sized once, then written by index: flat loops without a capacity check per vertex.
  const auto stride = static_cast<uint32_t>(radial + 1);
  const size_t vertexCount = static_cast<size_t>(rings + 1) * stride + 1;
  out.vertices.resize(base + vertexCount);
  MeshVertex* v = out.vertices.data() + base;
  for (int j = 0; j <= rings; ++j) {
    const float s = b.length * static_cast<float>(j) / static_cast<float>(rings);
    const glm::vec3 center = f.origin + scale * (f.rotation * centerlinePoint(b, s));
    const glm::mat3 frame = f.rotation * centerlineRotation(b, s);
    const float r = 0.5f * scale * (b.baseDiameter + (b.tipDiameter - b.baseDiameter) * (s / b.length));
    const float vCoord = s * vScale;
    MeshVertex* ring = v + static_cast<size_t>(j) * stride;
    writeRing(ring, cosA, sinA, uA, radial + 1, center, frame[0], frame[1], r, vCoord, color);
  }
  const auto firstIndex = out.indices.size();
  out.indices.resize(firstIndex + static_cast<size_t>(6 * rings + 3) * static_cast<size_t>(radial));
  uint32_t* idx = out.indices.data() + firstIndex;
  for (int j = 0; j < rings; ++j) {
    const uint32_t row = base + static_cast<uint32_t>(j) * stride;
    for (int k = 0; k < radial; ++k) {
      const uint32_t a = row + static_cast<uint32_t>(k);
      const uint32_t c = a + stride;
      uint32_t* q = idx + 6 * k;
      q[0] = a, q[1] = a + 1, q[2] = c + 1, q[3] = a, q[4] = c + 1, q[5] = c;
    }
    idx += 6 * radial;
  }
  // Tip cap: a fan to one point so twigs do not look hollow.
  const glm::mat3 tipFrame = f.rotation * centerlineRotation(b, b.length);
  const glm::vec3 tipAxis = tipFrame[2];
  const glm::vec3 tip = f.origin + scale * (f.rotation * centerlinePoint(b, b.length)) +
                        (0.5f * scale * b.tipDiameter) * tipAxis;
  const auto tipIndex = static_cast<uint32_t>(base + vertexCount - 1);
  v[vertexCount - 1] = MeshVertex{tip, tipAxis, glm::vec2(0.5f, b.length * vScale), color};
  const uint32_t last = base + static_cast<uint32_t>(rings) * stride;
  for (int k = 0; k < radial; ++k) {
    uint32_t* q = idx + 3 * k;
    q[0] = last + static_cast<uint32_t>(k), q[1] = last + static_cast<uint32_t>(k) + 1, q[2] = tipIndex;
  }
}

// `droop` is (cos, sin) of the tree's leaf droop, computed once per tree.
void appendLeaf(const Leaf& leaf, const Branch& b, const BranchFrame& f, float scale, glm::vec2 droop, float grow,
                MeshPart& out) {
  const glm::vec3 p = f.origin + scale * (f.rotation * centerlinePoint(b, leaf.along));
  const glm::mat3 frame = f.rotation * centerlineRotation(b, leaf.along);
  const glm::vec3 t = frame[2];
  const glm::vec3 radial = frame[0] * std::cos(leaf.azimuth) + frame[1] * std::sin(leaf.azimuth);
  glm::vec3 dir = std::cos(leaf.pitch) * t + std::sin(leaf.pitch) * radial;
  dir = glm::normalize(droop.x * dir + droop.y * glm::vec3(0.0f, 0.0f, -1.0f) + 1e-6f * radial);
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

void buildMesh(const Skeleton& s, std::span<const BranchFrame> frames, float scale, std::span<const BranchLod> lod,
               Mesh& out) {
  const glm::vec2 droop(std::cos(s.leafDroop), std::sin(s.leafDroop));
  for (size_t i = 0; i < s.branches.size(); ++i) {
    const BranchLod& l = lod[i];
    if (l.scale <= 0.0f) continue;
    const Branch& b = s.branches[i];
    const BranchFrame f{l.base, frames[i].rotation};
    const float sc = scale * l.scale;
    appendBranch(b, f, sc, std::clamp<int>(l.radial, 3, kMaxRadial), std::clamp<int>(l.rings, 1, 16), s.barkColor,
                 out.bark);
    if (b.leafCount == 0) continue;
    const float t = leafThreshold(l.leafDensity);
    const float grow = leafGrow(l.leafDensity);
    for (uint32_t j = b.firstLeaf; j < b.firstLeaf + b.leafCount; ++j) {
      const float w = leafWeight(t, j);
      if (w <= 0.0f) continue;
      appendLeaf(s.leaves[j], b, f, sc, droop, grow * w, out.leaves);
    }
  }
}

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
  const glm::vec2 droop(std::cos(s.leafDroop), std::sin(s.leafDroop));
  for (size_t j = 0; j < s.leaves.size(); ++j) {
    // Low-discrepancy thinning: the kept set only grows as density rises, so leaves never swap.
    if (leafKey(j) >= density) continue;
    const Leaf& leaf = s.leaves[j];
    appendLeaf(leaf, s.branches[leaf.branch], frames[leaf.branch], scale, droop, grow, out.leaves);
  }
}

}  // namespace seedwood::core
